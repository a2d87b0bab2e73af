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

struct PlannerParameters {
  PlannerConfig planner;
  ReplanConfig replan;
};

PlannerParameters load_planner_parameters(const Config& root);

}  // namespace kestrel::planning
