// The planner's output trajectory: field for field kestrel_msgs/BsplineTrajectory (idl/), so
// kestrel_trajectory_msgs (trajectory_msg.hpp) copies it into the message 1:1 and the fc bridge
// rebuilds the same curve with UniformBspline (uniform_bspline.hpp). Times are seconds on the
// planner's clock (the system clock, as the message's start_time).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <vector>

#include "kestrel/trajectory/uniform_bspline.hpp"

namespace kestrel::trajectory {

struct Trajectory {
  uint32_t trajectory_id = 0;
  double start_time_s = 0.0;
  int degree = 3;
  double knot_span_s = 0.1;
  std::vector<Eigen::Vector3d> control_points;  // world frame, m
  std::vector<double> yaw_control_points;       // rad (ENU, from +x toward +y); empty: no heading

  // Throws std::invalid_argument when the fields do not form a valid spline.
  UniformBspline position_spline() const {
    return UniformBspline(control_points, degree, knot_span_s, start_time_s);
  }
  // Empty when there are no yaw control points; throws when their count differs from the positions'.
  std::optional<ScalarBspline> yaw_spline() const;
  double end_time_s() const {
    return start_time_s + (static_cast<double>(control_points.size()) - degree) * knot_span_s;
  }
};

}  // namespace kestrel::trajectory
