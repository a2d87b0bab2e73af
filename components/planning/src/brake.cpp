#include "kestrel/planning/brake.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace kestrel::planning {

Trajectory hold_trajectory(const Eigen::Vector3d& position, double start_time_s) {
  Trajectory t;
  t.start_time_s = start_time_s;
  t.degree = 3;
  t.knot_span_s = 0.1;
  t.control_points.assign(7, position);
  return t;
}

Trajectory brake_trajectory(const BoundaryState& s, double start_time_s, double decel) {
  if (!(decel > 0.0)) throw std::invalid_argument("brake_trajectory: deceleration must be positive");
  const double speed = s.velocity.norm();
  if (speed < 0.05 && s.acceleration.norm() < 0.05) return hold_trajectory(s.position, start_time_s);
  // Stopping time of the constant deceleration, plus room for the spline to absorb the jump
  // from the current acceleration.
  const double t_stop = speed / decel;
  const double total = std::max(0.6, 1.5 * t_stop + 0.3);
  const int n = 12;
  const double dt = total / (n - 3);
  const Eigen::Vector3d dir = speed > 1e-9 ? Eigen::Vector3d(s.velocity / speed) : Eigen::Vector3d::Zero();
  // Knot points of the reference: decelerate at `decel` to rest, then stay.
  const double stop_dist = speed * t_stop - 0.5 * decel * t_stop * t_stop;
  std::vector<Eigen::Vector3d> knots(n - 2);
  for (int k = 0; k < n - 2; ++k) {
    const double t = std::min(k * dt, t_stop);
    knots[k] = s.position + dir * (speed * t - 0.5 * decel * t * t);
  }
  BoundaryState end;
  end.position = s.position + dir * stop_dist;
  Trajectory out;
  out.start_time_s = start_time_s;
  out.degree = 3;
  out.knot_span_s = dt;
  out.control_points = fit_knot_points(knots, s, end, dt);
  return out;
}

}  // namespace kestrel::planning
