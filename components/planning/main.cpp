// kestrel-planner: the planner process (paper §IV; components/planning/README.md, "The process").
//   kestrel-planner [--config config/planner.yaml] [--set key=value] ...
// Plans B-spline trajectories to planner/goal among the local map's obstacles and perception's
// moving ellipsoids; replans at replan.period_s and at once on a predicted collision; brakes
// when its inputs go stale. The work is in the kestrel_planning library.
#include "kestrel/runtime/component.hpp"
#include "process/planner_process.hpp"

int main(int argc, char** argv) {
  kestrel::runtime::ComponentSpec spec;
  spec.name = "planner";
  spec.binary = "kestrel-planner";
  spec.summary = "Planner: kinodynamic search + B-spline optimisation among moving obstacles, replanning at 10 Hz";
  spec.start = [](kestrel::runtime::Node& node, const kestrel::Config& config) {
    return std::make_shared<kestrel::planning::PlannerProcess>(node, config);
  };
  return kestrel::runtime::run_component(argc, argv, spec);
}
