#include "kestrel/planning/replan_fsm.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "kestrel/planning/brake.hpp"
#include "kestrel/planning/trajectory_checker.hpp"

namespace kestrel::planning {
namespace {

void require(bool ok, const char* field, const char* what) {
  if (!ok) throw std::invalid_argument(std::string("ReplanConfig.") + field + ": " + what);
}

}  // namespace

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

void ReplanConfig::validate() const {
  require(period_s > 0.0, "period_s", "must be positive");
  require(latency_s >= 0.0 && latency_s < 1.0, "latency_s", "must be in [0, 1) s");
  require(max_tracking_error_m > 0.0, "max_tracking_error_m", "must be positive");
  require(goal_tolerance_m > 0.0, "goal_tolerance_m", "must be positive");
  require(goal_speed_tolerance_mps > 0.0, "goal_speed_tolerance_mps", "must be positive");
  require(no_replan_distance_m >= 0.0, "no_replan_distance_m", "must be >= 0");
  require(local_target_distance_m > 0.5, "local_target_distance_m", "must be > 0.5 m");
  require(emergency_timeout_s >= 0.0, "emergency_timeout_s", "must be >= 0");
  require(brake_deceleration_mps2 > 0.0, "brake_deceleration_mps2", "must be positive");
  require(brake_max_control_acceleration_mps2 > 0.0, "brake_max_control_acceleration_mps2", "must be positive");
  require(escape_shrink_m >= 0.0, "escape_shrink_m", "must be >= 0");
  require(escape_horizon_m >= 0.0, "escape_horizon_m", "must be >= 0");
  require(escape_max_expansions > 0, "escape_max_expansions", "must be positive");
  require(odometry_timeout_s > 0.0, "odometry_timeout_s", "must be positive");
  require(map_timeout_s > 0.0, "map_timeout_s", "must be positive");
  require(obstacles_timeout_s > 0.0, "obstacles_timeout_s", "must be positive");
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

ReplanFsm::ReplanFsm(const PlannerConfig& planner, const ReplanConfig& replan)
    : planner_config_(planner), config_(replan), planner_(planner) {
  config_.validate();
  require(config_.local_target_distance_m < planner.search.horizon_m + 1e-9, "local_target_distance_m",
          "must not exceed the search horizon");
}

void ReplanFsm::set_goal(const Eigen::Vector3d& goal) {
  pending_goal_ = goal;
  pending_cancel_ = false;
}

void ReplanFsm::cancel_goal() {
  pending_goal_.reset();
  pending_cancel_ = true;
}

bool ReplanFsm::goal_refused(const Eigen::Vector3d& g, const mapping::LocalGrid* grid, std::string* why) const {
  if (!all_finite(g)) {
    *why = "goal refused: not finite";
    return true;
  }
  if ((g.array() < config_.bounds_min_m.array()).any() || (g.array() > config_.bounds_max_m.array()).any()) {
    *why = "goal refused: outside the map bounds";
    return true;
  }
  const auto& s = planner_config_.search;
  if ((g.head<2>().array() < s.box_min_xy.array()).any() || (g.head<2>().array() > s.box_max_xy.array()).any()) {
    *why = "goal refused: outside the flight box (map bounds less their margin)";
    return true;
  }
  if (g.z() < s.min_altitude_m || g.z() > s.max_altitude_m) {
    *why = "goal refused: outside the altitude band";
    return true;
  }
  if (grid && grid->inside(g) && grid->inflated(g)) {
    *why = "goal refused: inside an obstacle";
    return true;
  }
  return false;
}

Eigen::Vector3d ReplanFsm::prediction_min() const {
  return config_.bound_predictions ? config_.bounds_min_m : Eigen::Vector3d::Constant(-1e300);
}
Eigen::Vector3d ReplanFsm::prediction_max() const {
  return config_.bound_predictions ? config_.bounds_max_m : Eigen::Vector3d::Constant(1e300);
}

PredictedObstacles ReplanFsm::check_predictions(double now) const {
  return PredictedObstacles(obstacles_, planner_config_.check_clearance_m, now + planner_config_.prediction_horizon_s,
                            planner_config_.prediction_growth_mps,
                            PredictionBounds{prediction_min(), prediction_max(), config_.obstacles.inflation_m,
                                             planner_config_.bound_growth_max_m, planner_config_.bound_reflect},
                            planner_config_.uncertainty);
}

bool ReplanFsm::trajectory_moving(double t) const {
  if (!current_) return false;
  const UniformBspline s = current_->position_spline();
  return s.velocity(t).norm() > 0.05 || (s.position(s.end_time()) - s.position(t)).norm() > 0.05;
}

bool ReplanFsm::follows_commanded(const FsmInputs& in) const {
  return commanded_fresh(in) && !in.commanded->from_planner;
}

bool ReplanFsm::commanded_fresh(const FsmInputs& in) const {
  if (!in.commanded) return false;
  const CommandedState& c = *in.commanded;
  return std::isfinite(c.stamp_s) && all_finite(c.position) && all_finite(c.velocity) && all_finite(c.acceleration) &&
         std::isfinite(c.yaw_rad) && std::isfinite(c.yaw_rate_radps) &&
         in.now_s - c.stamp_s <= config_.odometry_timeout_s && c.stamp_s <= in.now_s + config_.odometry_timeout_s;
}

ReplanFsm::Start ReplanFsm::plan_start(const FsmInputs& in, bool from_odometry) const {
  Start s;
  s.time_s = in.now_s + config_.latency_s;
  s.yaw_rate = 0.0;
  if (follows_commanded(in)) {
    // The bridge's own rule (hold, take-off, brake), extrapolated to the start time at constant
    // acceleration -- except that a decelerating command stops at its slowest point instead of
    // reversing (a brake ends at rest).
    const CommandedState& c = *in.commanded;
    const double dt = std::max(0.0, s.time_s - c.stamp_s);
    double tau = dt;
    const double va = c.velocity.dot(c.acceleration);
    if (va < 0.0) tau = std::min(dt, -va / c.acceleration.squaredNorm());
    const Eigen::Vector3d v_tau = c.velocity + c.acceleration * tau;
    s.state.position = c.position + c.velocity * tau + 0.5 * c.acceleration * tau * tau + v_tau * (dt - tau);
    s.state.velocity = v_tau;
    s.state.acceleration = tau < dt ? Eigen::Vector3d::Zero() : c.acceleration;
    s.yaw = c.yaw_rad + c.yaw_rate_radps * dt;
    s.yaw_rate = c.yaw_rate_radps;
    return s;
  }
  if (!from_odometry && current_) {
    const UniformBspline spline = current_->position_spline();
    s.state.position = spline.position(s.time_s);
    s.state.velocity = spline.velocity(s.time_s);
    s.state.acceleration = spline.acceleration(s.time_s);
    const auto yaw = current_->yaw_spline();
    s.yaw = yaw ? yaw->evaluate(s.time_s) : (in.odometry ? in.odometry->yaw_rad : 0.0);
    if (yaw) s.yaw_rate = yaw->evaluate(s.time_s, 1);
    // A trajectory that has ended holds still: continue from rest.
    if (s.time_s >= spline.end_time()) {
      s.state.velocity.setZero();
      s.state.acceleration.setZero();
      s.yaw_rate = 0.0;
    }
    return s;
  }
  const Odometry& o = *in.odometry;
  s.state.position = o.position + o.velocity * std::max(0.0, s.time_s - o.stamp_s);
  s.state.velocity = o.velocity;
  s.state.acceleration.setZero();
  s.yaw = o.yaw_rad;
  return s;
}

Eigen::Vector3d ReplanFsm::local_target(const Eigen::Vector3d& from, const mapping::LocalGrid* grid,
                                        bool* is_goal) const {
  const Eigen::Vector3d goal = *goal_;
  const Eigen::Vector3d d = goal - from;
  const double dist = d.norm();
  *is_goal = dist <= config_.local_target_distance_m;
  if (*is_goal) return goal;
  const Eigen::Vector3d dir = d / dist;
  const auto& s = planner_config_.search;
  double reach = config_.local_target_distance_m;
  auto point = [&](double r) {
    Eigen::Vector3d p = from + dir * r;
    p.z() = std::clamp(p.z(), s.min_altitude_m + 0.1, s.max_altitude_m - 0.1);
    p.x() = std::clamp(p.x(), std::max(s.box_min_xy.x(), -1e9) + 0.1, std::min(s.box_max_xy.x(), 1e9) - 0.1);
    p.y() = std::clamp(p.y(), std::max(s.box_min_xy.y(), -1e9) + 0.1, std::min(s.box_max_xy.y(), 1e9) - 0.1);
    return p;
  };
  if (grid) {
    const double step = std::max(grid->resolution(), 0.05);
    while (reach > 1.0 && !grid->inside(point(reach))) reach -= step;
    while (reach > 1.0 && grid->inflated(point(reach))) reach -= step;
  }
  return point(reach);
}

void ReplanFsm::publish(Trajectory t, StepOutput* out) {
  t.trajectory_id = ++status_.trajectory_id;
  current_ = t;
  out->trajectory = std::move(t);
}

void ReplanFsm::brake(const FsmInputs& in, const std::string& why, StepOutput* out) {
  status_.last_failure = why;
  if (!current_ && !(in.odometry && all_finite(in.odometry->position) && all_finite(in.odometry->velocity)))
    return;  // nothing commanded and nothing known: the flight controller keeps holding
  if (follows_commanded(in)) {
    // The bridge is not flying our trajectory but a rule of its own (hold, take-off, its own
    // brake), which already stops the vehicle: nothing to publish.
    current_is_brake_ = true;
    unsafe_ = false;
    last_brake_s_ = in.now_s;
    if (status_.state != PlannerState::kEmergencyStop) ++status_.emergency_stops;
    status_.state = PlannerState::kEmergencyStop;
    return;
  }
  const Start s = plan_start(in, !current_);
  const PredictedObstacles predicted = check_predictions(in.now_s);
  const mapping::LocalGrid* grid =
      in.grid && std::isfinite(in.grid_stamp_s) && in.now_s - in.grid_stamp_s <= config_.map_timeout_s ? in.grid
                                                                                                   : nullptr;
  Trajectory t = evasive_brake_trajectory(s.state, s.time_s, config_.brake_deceleration_mps2, grid, predicted,
                                          planner_config_.check, planner_config_.search.max_velocity_mps, 0.5,
                                          config_.brake_max_control_acceleration_mps2);
  if (config_.yaw.enabled) t.yaw_control_points.assign(t.control_points.size(), s.yaw);
  publish(std::move(t), out);
  current_is_brake_ = true;
  unsafe_ = false;
  last_brake_s_ = in.now_s;
  if (status_.state != PlannerState::kEmergencyStop) ++status_.emergency_stops;
  status_.state = PlannerState::kEmergencyStop;
}

StepOutput ReplanFsm::step(const FsmInputs& in) {
  StepOutput out;
  const double now = in.now_s;
  if (!std::isfinite(now)) {
    status_.last_failure = "step with a non-finite time ignored";
    out.status = status_;
    return out;
  }

  // Inputs.
  const bool odom_ok = in.odometry && all_finite(in.odometry->position) && all_finite(in.odometry->velocity) &&
                       std::isfinite(in.odometry->stamp_s) && now - in.odometry->stamp_s <= config_.odometry_timeout_s &&
                       in.odometry->stamp_s <= now + config_.odometry_timeout_s;
  const bool map_ok = in.grid && std::isfinite(in.grid_stamp_s) && now - in.grid_stamp_s <= config_.map_timeout_s;
  ObstacleSanitizeReport report;
  obstacles_ = in.obstacles ? sanitize_obstacles(*in.obstacles, config_.obstacles, &report)
                            : std::vector<MovingEllipsoid>{};
  status_.repaired_obstacles += static_cast<uint32_t>(report.total());
  const mapping::LocalGrid* grid = map_ok ? in.grid : nullptr;
  // Has an obstacle list arrived since the previous step? (Periodic replans wait for one.)
  const bool new_obstacles = in.obstacles_stamp_s && in.obstacles_stamp_s != last_obstacles_stamp_s_;
  last_obstacles_stamp_s_ = in.obstacles_stamp_s;

  // Goal commands.
  std::string reason;
  if (pending_cancel_) {
    pending_cancel_ = false;
    goal_.reset();
    status_.state = PlannerState::kWaitingForGoal;
    if (trajectory_moving(now) && !current_is_brake_) brake(in, "goal cancelled", &out);
    if (status_.state == PlannerState::kEmergencyStop) status_.state = PlannerState::kWaitingForGoal;
  }
  if (pending_goal_) {
    const Eigen::Vector3d g = *pending_goal_;
    pending_goal_.reset();
    std::string why;
    if (goal_refused(g, grid, &why)) {
      ++status_.rejected_goals;
      goal_.reset();
      if (trajectory_moving(now) && !current_is_brake_) brake(in, why, &out);
      status_.state = PlannerState::kFailed;
      status_.last_failure = why;
    } else {
      goal_ = g;
      status_.goal = g;
      if (status_.state != PlannerState::kExecuting) status_.state = PlannerState::kPlanning;
      reason = "goal";
    }
  }
  if (!goal_) {
    out.status = status_;
    return out;
  }

  const bool obstacles_ok = !config_.obstacles_required ||
                            (in.obstacles_stamp_s && std::isfinite(*in.obstacles_stamp_s) &&
                             now - *in.obstacles_stamp_s <= config_.obstacles_timeout_s &&
                             *in.obstacles_stamp_s <= now + config_.obstacles_timeout_s);
  if (!odom_ok || !map_ok || !obstacles_ok) {
    const std::string why = !odom_ok ? "odometry invalid or stale"
                            : !map_ok ? "local map missing or stale"
                                      : "moving obstacles missing or stale";
    if (!odom_ok) ++status_.bad_odometry;
    if (!map_ok) ++status_.stale_map;
    if (!obstacles_ok) ++status_.stale_obstacles;
    if (trajectory_moving(now) && !current_is_brake_) brake(in, why + ": braking", &out);
    status_.last_failure = why;
    out.status = status_;
    return out;
  }
  if (!report.describe().empty()) status_.last_failure = report.describe();

  // The map may now show the goal inside an obstacle.
  {
    std::string why;
    if (goal_refused(*goal_, grid, &why)) {
      ++status_.rejected_goals;
      goal_.reset();
      if (trajectory_moving(now) && !current_is_brake_) brake(in, why, &out);
      status_.state = PlannerState::kFailed;
      status_.last_failure = why;
      out.status = status_;
      return out;
    }
  }

  const Odometry& odom = *in.odometry;
  const bool at_goal = (odom.position - *goal_).norm() <= config_.goal_tolerance_m &&
                       odom.velocity.norm() <= config_.goal_speed_tolerance_mps;

  // Is what we are flying still safe?
  const PredictedObstacles check_obstacles = check_predictions(now);
  CheckResult current_check;
  bool tracking_lost = false;
  if (current_) {
    const UniformBspline spline = current_->position_spline();
    const bool ends_at_rest = spline.velocity(spline.end_time()).norm() < 0.1;
    // A trajectory ending at rest is held at its end: that hold is checked hold_check_s ahead
    // of now for as long as it lasts (a walker may come at a vehicle long after it arrived).
    const double check_end = ends_at_rest ? std::max(spline.end_time(), now) + planner_config_.hold_check_s
                                          : spline.end_time();
    current_check = check_trajectory(spline, now, check_end, grid, &check_obstacles, planner_config_.check);
    const bool unsafe = !current_check.collision_free();
    if (unsafe && !unsafe_) unsafe_since_s_ = now;
    unsafe_ = unsafe;
    // While the commanded stream is known, plans join it whatever the tracking error (the flight
    // controller closes that error; a plan from odometry would make the commands jump).
    tracking_lost = !commanded_fresh(in) &&
                    (odom.position - spline.position(now)).norm() > config_.max_tracking_error_m;
  } else {
    unsafe_ = false;
  }

  // A goal where the vehicle already hovers (a hold command, or a goal given at rest within
  // goal_tolerance_m): nothing was planned, so nothing would be checked and a walker could walk
  // into the hovering vehicle. Command the hold - a stop from the commanded state, at rest at
  // once at these speeds - so the next steps guard it like any held end.
  if (at_goal && !current_) {
    const Start s = plan_start(in, true);
    Trajectory t = brake_trajectory(s.state, s.time_s, config_.brake_deceleration_mps2,
                                    config_.brake_max_control_acceleration_mps2);
    if (config_.yaw.enabled) t.yaw_control_points.assign(t.control_points.size(), s.yaw);
    publish(std::move(t), &out);
    current_is_brake_ = false;
  }

  // At the goal the vehicle holds it, and keeps guarding the hold: a walker coming at the
  // hovering vehicle makes it unsafe, and the vehicle gets out of the way (the escape plans
  // below, as the goal itself is then inside his predicted ellipsoid) and comes back after.
  if (at_goal && !unsafe_) {
    status_.state = PlannerState::kGoalReached;
    out.status = status_;
    return out;
  }

  const bool period_due = now - last_plan_attempt_s_ >= config_.period_s - config_.period_slack_s - 1e-9 &&
                          (!config_.obstacles_required || new_obstacles ||
                           now - last_plan_attempt_s_ >= config_.period_s + config_.fresh_obstacles_wait_s - 1e-9);
  if (reason.empty()) {
    if (status_.state == PlannerState::kPlanning && period_due) {
      reason = "start";
    } else if (unsafe_ && status_.state != PlannerState::kPlanning) {
      reason = "collision predicted: " + current_check.describe();
    } else if (tracking_lost) {
      reason = "tracking error";
    } else if (status_.state == PlannerState::kEmergencyStop && period_due) {
      reason = "recover";
    } else if (status_.state == PlannerState::kExecuting && period_due) {
      const bool ends_at_goal =
          current_ && (current_->control_points.back() - *goal_).norm() < 1e-6 && !current_is_brake_;
      const bool near_goal = (odom.position - *goal_).norm() < config_.no_replan_distance_m;
      if (!(near_goal && ends_at_goal)) reason = "period";
    }
  }
  if (reason.empty()) {
    out.status = status_;
    return out;
  }

  // Replan.
  const Start start = plan_start(in, !current_ || tracking_lost);
  PlanRequest req;
  req.now_s = now;
  req.start_time_s = start.time_s;
  req.start = start.state;
  bool is_goal = false;
  req.goal_position = local_target(start.state.position, grid, &is_goal);
  req.free_end_velocity = !is_goal;
  req.grid = grid;
  req.obstacles = &obstacles_;
  req.prediction_bounds_min = prediction_min();
  req.prediction_bounds_max = prediction_max();
  req.obstacle_inflation_m = config_.obstacles.inflation_m;
  status_.local_target = req.goal_position;

  // From rest, face the (local) goal before flying toward it: the depth camera looks forward.
  if (config_.yaw.enabled && config_.yaw.turn_first_rad > 0.0 && !unsafe_ &&
      start.state.velocity.norm() < config_.yaw.min_speed_mps) {
    const Eigen::Vector2d d = (req.goal_position - start.state.position).head<2>();
    const double heading = std::atan2(d.y(), d.x());
    const double off = std::abs(std::remainder(heading - odom.yaw_rad, 2.0 * M_PI));
    if (d.norm() > config_.goal_tolerance_m && std::isfinite(odom.yaw_rad) && off > config_.yaw.turn_first_rad) {
      if (!turning_ || std::abs(std::remainder(heading - turn_heading_, 2.0 * M_PI)) > 0.1 ||
          now - last_turn_s_ >= config_.period_s - config_.period_slack_s - 1e-9) {
        // Come to rest from the (slow) start state exactly, then hold; the yaw turns meanwhile.
        Trajectory t = brake_trajectory(start.state, start.time_s, config_.brake_deceleration_mps2,
                                        config_.brake_max_control_acceleration_mps2);
        t.yaw_control_points = turn_yaw_control_points(start.yaw, start.yaw_rate, heading, config_.yaw.max_rate_radps,
                                                       t.knot_span_s);
        const std::size_t n = std::max(t.control_points.size(), t.yaw_control_points.size());
        t.control_points.resize(n, t.control_points.back());  // the held end: more equal points
        t.yaw_control_points.resize(n, t.yaw_control_points.back());
        publish(std::move(t), &out);
        current_is_brake_ = false;
        turning_ = true;
        turn_heading_ = heading;
        last_turn_s_ = now;
      }
      status_.state = PlannerState::kPlanning;
      status_.last_failure = "turning toward the goal first (" + std::to_string(static_cast<int>(off * 180.0 / M_PI)) +
                             " deg off the heading)";
      out.reason = reason + " (turning first)";
      out.status = status_;
      return out;
    }
  }
  turning_ = false;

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
      reason += attempt == 0 ? " (escape)" : " (escape with a thinner margin)";
      ++status_.escapes;
    } else {
      next.failure = res.failure + "; escape: " + next.failure;
    }
    res = std::move(next);
  }
  last_plan_attempt_s_ = now;
  ++status_.replans;
  status_.search_ms = res.search_ms;
  status_.optimize_ms = res.optimize_ms;
  status_.check_ms = res.check_ms;
  status_.total_ms = res.total_ms;
  out.replanned = true;
  out.reason = reason;

  if (res.success) {
    Trajectory t = res.trajectory;
    if (config_.yaw.enabled)
      t.yaw_control_points = yaw_control_points(t.position_spline(), start.yaw, start.yaw_rate, config_.yaw);
    publish(std::move(t), &out);
    current_is_brake_ = false;
    unsafe_ = false;
    status_.state = PlannerState::kExecuting;
  } else {
    ++status_.failures;
    status_.last_failure = res.failure;
    if (status_.state == PlannerState::kExecuting && current_) {
      const UniformBspline spline = current_->position_spline();
      const double speed = spline.velocity(now).norm();
      const double stop_time = speed / config_.brake_deceleration_mps2 + config_.latency_s;
      const bool out_of_time = unsafe_ && (now - unsafe_since_s_ >= config_.emergency_timeout_s ||
                                           current_check.time_s - now <= stop_time + config_.period_s);
      const bool ends_moving = spline.velocity(spline.end_time()).norm() > 0.1 &&
                               spline.end_time() - now <= stop_time + config_.emergency_timeout_s;
      if (out_of_time) brake(in, "no safe plan in time (" + res.failure + ")", &out);
      else if (ends_moving) brake(in, "trajectory ends moving and no new plan (" + res.failure + ")", &out);
    } else if (status_.state == PlannerState::kEmergencyStop && unsafe_ && now - last_brake_s_ >= config_.period_s) {
      // Still braking into trouble: choose the evasive manoeuvre again with what is known now.
      brake(in, "still unsafe and no plan (" + res.failure + ")", &out);
    }
  }
  out.plan = std::move(res);
  out.status = status_;
  return out;
}

}  // namespace kestrel::planning
