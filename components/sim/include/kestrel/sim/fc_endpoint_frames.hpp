// NED/FRD (MAVLink, PX4) <-> ENU/FLU (Kestrel) conversions: the only place the simulator
// crosses between the two conventions (DESIGN.md §4), used by the flight-controller endpoint.
//
//   world: ENU (x east, y north, z up)        <->  NED (x north, y east, z down)
//   body:  FLU (x forward, y left, z up)      <->  FRD (x forward, y right, z down)
//   yaw:   ENU from east, counter-clockwise   <->  NED from north, clockwise: ψ_ned = π/2 − ψ_enu
//   attitude: q_ned_frd = q_ned_enu · q_enu_flu · q_flu_frd
//
// Each vector map is its own inverse; NaN components stay NaN (absent setpoint fields).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace kestrel::sim::frames {

Eigen::Vector3d ned_from_enu(const Eigen::Vector3d& v_enu);  // positions, velocities, accelerations
Eigen::Vector3d enu_from_ned(const Eigen::Vector3d& v_ned);
Eigen::Vector3d frd_from_flu(const Eigen::Vector3d& v_flu);  // body vectors, body angular rates
Eigen::Vector3d flu_from_frd(const Eigen::Vector3d& v_frd);

// Attitudes: body -> world rotations.
Eigen::Quaterniond q_ned_frd_from_enu_flu(const Eigen::Quaterniond& q_enu_flu);
Eigen::Quaterniond q_enu_flu_from_ned_frd(const Eigen::Quaterniond& q_ned_frd);

// Heading angles, wrapped to [−π, π); yaw rates about the vertical change sign.
double yaw_ned_from_enu(double yaw_enu_rad);
double yaw_enu_from_ned(double yaw_ned_rad);
inline double yaw_rate_ned_from_enu(double yaw_rate_enu_radps) { return -yaw_rate_enu_radps; }
inline double yaw_rate_enu_from_ned(double yaw_rate_ned_radps) { return -yaw_rate_ned_radps; }

}  // namespace kestrel::sim::frames
