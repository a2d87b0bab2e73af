#include "kestrel/trajectory/trajectory.hpp"

#include <stdexcept>

namespace kestrel::trajectory {

std::optional<ScalarBspline> Trajectory::yaw_spline() const {
  if (yaw_control_points.empty()) return std::nullopt;
  if (yaw_control_points.size() != control_points.size())
    throw std::invalid_argument("Trajectory: yaw control points must be as many as position control points");
  return ScalarBspline(yaw_control_points, degree, knot_span_s, start_time_s);
}

}  // namespace kestrel::trajectory
