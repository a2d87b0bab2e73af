#include "kestrel/planning/replan_config.hpp"

#include <stdexcept>
#include <string>

namespace kestrel::planning {
namespace {

void require(bool ok, const char* field, const char* what) {
  if (!ok) throw std::invalid_argument(std::string("ReplanConfig.") + field + ": " + what);
}

}  // namespace

void ReplanConfig::validate() const {
  require(period_s > 0.0, "period_s", "must be positive");
  require(latency_s >= 0.0 && latency_s < 1.0, "latency_s", "must be in [0, 1) s");
  require(max_tracking_error_m > 0.0, "max_tracking_error_m", "must be positive");
  require(goal_tolerance_m > 0.0, "goal_tolerance_m", "must be positive");
  require(goal_speed_tolerance_mps > 0.0, "goal_speed_tolerance_mps", "must be positive");
  require(no_replan_distance_m >= 0.0, "no_replan_distance_m", "must be >= 0");
  require(local_target_distance_m > 0.5, "local_target_distance_m", "must be > 0.5 m");
  require(emergency_timeout_s >= 0.0, "emergency_timeout_s", "must be >= 0");
  require(brake.deceleration_mps2 > 0.0, "brake.deceleration_mps2", "must be positive");
  require(brake.max_control_acceleration_mps2 > 0.0, "brake.max_control_acceleration_mps2", "must be positive");
  require(escape_shrink_m >= 0.0, "escape_shrink_m", "must be >= 0");
  require(escape_horizon_m >= 0.0, "escape_horizon_m", "must be >= 0");
  require(escape_max_expansions > 0, "escape_max_expansions", "must be positive");
  require(odometry_timeout_s > 0.0, "odometry_timeout_s", "must be positive");
  require(map_timeout_s > 0.0, "map_timeout_s", "must be positive");
  require(obstacles_timeout_s > 0.0, "obstacles_timeout_s", "must be positive");
  require(vehicle_status_timeout_s > 0.0, "vehicle_status_timeout_s", "must be positive");
  require(period_slack_s >= 0.0 && period_slack_s < period_s, "period_slack_s", "must be in [0, period_s)");
  require(fresh_obstacles_wait_s >= 0.0 && fresh_obstacles_wait_s <= period_s, "fresh_obstacles_wait_s",
          "must be in [0, period_s]");
  require(all_finite(bounds_min_m) && all_finite(bounds_max_m) && (bounds_min_m.array() < bounds_max_m.array()).all(),
          "bounds_min_m", "must be finite and below bounds_max_m on every axis");
  require(obstacles.min_semi_axis_m > 0.0, "obstacles.min_semi_axis_m", "must be positive");
  require(obstacles.inflation_m >= 0.0, "obstacles.inflation_m", "must be >= 0");
  require(obstacles.max_speed_mps > 0.0, "obstacles.max_speed_mps", "must be positive");
  yaw.validate();
}

}  // namespace kestrel::planning
