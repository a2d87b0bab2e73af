// Heading for a position trajectory: yaw control points (same degree, knot span and start time)
// that turn the camera toward the direction of travel, so the forward-looking depth camera sees
// where the vehicle goes. The first three follow the current yaw and yaw rate exactly (continuous
// command); each later one points along the trajectory's horizontal velocity at its Greville time
// (kept when slower than min_speed_mps), unwrapped to the nearest turn and limited to
// max_rate_radps per knot span.
#pragma once

#include <vector>

#include "kestrel/planning/uniform_bspline.hpp"

namespace kestrel::planning {

struct YawConfig {
  bool enabled = true;
  double max_rate_radps = 1.5;
  double min_speed_mps = 0.3;
  void validate() const;
};

std::vector<double> yaw_control_points(const UniformBspline& position, double start_yaw_rad,
                                       double start_yaw_rate_radps, const YawConfig& config);

}  // namespace kestrel::planning
