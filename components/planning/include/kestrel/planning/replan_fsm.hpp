// The replan state machine (planner issue item 3), driven by explicit time and inputs so tests
// and benchmarks run it deterministically and faster than real time; kestrel-planner wraps it.
//
//   WAITING_FOR_GOAL --goal--> PLANNING --plan--> EXECUTING --(goal within tolerance)--> GOAL_REACHED
//                              ^   |                 |  replan every period_s, and at once when the
//                              |   | (goal invalid)  |  current trajectory is predicted to collide
//                              |   v                 v  (map or moving ellipsoid at its own time)
//                              | FAILED      EMERGENCY_STOP: (evasive) brake when no safe plan was
//                              |                found within emergency_timeout_s of the trajectory
//                              +-- plan ------------+ becoming unsafe, or when the inputs go bad
//
// While the current trajectory is unsafe and no plan reaches the (local) goal, escape plans are
// tried before braking: one that only needs to get escape_horizon_m away, then one that also gives
// up escape_shrink_m of the obstacles' inflation. A walker keeps walking into a vehicle that
// stopped, so moving out of the way is the safer act.
//
// Each plan starts from the state on the current trajectory latency_s ahead of now (so the new
// trajectory joins the old one continuously when it takes over at its start time), or from
// odometry when there is no trajectory or the vehicle has drifted more than max_tracking_error_m.
// When the caller says what the flight controller is commanded (FsmInputs::commanded) and that
// is not one of this planner's trajectories (the bridge holds, takes off or brakes on its own),
// plans start from that commanded state instead, so the bridge can switch to them without a jump.
// While such a commanded state is known, a tracking error never restarts a plan from odometry
// (the flight controller closes that error; a plan from odometry would make the commanded stream
// jump). A goal farther than local_target_distance_m is approached through a local target on the way
// (inside the map, out of inflated voxels), reached at whatever velocity is best (free end).
// With yaw.turn_first_rad, a vehicle at rest (slower than yaw.min_speed_mps) first stops exactly
// from its state and turns in place to face a (local) goal that lies farther off its heading
// (odometry yaw) than that: the depth camera looks forward only.
//
// Bad input never produces a trajectory through an obstacle and never throws: a goal that is not
// finite, outside the map bounds or (when the map covers it) inside an inflated voxel is refused
// (FAILED, the vehicle holds or brakes); non-finite or stale odometry, a missing or stale map
// (and, when required, a missing or stale obstacle list) stop planning (brake if moving); degenerate ellipsoids are repaired (input_checks.hpp). Every
// case is counted and named in the status. Not thread safe.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "kestrel/common/ellipsoid.hpp"
#include "kestrel/mapping/local_grid.hpp"
#include "kestrel/planning/input_checks.hpp"
#include "kestrel/planning/planner.hpp"
#include "kestrel/planning/predicted_obstacles.hpp"
#include "kestrel/planning/trajectory_types.hpp"
#include "kestrel/planning/yaw_planner.hpp"

namespace kestrel::planning {

// Values are kestrel_msgs/PlannerStatus's constants.
enum class PlannerState : uint8_t {
  kWaitingForGoal = 0,
  kPlanning = 1,
  kExecuting = 2,
  kEmergencyStop = 3,
  kGoalReached = 4,
  kFailed = 5,
};
const char* to_string(PlannerState s);

struct ReplanConfig {
  double period_s = 0.1;                 // periodic replanning (10 Hz)
  double latency_s = 0.05;               // a plan starts this far ahead of now
  double max_tracking_error_m = 0.5;     // farther from the trajectory: replan from odometry
  double goal_tolerance_m = 0.3;         // goal reached within this distance ...
  double goal_speed_tolerance_mps = 0.3;  // ... and below this speed
  double no_replan_distance_m = 1.0;     // no periodic replans this close to the goal while safe
  double local_target_distance_m = 4.0;  // farther goals are approached through a local target
  double emergency_timeout_s = 0.3;      // unsafe and no safe plan for this long: brake
  double brake_deceleration_mps2 = 4.0;
  // Brake B-splines keep their acceleration control points within this (brake.hpp), below
  // kestrel-fc-bridge's trajectory.max_acceleration_mps2 (6), which refuses anything above.
  double brake_max_control_acceleration_mps2 = 5.5;
  // Escape: while the trajectory is unsafe and no plan reaches the (local) goal, a plan that only
  // gets escape_horizon_m away is tried, then one that also gives up escape_shrink_m of the
  // obstacles' inflation, before braking in place — a walker keeps walking into a vehicle that
  // stopped. 0 disables either.
  double escape_horizon_m = 1.5;
  double escape_shrink_m = 0.15;
  int escape_max_expansions = 100;  // search budget of each escape attempt (keeps a bad step's time bounded)
  double odometry_timeout_s = 0.2;
  double map_timeout_s = 0.5;
  // Moving obstacles: when required, a missing or stale obstacle list (FsmInputs::obstacles_stamp_s
  // older than obstacles_timeout_s) stops planning like a stale map does. Off by default for
  // in-process callers that hand over known obstacles (benchmarks, tests); kestrel-planner
  // turns it on (process.obstacles_required).
  bool obstacles_required = false;
  double obstacles_timeout_s = 0.3;
  // A periodic replan is due this much before period_s has passed: absorbs the jitter of a
  // caller that steps on a timer (kestrel-planner: half its step interval). 0: exact.
  double period_slack_s = 0.0;
  // When obstacles are required, a periodic replan (and an emergency-stop recovery) that falls due
  // between two obstacle lists waits for the next one, up to this long past due: plans then use a
  // list that is one perception latency old, not up to one camera frame older (the depth ->
  // trajectory latency). A replan for a predicted collision never waits. 0: replan when due.
  double fresh_obstacles_wait_s = 0.0;
  Eigen::Vector3d bounds_min_m = Eigen::Vector3d(-1e3, -1e3, 0.0);  // the map: goals must lie inside
  Eigen::Vector3d bounds_max_m = Eigen::Vector3d(1e3, 1e3, 10.0);
  // Predict moving obstacles as stopping at the map bounds (the room's walls) instead of walking
  // through them.
  bool bound_predictions = true;
  ObstacleSanitizeConfig obstacles;
  YawConfig yaw;
  void validate() const;
};

struct Odometry {
  double stamp_s = 0.0;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
  double yaw_rad = 0.0;
};

// What the flight controller is being commanded right now (kestrel-fc-bridge's vehicle/setpoint).
// While the bridge flies its own rule (hold, take-off, brake) rather than one of this planner's
// trajectories, plans start from this state, so the bridge can switch to them without a jump.
struct CommandedState {
  double stamp_s = 0.0;  // when the setpoint was commanded
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
  Eigen::Vector3d acceleration = Eigen::Vector3d::Zero();
  double yaw_rad = 0.0;
  double yaw_rate_radps = 0.0;
  bool from_planner = false;  // a sample of one of this planner's trajectories
};

struct FsmInputs {
  double now_s = 0.0;
  std::optional<Odometry> odometry;                         // latest received, if any
  const mapping::LocalGrid* grid = nullptr;                 // latest local map, if any
  double grid_stamp_s = 0.0;
  const std::vector<MovingEllipsoid>* obstacles = nullptr;  // latest moving obstacles (stamps inside)
  // When the latest obstacle list was measured (its depth stamp); nullopt: none received yet.
  // Only read when ReplanConfig::obstacles_required.
  std::optional<double> obstacles_stamp_s;
  // Ignored when older than odometry_timeout_s, or when it samples one of this planner's
  // trajectories (from_planner: the planner's own trajectory is the exact continuation then).
  std::optional<CommandedState> commanded;
};

// Mirrors kestrel_msgs/PlannerStatus (plus input counters the health report carries).
struct PlannerStatusReport {
  PlannerState state = PlannerState::kWaitingForGoal;
  Eigen::Vector3d goal = Eigen::Vector3d::Zero();
  Eigen::Vector3d local_target = Eigen::Vector3d::Zero();
  uint32_t trajectory_id = 0;
  uint32_t replans = 0;
  uint32_t failures = 0;
  double search_ms = 0.0, optimize_ms = 0.0, check_ms = 0.0, total_ms = 0.0;  // last replan
  std::string last_failure;
  uint32_t bad_odometry = 0, stale_map = 0, repaired_obstacles = 0, rejected_goals = 0, emergency_stops = 0;
  uint32_t escapes = 0;  // escape plans flown
  uint32_t stale_obstacles = 0;  // steps with a goal but a missing or stale obstacle list (when required)
};

struct StepOutput {
  std::optional<Trajectory> trajectory;  // publish when set
  PlannerStatusReport status;
  bool replanned = false;                 // a plan was attempted this step
  std::optional<PlanResult> plan;         // its result (timings, failure)
  std::string reason;                     // why it replanned: "goal", "period", "collision", ...
};

class ReplanFsm {
 public:
  ReplanFsm(const PlannerConfig& planner, const ReplanConfig& replan);

  // Takes effect at the next step (validated there). A new goal replaces the old one.
  void set_goal(const Eigen::Vector3d& goal);
  void cancel_goal();
  StepOutput step(const FsmInputs& inputs);

  PlannerState state() const { return status_.state; }
  const std::optional<Trajectory>& current_trajectory() const { return current_; }
  const PlannerStatusReport& status() const { return status_; }

 private:
  struct Start {
    double time_s;
    BoundaryState state;
    double yaw, yaw_rate;
  };
  // from_odometry: ignore the current trajectory (none, or the vehicle drifted off it). A fresh
  // commanded state not sampled from this planner's trajectories takes precedence over both.
  Start plan_start(const FsmInputs& in, bool from_odometry) const;
  bool follows_commanded(const FsmInputs& in) const;
  bool commanded_fresh(const FsmInputs& in) const;
  bool goal_refused(const Eigen::Vector3d& goal, const mapping::LocalGrid* grid, std::string* why) const;
  // The goal, or a point local_target_distance_m toward it; *is_goal tells which.
  Eigen::Vector3d local_target(const Eigen::Vector3d& from, const mapping::LocalGrid* grid, bool* is_goal) const;
  void publish(Trajectory t, StepOutput* out);
  void brake(const FsmInputs& in, const std::string& why, StepOutput* out);
  bool trajectory_moving(double t) const;
  Eigen::Vector3d prediction_min() const;
  Eigen::Vector3d prediction_max() const;
  // The current obstacles predicted from `now` with the final check's clearance (safety checks, brakes).
  PredictedObstacles check_predictions(double now) const;

  PlannerConfig planner_config_;
  ReplanConfig config_;
  Planner planner_;
  PlannerStatusReport status_;
  std::optional<Eigen::Vector3d> pending_goal_;
  bool pending_cancel_ = false;
  std::optional<Eigen::Vector3d> goal_;
  std::optional<Trajectory> current_;
  bool current_is_brake_ = false;
  double last_plan_attempt_s_ = -1e300;
  std::optional<double> last_obstacles_stamp_s_;  // the list the previous step saw
  double last_brake_s_ = -1e300;
  double unsafe_since_s_ = 0.0;  // when the current trajectory was first found unsafe
  bool unsafe_ = false;
  bool turning_ = false;        // a turn in place toward turn_heading_ is published
  double turn_heading_ = 0.0;
  double last_turn_s_ = -1e300;
  std::vector<MovingEllipsoid> obstacles_;
};

}  // namespace kestrel::planning
