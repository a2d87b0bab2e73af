// The replan state machine's step: one input assessment, then the phases in order (replan_fsm.hpp);
// the replanning phase itself is in replan_fsm_replan.cpp, the geometry in replan_fsm_geometry.cpp.
#include "kestrel/planning/replan_fsm.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

#include "kestrel/planning/brake.hpp"

namespace kestrel::planning {

const char* to_string(PlannerState s) {
  switch (s) {
    case PlannerState::kWaitingForGoal: return "WAITING_FOR_GOAL";
    case PlannerState::kPlanning: return "PLANNING";
    case PlannerState::kExecuting: return "EXECUTING";
    case PlannerState::kEmergencyStop: return "EMERGENCY_STOP";
    case PlannerState::kGoalReached: return "GOAL_REACHED";
    case PlannerState::kFailed: return "FAILED";
  }
  return "?";
}

ReplanFsm::ReplanFsm(const PlannerConfig& planner, const ReplanConfig& replan)
    : planner_config_(planner), config_(replan), planner_(planner) {
  config_.validate();
  if (!(config_.local_target_distance_m < planner.search.horizon_m + 1e-9))
    throw std::invalid_argument("ReplanConfig.local_target_distance_m: must not exceed the search horizon");
}

void ReplanFsm::set_goal(const Eigen::Vector3d& goal) {
  pending_goal_ = goal;
  pending_cancel_ = false;
  goal_waits_for_airborne_ = false;
}

void ReplanFsm::cancel_goal() {
  pending_goal_.reset();
  pending_cancel_ = true;
}

StepOutput ReplanFsm::step(const FsmInputs& in) {
  if (!std::isfinite(in.now_s)) {
    StepOutput out;
    status_.last_failure = "step with a non-finite time ignored";
    out.status = status_;
    return out;
  }
  Step s{in, assess_inputs(in, config_)};
  s.grid = s.inputs.map_fresh ? in.grid : nullptr;
  transitions_.clear();
  take_obstacles(s);
  [&] {
    if (rest_while_not_flying(s)) return;
    take_goal_commands(s);
    if (!goal_) return;
    if (stop_for_bad_inputs(s)) return;
    if (!s.repaired.describe().empty()) status_.last_failure = s.repaired.describe();
    if (refuse_goal_on_the_map(s)) return;
    check_current_trajectory(s);
    if (hold_at_the_goal(s)) return;
    if (!choose_replan_reason(s)) return;
    replan(s);
  }();
  s.out.status = status_;
  s.out.inputs = s.inputs;
  s.out.transitions = std::move(transitions_);
  transitions_.clear();
  return std::move(s.out);
}

void ReplanFsm::transition(PlannerState to, std::string why) {
  if (to != status_.state) {
    transitions_.push_back({status_.state, to, why});
    ++status_.transitions;
    status_.state = to;
  }
  status_.state_reason = std::move(why);
}

void ReplanFsm::take_obstacles(Step& s) {
  obstacles_ = s.in.obstacles && s.inputs.obstacles_usable()
                   ? sanitize_obstacles(*s.in.obstacles, config_.obstacles, &s.repaired)
                   : std::vector<MovingEllipsoid>{};
  status_.repaired_obstacles += static_cast<uint32_t>(s.repaired.total());
  // Has an obstacle list arrived since the previous step? (Periodic replans wait for one.)
  s.new_obstacles = s.in.obstacles_stamp_s && s.in.obstacles_stamp_s != last_obstacles_stamp_s_;
  last_obstacles_stamp_s_ = s.in.obstacles_stamp_s;
}

// On the ground or landing the bridge follows no trajectory: the trajectory and the goal are
// dropped once, and the machine waits without judging its inputs (the map and the obstacles stop
// when the camera sees the floor). A goal given meanwhile is checked for what needs no map and
// kept, then planned as a new goal once the vehicle is airborne (or its state unknown): a mission
// may send the goal before the take-off, and a plan from the ground, below the band, would fail.
bool ReplanFsm::rest_while_not_flying(Step& s) {
  if (!s.inputs.vehicle_rests()) {
    resting_ = false;
    return false;
  }
  const std::string where = s.inputs.vehicle_landing ? "vehicle landing" : "vehicle on the ground";
  if (!resting_) {
    resting_ = true;
    goal_.reset();
    current_.reset();
    current_is_brake_ = unsafe_ = turning_ = false;
    transition(PlannerState::kWaitingForGoal, where);
  }
  if (pending_cancel_) {
    pending_cancel_ = false;
    transition(PlannerState::kWaitingForGoal, where);
  }
  if (pending_goal_ && !goal_waits_for_airborne_) {
    std::string why;
    if (goal_refused(*pending_goal_, nullptr, &why)) {
      pending_goal_.reset();
      ++status_.rejected_goals;
      status_.last_failure = why;
      transition(PlannerState::kFailed, why);  // the answer stays until the next goal
    } else {
      status_.goal = *pending_goal_;  // kept pending: planned once airborne
      goal_waits_for_airborne_ = true;
      transition(PlannerState::kWaitingForGoal, where + ": goal kept until it is airborne");
    }
  }
  // The reason follows the phase (landing, then on the ground); a refusal stays until a new goal.
  if (status_.state != PlannerState::kFailed)
    transition(PlannerState::kWaitingForGoal, pending_goal_ ? where + ": goal kept until it is airborne" : where);
  return true;
}

void ReplanFsm::take_goal_commands(Step& s) {
  const double now = s.in.now_s;
  if (pending_cancel_) {
    pending_cancel_ = false;
    goal_.reset();
    transition(PlannerState::kWaitingForGoal, "goal cancelled");
    if (brake_needed(now)) brake(s, "goal cancelled");
  }
  if (pending_goal_ && goal_waits_for_airborne_) {
    if (s.inputs.vehicle_known && !s.inputs.vehicle_airborne) return;  // taking off
    goal_waits_for_airborne_ = false;
  }
  if (pending_goal_) {
    const Eigen::Vector3d g = *pending_goal_;
    pending_goal_.reset();
    std::string why;
    if (goal_refused(g, s.grid, &why)) {
      ++status_.rejected_goals;
      goal_.reset();
      if (brake_needed(now)) brake(s, why);
      transition(PlannerState::kFailed, why);
      status_.last_failure = why;
    } else {
      goal_ = g;
      status_.goal = g;
      if (status_.state != PlannerState::kExecuting) transition(PlannerState::kPlanning, "new goal");
      s.reason = "goal";
    }
  }
}

bool ReplanFsm::stop_for_bad_inputs(Step& s) {
  const InputAssessment& a = s.inputs;
  if (a.plannable()) return false;
  const std::string why = a.problem();
  if (!a.odometry_ok()) ++status_.bad_odometry;
  if (!a.map_fresh) ++status_.stale_map;
  if (!a.obstacles_ok()) ++status_.stale_obstacles;
  if (brake_needed(s.in.now_s)) emergency_stop(s, why + ": braking");
  status_.last_failure = why;
  return true;
}

// The map may now show the goal inside an obstacle.
bool ReplanFsm::refuse_goal_on_the_map(Step& s) {
  std::string why;
  if (!goal_refused(*goal_, s.grid, &why)) return false;
  ++status_.rejected_goals;
  goal_.reset();
  if (brake_needed(s.in.now_s)) brake(s, why);
  transition(PlannerState::kFailed, why);
  status_.last_failure = why;
  return true;
}

// Is what we are flying still safe? Sets unsafe_ (and when it became so) and whether the vehicle
// drifted off the trajectory.
void ReplanFsm::check_current_trajectory(Step& s) {
  if (!current_) {
    unsafe_ = false;
    return;
  }
  const double now = s.in.now_s;
  const PredictedObstacles check_obstacles = check_predictions(now);
  const UniformBspline spline = current_->position_spline();
  const bool ends_at_rest = spline.velocity(spline.end_time()).norm() < 0.1;
  // A trajectory ending at rest is held at its end: that hold is checked hold_check_s ahead
  // of now for as long as it lasts (a walker may come at a vehicle long after it arrived).
  const double check_end =
      ends_at_rest ? std::max(spline.end_time(), now) + planner_config_.hold_check_s : spline.end_time();
  s.current_check = check_trajectory(spline, now, check_end, s.grid, &check_obstacles, planner_config_.check);
  const bool unsafe = !s.current_check.collision_free();
  if (unsafe && !unsafe_) unsafe_since_s_ = now;
  unsafe_ = unsafe;
  // While the commanded stream is known, plans join it whatever the tracking error (the flight
  // controller closes that error; a plan from odometry would make the commands jump).
  s.tracking_lost = !s.inputs.commanded_fresh &&
                    (s.in.odometry->position - spline.position(now)).norm() > config_.max_tracking_error_m;
}

bool ReplanFsm::hold_at_the_goal(Step& s) {
  const Odometry& odom = *s.in.odometry;
  const bool at_goal = (odom.position - *goal_).norm() <= config_.goal_tolerance_m &&
                       odom.velocity.norm() <= config_.goal_speed_tolerance_mps;
  if (!at_goal) return false;
  // A goal where the vehicle already hovers (a hold command, or a goal given at rest within
  // goal_tolerance_m): nothing was planned, so nothing would be checked and a walker could walk
  // into the hovering vehicle. Command the hold - a stop from the commanded state, at rest at
  // once at these speeds - so the next steps guard it like any held end.
  if (!current_) {
    const Start st = plan_start(s, true);
    Trajectory t = brake_trajectory(st.state, st.time_s, config_.brake);
    if (config_.yaw.enabled) t.yaw_control_points.assign(t.control_points.size(), st.yaw);
    publish(std::move(t), &s.out);
    current_is_brake_ = false;
  }
  // At the goal the vehicle holds it, and keeps guarding the hold: a walker coming at the
  // hovering vehicle makes it unsafe, and the vehicle gets out of the way (the escape plans, as
  // the goal itself is then inside his predicted ellipsoid) and comes back after.
  if (unsafe_) return false;
  transition(PlannerState::kGoalReached, "goal reached");
  return true;
}

bool ReplanFsm::choose_replan_reason(Step& s) {
  if (!s.reason.empty()) return true;
  const double now = s.in.now_s;
  const double since = now - last_plan_attempt_s_;
  const bool period_due = since >= config_.period_s - config_.period_slack_s - 1e-9 &&
                          (!config_.obstacles_required || s.new_obstacles ||
                           since >= config_.period_s + config_.fresh_obstacles_wait_s - 1e-9);
  const PlannerState state = status_.state;
  if (state == PlannerState::kPlanning && period_due) {
    s.reason = "start";
  } else if (unsafe_ && state != PlannerState::kPlanning) {
    s.reason = "collision predicted: " + s.current_check.describe();
  } else if (s.tracking_lost) {
    s.reason = "tracking error";
  } else if (state == PlannerState::kEmergencyStop && period_due) {
    s.reason = "recover";
  } else if (state == PlannerState::kExecuting && period_due) {
    const bool ends_at_goal =
        current_ && (current_->control_points.back() - *goal_).norm() < 1e-6 && !current_is_brake_;
    const bool near_goal = (s.in.odometry->position - *goal_).norm() < config_.no_replan_distance_m;
    if (!(near_goal && ends_at_goal)) s.reason = "period";
  }
  return !s.reason.empty();
}

bool ReplanFsm::brake(Step& s, const std::string& why) {
  status_.last_failure = why;
  if (!current_ && !s.inputs.odometry_finite) return false;
  // While the bridge is not flying our trajectory but a rule of its own (hold, take-off, its own
  // brake), that rule already stops the vehicle: nothing to publish.
  if (!s.inputs.follows_commanded()) {
    const Start st = plan_start(s, !current_);
    const PredictedObstacles predicted = check_predictions(s.in.now_s);
    BrakeOptions options;
    options.limits = config_.brake;
    options.grid = s.grid;
    options.obstacles = &predicted;
    options.band = planner_config_.check;
    options.max_speed_mps = planner_config_.search.max_velocity_mps;
    Trajectory t = evasive_brake_trajectory(st.state, st.time_s, options);
    if (config_.yaw.enabled) t.yaw_control_points.assign(t.control_points.size(), st.yaw);
    publish(std::move(t), &s.out);
  }
  current_is_brake_ = true;
  unsafe_ = false;
  last_brake_s_ = s.in.now_s;
  if (status_.state != PlannerState::kEmergencyStop) ++status_.emergency_stops;
  return true;
}

void ReplanFsm::emergency_stop(Step& s, const std::string& why) {
  if (brake(s, why)) transition(PlannerState::kEmergencyStop, why);
}

void ReplanFsm::publish(Trajectory t, StepOutput* out) {
  t.trajectory_id = ++status_.trajectory_id;
  current_ = t;
  out->trajectory = std::move(t);
}

}  // namespace kestrel::planning
