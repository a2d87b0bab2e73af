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
// On the ground or landing (FsmInputs::vehicle, kestrel-fc-bridge's vehicle/status: phases in
// which the bridge follows no trajectory) the machine rests: it drops its trajectory and goal,
// waits in WAITING_FOR_GOAL ("vehicle on the ground", "vehicle landing") without judging its
// inputs, and keeps a goal given meanwhile (refusing at once one that is not finite or outside
// the bounds, box or band) until the vehicle is airborne, when it is planned as a new goal.
// Without a vehicle state it flies as it always did.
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
// (and, when required, a missing or stale obstacle list) stop planning (brake if moving);
// degenerate ellipsoids are repaired (input_checks.hpp). Every case is counted and named in the
// status. Not thread safe.
//
// A step judges its inputs once (assess_inputs, fsm_inputs.hpp) and runs its phases in order:
// the rest on the ground, goal commands, bad inputs, the goal against the map, the current trajectory's check, the held
// goal, the replan's reason, the replan (replan_fsm.cpp, replan_fsm_replan.cpp). Every state
// change goes through transition(), which records it (StepOutput::transitions), counts it and
// keeps its reason (PlannerStatusReport::state_reason, planner/status's state_reason).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "kestrel/common/ellipsoid.hpp"
#include "kestrel/mapping/local_grid.hpp"
#include "kestrel/planning/fsm_inputs.hpp"
#include "kestrel/planning/planner.hpp"
#include "kestrel/planning/predicted_obstacles.hpp"
#include "kestrel/planning/replan_config.hpp"
#include "kestrel/planning/trajectory_checker.hpp"
#include "kestrel/planning/trajectory_types.hpp"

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

// Mirrors kestrel_msgs/PlannerStatus (plus input counters the health report carries).
struct PlannerStatusReport {
  PlannerState state = PlannerState::kWaitingForGoal;
  std::string state_reason;  // why the machine is in `state` (its last transition's reason)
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
  uint32_t transitions = 0;      // state changes
};

struct StateTransition {
  PlannerState from, to;
  std::string why;
};

struct StepOutput {
  std::optional<Trajectory> trajectory;  // publish when set
  PlannerStatusReport status;
  InputAssessment inputs;                 // how this step judged its inputs
  std::vector<StateTransition> transitions;  // this step's state changes, in order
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
  // One step's inputs, their assessment and what the phases found and decided so far.
  struct Step {
    Step(const FsmInputs& inputs_in, const InputAssessment& assessment) : in(inputs_in), inputs(assessment) {}
    const FsmInputs& in;
    InputAssessment inputs;
    const mapping::LocalGrid* grid = nullptr;  // the map when fresh
    ObstacleSanitizeReport repaired;
    bool new_obstacles = false;  // an obstacle list arrived since the previous step
    std::string reason;          // why it replans, once known
    CheckResult current_check;   // the current trajectory's check
    bool tracking_lost = false;
    StepOutput out;
  };

  // The phases of a step, in the order step() runs them; each returns true when the step ends there.
  void take_obstacles(Step& s);
  bool rest_while_not_flying(Step& s);
  void take_goal_commands(Step& s);
  bool stop_for_bad_inputs(Step& s);
  bool refuse_goal_on_the_map(Step& s);
  void check_current_trajectory(Step& s);
  bool hold_at_the_goal(Step& s);
  bool choose_replan_reason(Step& s);
  void replan(Step& s);
  // Parts of replan().
  PlanRequest plan_request(const Step& s, const Start& start);
  bool turn_toward_the_goal_first(Step& s, const Start& start, const PlanRequest& req);
  PlanResult plan_with_escapes(Step& s, const PlanRequest& req);
  void take_plan_result(Step& s, const Start& start, PlanResult res);

  // Every state change: records it in the step's output, counts it and keeps its reason. A call
  // with the state unchanged only updates the reason.
  void transition(PlannerState to, std::string why);
  // Brakes from plan_start() with an evasive brake, or, while the bridge flies a rule of its own,
  // leaves the stop to it; counts an emergency stop unless already in one. The caller moves to the
  // state it lands in. false: no trajectory and no usable odometry, nothing to brake from (the
  // flight controller keeps holding).
  bool brake(Step& s, const std::string& why);
  void emergency_stop(Step& s, const std::string& why);  // brake(), then EMERGENCY_STOP
  void publish(Trajectory t, StepOutput* out);

  // from_odometry: ignore the current trajectory (none, or the vehicle drifted off it). A fresh
  // commanded state not sampled from this planner's trajectories takes precedence over both.
  Start plan_start(const Step& s, bool from_odometry) const;
  bool goal_refused(const Eigen::Vector3d& goal, const mapping::LocalGrid* grid, std::string* why) const;
  // The goal, or a point local_target_distance_m toward it; *is_goal tells which.
  Eigen::Vector3d local_target(const Eigen::Vector3d& from, const mapping::LocalGrid* grid, bool* is_goal) const;
  bool trajectory_moving(double t) const;
  bool brake_needed(double now) const { return trajectory_moving(now) && !current_is_brake_; }
  Eigen::Vector3d prediction_min() const;
  Eigen::Vector3d prediction_max() const;
  // The current obstacles predicted from `now` with the final check's clearance (safety checks, brakes).
  PredictedObstacles check_predictions(double now) const;

  PlannerConfig planner_config_;
  ReplanConfig config_;
  Planner planner_;
  PlannerStatusReport status_;
  std::vector<StateTransition> transitions_;  // the running step's
  std::optional<Eigen::Vector3d> pending_goal_;
  bool pending_cancel_ = false;
  std::optional<Eigen::Vector3d> goal_;
  std::optional<Trajectory> current_;
  bool current_is_brake_ = false;
  bool resting_ = false;  // dropped everything: the vehicle is on the ground or landing
  bool goal_waits_for_airborne_ = false;  // pending_goal_ was given on the ground and checked there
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
