// The replan state machine's parameters (replan_fsm.hpp); kestrel-planner loads them from
// config/planner.yaml (planner_parameters.hpp), in-process callers start from these defaults.
#pragma once

#include <Eigen/Core>

#include "kestrel/planning/brake.hpp"
#include "kestrel/planning/input_checks.hpp"
#include "kestrel/planning/yaw_planner.hpp"

namespace kestrel::planning {

struct ReplanConfig {
  double period_s = 0.1;                 // periodic replanning (10 Hz)
  double latency_s = 0.05;               // a plan starts this far ahead of now
  double max_tracking_error_m = 0.5;     // farther from the trajectory: replan from odometry
  double goal_tolerance_m = 0.3;         // goal reached within this distance ...
  double goal_speed_tolerance_mps = 0.3;  // ... and below this speed
  double no_replan_distance_m = 1.0;     // no periodic replans this close to the goal while safe
  double local_target_distance_m = 4.0;  // farther goals are approached through a local target
  double emergency_timeout_s = 0.3;      // unsafe and no safe plan for this long: brake
  // Every brake, hold and turn in place, and the stopping time the emergency rule assumes
  // (emergency.brake_deceleration_mps2 and emergency.max_control_acceleration_mps2).
  BrakeLimits brake;
  // Escape: while the trajectory is unsafe and no plan reaches the (local) goal, a plan that only
  // gets escape_horizon_m away is tried, then one that also gives up escape_shrink_m of the
  // obstacles' inflation, before braking in place — a walker keeps walking into a vehicle that
  // stopped. 0 disables either.
  double escape_horizon_m = 1.5;
  double escape_shrink_m = 0.15;
  int escape_max_expansions = 100;  // search budget of each escape attempt (keeps a bad step's time bounded)
  double odometry_timeout_s = 0.2;  // odometry, and the commanded state, older than this are stale
  double map_timeout_s = 0.5;
  // Moving obstacles: when required, a missing or stale obstacle list (FsmInputs::obstacles_stamp_s
  // older than obstacles_timeout_s) stops planning like a stale map does. Off by default for
  // in-process callers that hand over known obstacles (benchmarks, tests); kestrel-planner
  // turns it on (process.obstacles_required). A stamped list that is stale is never used.
  bool obstacles_required = false;
  double obstacles_timeout_s = 0.3;
  // The vehicle's state (FsmInputs::vehicle, kestrel-fc-bridge's vehicle/status, published at
  // least every 0.5 s) older than this is unknown: the machine then behaves as without it.
  double vehicle_status_timeout_s = 2.0;
  // A periodic replan is due this much before period_s has passed: absorbs the jitter of a
  // caller that steps on a timer (kestrel-planner: half its step interval). 0: exact.
  double period_slack_s = 0.0;
  // When obstacles are required, a periodic replan (and an emergency-stop recovery) that falls due
  // between two obstacle lists waits for the next one, up to this long past due: plans then use a
  // list that is one perception latency old, not up to one camera frame older (the depth ->
  // trajectory latency). A replan for a predicted collision never waits. 0: replan when due.
  double fresh_obstacles_wait_s = 0.05;
  Eigen::Vector3d bounds_min_m = Eigen::Vector3d(-1e3, -1e3, 0.0);  // the map: goals must lie inside
  Eigen::Vector3d bounds_max_m = Eigen::Vector3d(1e3, 1e3, 10.0);
  // Predict moving obstacles as stopping at the map bounds (the room's walls) instead of walking
  // through them.
  bool bound_predictions = true;
  ObstacleSanitizeConfig obstacles;
  YawConfig yaw;
  void validate() const;  // throws std::invalid_argument naming the field
};

}  // namespace kestrel::planning
