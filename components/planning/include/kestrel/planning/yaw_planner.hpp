// Heading for a position trajectory: yaw control points (same degree, knot span and start time)
// that turn the camera toward the direction of travel, so the forward-looking depth camera sees
// where the vehicle goes. The first three follow the current yaw and yaw rate exactly (continuous
// command); each later one points along the trajectory's horizontal velocity at its Greville time
// (kept when slower than min_speed_mps), unwrapped to the nearest turn and limited to
// max_rate_radps per knot span.
#pragma once

#include <vector>

#include "kestrel/planning/trajectory_types.hpp"

namespace kestrel::planning {

struct YawConfig {
  bool enabled = true;
  double max_rate_radps = 1.5;
  double min_speed_mps = 0.3;
  // > 0: a vehicle at rest whose (local) goal lies farther than this off its heading turns in
  // place to face it before flying (ReplanFsm): the forward camera must see where it goes.
  // 0: off. 40 degrees: the D455 sees +-43 degrees.
  double turn_first_rad = 40.0 * M_PI / 180.0;
  void validate() const;
};

std::vector<double> yaw_control_points(const UniformBspline& position, double start_yaw_rad,
                                       double start_yaw_rate_radps, const YawConfig& config);

// Yaw control points of a turn in place (knot span dt): the first three continue yaw0 and its
// rate exactly, then steps of at most max_rate_radps * dt to target_yaw (taken the shorter way
// round, unwrapped near yaw0), then held (the last three equal).
std::vector<double> turn_yaw_control_points(double yaw0, double rate0, double target_yaw, double max_rate_radps,
                                            double dt);

}  // namespace kestrel::planning
