// Uniform B-spline evaluation (paper §IV-B): the trajectory representation the planner
// publishes (kestrel_msgs/BsplineTrajectory) and the fc bridge samples.
//
// A uniform B-spline of degree p with N control points Q_0..Q_{N-1} and knot span dt has
// knots u_m = start + (m - p) dt, m = 0..N+p. It is defined on [start, start + (N - p) dt]:
// segment s (s = 0..N-p-1) covers [start + s dt, start + (s+1) dt) and is a polynomial of
// degree p in the control points Q_s..Q_{s+p}. For the cubic (p = 3) at u in [0, 1):
//   p(u) = ((1-u)^3 Q_s + (3u^3 - 6u^2 + 4) Q_{s+1} + (-3u^3 + 3u^2 + 3u + 1) Q_{s+2} + u^3 Q_{s+3}) / 6.
// Its k-th derivative is the uniform B-spline of degree p-k on the same domain whose control
// points are the k-th forward differences over dt: V_i = (Q_{i+1} - Q_i) / dt, A_i = (V_{i+1} - V_i) / dt,
// J_i = (A_{i+1} - A_i) / dt (paper eq. 4). A derivative of order above p is zero.
//
// Clamped semantics: a time outside the domain is clamped to the nearest end, and every
// derivative is the one at the clamped time. The planner's trajectories either end at rest
// (last p control points equal: the end point is held with zero velocity) or are replaced long
// before their end. Times are seconds on the caller's clock (the planner uses the same clock
// as odometry and obstacle stamps); positions are metres in the world frame.
//
// Immutable after construction, so safe to share between threads. Evaluation does not allocate.
#pragma once

#include <Eigen/Core>
#include <vector>

namespace kestrel::trajectory {

class UniformBspline {
 public:
  // Throws std::invalid_argument unless 1 <= degree <= 7, knot_span_s > 0, start_time_s finite,
  // at least degree + 1 control points and every coordinate finite.
  UniformBspline(std::vector<Eigen::Vector3d> control_points, int degree, double knot_span_s,
                 double start_time_s);

  int degree() const { return degree_; }
  double knot_span() const { return knot_span_s_; }
  double start_time() const { return start_time_s_; }
  double end_time() const { return start_time_s_ + duration(); }
  double duration() const { return (num_control_points() - degree_) * knot_span_s_; }
  int num_control_points() const { return static_cast<int>(control_points_[0].size()); }
  const std::vector<Eigen::Vector3d>& control_points() const { return control_points_[0]; }

  // k-th time derivative at t (k = 0 position m, 1 velocity m/s, 2 acceleration m/s^2, 3 jerk m/s^3, ...).
  Eigen::Vector3d evaluate(double t, int k = 0) const;
  Eigen::Vector3d position(double t) const { return evaluate(t, 0); }
  Eigen::Vector3d velocity(double t) const { return evaluate(t, 1); }
  Eigen::Vector3d acceleration(double t) const { return evaluate(t, 2); }
  Eigen::Vector3d jerk(double t) const { return evaluate(t, 3); }

  // Control points of the k-th derivative (N - k of them, degree p - k); empty for k > p.
  const std::vector<Eigen::Vector3d>& derivative_control_points(int k) const;

  // Greville abscissa of control point i: start + (i - (p - 1) / 2) dt, the time near which Q_i
  // shapes the curve (cubic: start + (i - 1) dt; Q_i is then the curve point there up to the
  // neighbours' weights (Q_{i-1} + 4 Q_i + Q_{i+1}) / 6). The planner uses it as the time of Q_i.
  double control_point_time(int i) const;

 private:
  int degree_;
  double knot_span_s_;
  double start_time_s_;
  // control_points_[k] = control points of the k-th derivative, k = 0..degree.
  std::vector<std::vector<Eigen::Vector3d>> control_points_;
};

// The same for a scalar (the heading, rad): degree, knot span and start time as the position
// spline it accompanies. Same clamping rule.
class ScalarBspline {
 public:
  ScalarBspline(std::vector<double> control_points, int degree, double knot_span_s, double start_time_s);
  double evaluate(double t, int k = 0) const;
  int num_control_points() const { return static_cast<int>(control_points_[0].size()); }
  const std::vector<double>& control_points() const { return control_points_[0]; }

 private:
  int degree_;
  double knot_span_s_;
  double start_time_s_;
  std::vector<std::vector<double>> control_points_;
};

}  // namespace kestrel::trajectory
