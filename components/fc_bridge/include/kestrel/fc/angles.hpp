// Heading helpers (rad). The NED/FRD <-> ENU/FLU conversions themselves are the simulator
// endpoint's (kestrel/sim/fc_endpoint_frames.hpp, one copy for the stack).
#pragma once

#include <Eigen/Geometry>

namespace kestrel::fc {

// Angle wrapped to (-pi, pi].
double wrap_angle(double angle_rad);
// Heading of a body attitude in ENU: the angle of its x axis projected on the ground, from +x toward +y.
double yaw_of(const Eigen::Quaterniond& q_enu_flu);

}  // namespace kestrel::fc
