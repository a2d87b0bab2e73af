// Reads config/planner.yaml (every key documented there, with unit and range) into the library's
// configuration structs. Strict: a missing, ill-typed or out-of-range key throws
// kestrel::ConfigError naming file and key; the caller runs root.finish() afterwards to reject
// keys nobody read. The same limits feed the search, the optimiser and the checks, so they
// cannot disagree.
#pragma once

#include "kestrel/common/config.hpp"
#include "kestrel/planning/planner.hpp"
#include "kestrel/planning/replan_fsm.hpp"

namespace kestrel::planning {

// The kestrel-planner process's own keys (section `process:`).
struct ProcessParameters {
  double step_rate_hz = 30.0;       // the state machine runs this often, and on every map, obstacle list and goal
  double status_rate_hz = 5.0;      // planner/status at least this often, and on every replan
  bool plan_from_setpoints = true;  // read vehicle/setpoint: plans join what the bridge commands
  bool obstacles_required = true;   // ReplanConfig::obstacles_required for the process's state machine
  // Where the moving obstacles come from: perception/obstacles (flight), the simulator's true
  // agents on sim/obstacles (the system benchmark's upper bound), or nowhere (the ablation
  // without dynamic handling: only the map; obstacles_required must then be false).
  enum class ObstaclesSource { kPerception, kSim, kNone };
  ObstaclesSource obstacles_source = ObstaclesSource::kPerception;
};

struct PlannerParameters {
  PlannerConfig planner;
  ReplanConfig replan;  // as in-process callers use it (obstacles not required, no period slack)
  ProcessParameters process;
};

// The state machine's configuration in kestrel-planner: obstacles required as the file says, and a
// periodic replan due half a step early (the steps come from a timer that wakes a little late now
// and then; without the slack a replan would slip a whole step).
ReplanConfig process_replan_config(const PlannerParameters& p);

PlannerParameters load_planner_parameters(const Config& root);

}  // namespace kestrel::planning
