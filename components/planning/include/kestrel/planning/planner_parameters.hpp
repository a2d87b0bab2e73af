// config/planner.yaml into the library's configuration structs. Each key is declared once
// (declare_parameters, planner_parameters.cpp: unit, range, meaning; its default is the field's
// initializer), and the loader, the shipped file and the README's table come from that
// declaration (common/parameters.hpp). Strict: a missing, ill-typed or out-of-range key throws
// kestrel::ConfigError naming file and key; the caller runs root.finish() afterwards to reject
// keys nobody read. The same limits feed the search, the optimiser and the checks, so they
// cannot disagree.
#pragma once

#include "kestrel/common/config.hpp"
#include "kestrel/common/parameters.hpp"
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

// The keys that feed several stages (search, optimiser, checks): their one value each.
struct SharedLimits {
  double max_velocity_mps = 2.5;       // v_m
  double max_acceleration_mps2 = 3.0;  // a_m
  double min_altitude_m = 0.5;         // the flight band in world z
  double max_altitude_m = 2.0;
  bool unknown_is_occupied = false;
  double bounds_margin_m = 0.3;        // the flight box lies this far inside the map bounds horizontally
};

struct PlannerParameters {
  SharedLimits limits;
  PlannerConfig planner;
  ReplanConfig replan;  // as in-process callers use it (obstacles not required, no period slack)
  ProcessParameters process;
};

// The state machine's configuration in kestrel-planner: obstacles required as the file says, and a
// periodic replan due half a step early (the steps come from a timer that wakes a little late now
// and then; without the slack a replan would slip a whole step).
ReplanConfig process_replan_config(const PlannerParameters& p);

// Every key of config/planner.yaml, bound to the fields of `p`.
void declare_parameters(ParameterDeclarations& d, PlannerParameters& p);
PlannerParameters load_planner_parameters(const Config& root);
// The declared defaults with the shared limits applied (what config/planner.yaml ships).
PlannerParameters default_planner_parameters();
// The declarations, for the shipped file and the README (kestrel-planner --print-params).
ParameterDocs planner_parameter_docs();

}  // namespace kestrel::planning
