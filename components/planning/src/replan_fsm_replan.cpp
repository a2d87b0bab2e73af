// The replan state machine's replanning phase: the request from the plan's start, the turn in
// place toward the goal, the plan with its escapes, and what a success or a failure leads to.
#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

#include "kestrel/planning/brake.hpp"
#include "kestrel/planning/replan_fsm.hpp"
#include "kestrel/planning/yaw_planner.hpp"

namespace kestrel::planning {

void ReplanFsm::replan(Step& s) {
  const Start start = plan_start(s, !current_ || s.tracking_lost);
  const PlanRequest req = plan_request(s, start);
  status_.local_target = req.goal_position;
  if (turn_toward_the_goal_first(s, start, req)) return;
  turning_ = false;
  PlanResult res = plan_with_escapes(s, req);
  last_plan_attempt_s_ = s.in.now_s;
  ++status_.replans;
  status_.search_ms = res.search_ms;
  status_.optimize_ms = res.optimize_ms;
  status_.check_ms = res.check_ms;
  status_.total_ms = res.total_ms;
  s.out.replanned = true;
  s.out.reason = s.reason;
  take_plan_result(s, start, std::move(res));
}

PlanRequest ReplanFsm::plan_request(const Step& s, const Start& start) {
  PlanRequest req;
  req.now_s = s.in.now_s;
  req.start_time_s = start.time_s;
  req.start = start.state;
  bool is_goal = false;
  req.goal_position = local_target(start.state.position, s.grid, &is_goal);
  req.free_end_velocity = !is_goal;
  req.grid = s.grid;
  req.obstacles = &obstacles_;
  req.prediction_bounds_min = prediction_min();
  req.prediction_bounds_max = prediction_max();
  req.obstacle_inflation_m = config_.obstacles.inflation_m;
  return req;
}

// From rest, face the (local) goal before flying toward it: the depth camera looks forward.
// true: turning (a turn in place is published when it is new, aims elsewhere or is a period old).
bool ReplanFsm::turn_toward_the_goal_first(Step& s, const Start& start, const PlanRequest& req) {
  if (!(config_.yaw.enabled && config_.yaw.turn_first_rad > 0.0 && !unsafe_ &&
        start.state.velocity.norm() < config_.yaw.min_speed_mps))
    return false;
  const double now = s.in.now_s;
  const double yaw = s.in.odometry->yaw_rad;
  const Eigen::Vector2d d = (req.goal_position - start.state.position).head<2>();
  const double heading = std::atan2(d.y(), d.x());
  const double off = std::abs(std::remainder(heading - yaw, 2.0 * M_PI));
  if (!(d.norm() > config_.goal_tolerance_m && std::isfinite(yaw) && off > config_.yaw.turn_first_rad)) return false;
  if (!turning_ || std::abs(std::remainder(heading - turn_heading_, 2.0 * M_PI)) > 0.1 ||
      now - last_turn_s_ >= config_.period_s - config_.period_slack_s - 1e-9) {
    // Come to rest from the (slow) start state exactly, then hold; the yaw turns meanwhile.
    Trajectory t = brake_trajectory(start.state, start.time_s, config_.brake);
    t.yaw_control_points =
        turn_yaw_control_points(start.yaw, start.yaw_rate, heading, config_.yaw.max_rate_radps, t.knot_span_s);
    const std::size_t n = std::max(t.control_points.size(), t.yaw_control_points.size());
    t.control_points.resize(n, t.control_points.back());  // the held end: more equal points
    t.yaw_control_points.resize(n, t.yaw_control_points.back());
    publish(std::move(t), &s.out);
    current_is_brake_ = false;
    turning_ = true;
    turn_heading_ = heading;
    last_turn_s_ = now;
  }
  transition(PlannerState::kPlanning, "turning toward the goal first");
  status_.last_failure =
      "turning toward the goal first (" + std::to_string(static_cast<int>(off * 180.0 / M_PI)) + " deg off the heading)";
  s.out.reason = s.reason + " (turning first)";
  return true;
}

// The plan, and while in trouble (unsafe, or stopped in an emergency) and it fails, the escape
// plans: one that only needs to get escape_horizon_m away, then one with escape_shrink_m less of
// the obstacles' inflation. Timings add up over the attempts.
PlanResult ReplanFsm::plan_with_escapes(Step& s, const PlanRequest& req) {
  PlanResult res = planner_.plan(req);
  const bool in_trouble = unsafe_ || status_.state == PlannerState::kEmergencyStop;
  for (int attempt = 0; attempt < 2 && !res.success && in_trouble; ++attempt) {
    PlanRequest escape = req;
    escape.search_horizon_m = config_.escape_horizon_m;
    escape.obstacle_shrink_m = attempt == 1 ? config_.escape_shrink_m : 0.0;
    escape.search_max_expansions = config_.escape_max_expansions;
    if (escape.search_horizon_m <= 0.0 && escape.obstacle_shrink_m <= 0.0) continue;
    PlanResult next = planner_.plan(escape);
    next.search_ms += res.search_ms;
    next.optimize_ms += res.optimize_ms;
    next.check_ms += res.check_ms;
    next.total_ms += res.total_ms;
    if (next.success) {
      s.reason += attempt == 0 ? " (escape)" : " (escape with a thinner margin)";
      ++status_.escapes;
    } else {
      next.failure = res.failure + "; escape: " + next.failure;
    }
    res = std::move(next);
  }
  return res;
}

// A plan is flown at once. Without one, the current trajectory is kept unless it will not stop
// in time: unsafe for emergency_timeout_s (or the predicted hit nearer than the stopping time
// and a period), or ending in motion within the stopping time; then, or while still unsafe in
// an emergency stop a period after the last brake, the vehicle brakes.
void ReplanFsm::take_plan_result(Step& s, const Start& start, PlanResult res) {
  const double now = s.in.now_s;
  if (res.success) {
    Trajectory t = res.trajectory;
    if (config_.yaw.enabled)
      t.yaw_control_points = yaw_control_points(t.position_spline(), start.yaw, start.yaw_rate, config_.yaw);
    publish(std::move(t), &s.out);
    current_is_brake_ = false;
    unsafe_ = false;
    transition(PlannerState::kExecuting, "plan: " + s.out.reason);
  } else {
    ++status_.failures;
    status_.last_failure = res.failure;
    if (status_.state == PlannerState::kExecuting && current_) {
      const UniformBspline spline = current_->position_spline();
      const double speed = spline.velocity(now).norm();
      const double stop_time = speed / config_.brake.deceleration_mps2 + config_.latency_s;
      const bool out_of_time = unsafe_ && (now - unsafe_since_s_ >= config_.emergency_timeout_s ||
                                           s.current_check.time_s - now <= stop_time + config_.period_s);
      const bool ends_moving = spline.velocity(spline.end_time()).norm() > 0.1 &&
                               spline.end_time() - now <= stop_time + config_.emergency_timeout_s;
      if (out_of_time) emergency_stop(s, "no safe plan in time (" + res.failure + ")");
      else if (ends_moving) emergency_stop(s, "trajectory ends moving and no new plan (" + res.failure + ")");
    } else if (status_.state == PlannerState::kEmergencyStop && unsafe_ && now - last_brake_s_ >= config_.period_s) {
      // Still braking into trouble: choose the evasive manoeuvre again with what is known now.
      emergency_stop(s, "still unsafe and no plan (" + res.failure + ")");
    }
  }
  s.out.plan = std::move(res);
}

}  // namespace kestrel::planning
