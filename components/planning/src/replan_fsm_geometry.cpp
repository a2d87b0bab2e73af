// The state machine's geometry: where a plan or brake starts, which goals it refuses, the local
// target on the way to a far goal, and the obstacle predictions its checks and brakes use.
#include <algorithm>
#include <cmath>

#include "kestrel/planning/replan_fsm.hpp"

namespace kestrel::planning {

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

ReplanFsm::Start ReplanFsm::plan_start(const Step& step, bool from_odometry) const {
  const FsmInputs& in = step.in;
  Start s;
  s.time_s = in.now_s + config_.latency_s;
  s.yaw_rate = 0.0;
  if (step.inputs.follows_commanded()) {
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

}  // namespace kestrel::planning
