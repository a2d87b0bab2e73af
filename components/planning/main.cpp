// kestrel-planner: the planner process (paper §IV; components/planning/README.md, "The process").
//   kestrel-planner [--config config/planner.yaml] [--set key=value] [--flight-area NAME|FILE] ...
// Plans B-spline trajectories to planner/goal among the local map's obstacles and perception's
// moving ellipsoids; replans at replan.period_s and at once on a predicted collision; brakes
// when its inputs go stale. The work is in the kestrel_planning library.
#include "kestrel/common/paths.hpp"
#include "kestrel/planning/flight_area.hpp"
#include "kestrel/planning/planner_parameters.hpp"
#include "kestrel/runtime/component.hpp"
#include "process/planner_process.hpp"

int main(int argc, char** argv) {
  std::string flight_area;
  kestrel::runtime::ComponentSpec spec;
  spec.name = "planner";
  spec.binary = "kestrel-planner";
  spec.summary = "Planner: kinodynamic search + B-spline optimisation among moving obstacles, replanning at 10 Hz";
  spec.parameters = kestrel::planning::planner_parameter_docs;
  spec.extra_flags = {{"--flight-area",
                       "site file (bounds, vehicle limits) or scenario name: sets map.bounds_*_m and lowers limits.*",
                       &flight_area}};
  spec.start = [&](kestrel::runtime::Node& node, const kestrel::Config& config) {
    kestrel::Config c = config;  // shares the document: keys read here count for finish()
    if (!flight_area.empty()) {
      const auto area = kestrel::planning::load_flight_area(kestrel::scenario_path(flight_area));
      kestrel::planning::apply_flight_area(area, &c);
    }
    return std::make_shared<kestrel::planning::PlannerProcess>(node, c);
  };
  return kestrel::runtime::run_component(argc, argv, spec);
}
