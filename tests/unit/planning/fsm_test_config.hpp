// The configurations the replan state machine's tests start from: the library's defaults with an
// altitude band for the search and the check, and a 30 x 20 x 3 m room as the map bounds.
#pragma once

#include <Eigen/Core>

#include "kestrel/planning/planner.hpp"
#include "kestrel/planning/replan_fsm.hpp"

namespace kestrel::planning::test {

inline PlannerConfig planner_config_in_band(double min_altitude_m, double max_altitude_m) {
  PlannerConfig c;
  c.search.min_altitude_m = c.check.min_altitude_m = min_altitude_m;
  c.search.max_altitude_m = c.check.max_altitude_m = max_altitude_m;
  return c;
}

inline ReplanConfig replan_config_in_room() {
  ReplanConfig r;
  r.bounds_min_m = Eigen::Vector3d(-10, -10, 0);
  r.bounds_max_m = Eigen::Vector3d(20, 10, 3);
  return r;
}

}  // namespace kestrel::planning::test
