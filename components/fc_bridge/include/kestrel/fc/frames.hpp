// Frame conversions at the flight-controller boundary (DESIGN.md §4): MAVLink speaks local NED
// (x north, y east, z down) and body FRD (x forward, y right, z down); Kestrel speaks world ENU
// (x east, y north, z up) and body FLU (x forward, y left, z up).
//
//   p_enu = R_enu_ned p_ned,  R_enu_ned = [0 1 0; 1 0 0; 0 0 -1]   (swap x/y, negate z)
//   v_flu = R_flu_frd v_frd,  R_flu_frd = diag(1, -1, -1)
//   q_enu_flu = q_enu_ned * q_ned_frd * q_frd_flu   (each R is its own inverse)
//   yaw_enu = pi/2 - yaw_ned (heading from +x toward +y, wrapped to (-pi, pi])
//
// Pure functions, no state; quaternions are Hamilton (Eigen), "q_a_b" maps b-frame vectors into a.
#pragma once

#include <Eigen/Geometry>

namespace kestrel::fc {

Eigen::Vector3d ned_to_enu(const Eigen::Vector3d& v_ned);
Eigen::Vector3d enu_to_ned(const Eigen::Vector3d& v_enu);
Eigen::Vector3d frd_to_flu(const Eigen::Vector3d& v_frd);
Eigen::Vector3d flu_to_frd(const Eigen::Vector3d& v_flu);

// Attitude of the body in the local frame: q_ned_frd (MAVLink) <-> q_enu_flu (Kestrel).
Eigen::Quaterniond ned_frd_to_enu_flu(const Eigen::Quaterniond& q_ned_frd);
Eigen::Quaterniond enu_flu_to_ned_frd(const Eigen::Quaterniond& q_enu_flu);

// Heading conversions (rad); both directions are the same map, wrapped to (-pi, pi].
double yaw_ned_to_enu(double yaw_ned_rad);
double yaw_enu_to_ned(double yaw_enu_rad);

// Angle wrapped to (-pi, pi].
double wrap_angle(double angle_rad);
// Heading of a body attitude in ENU: the angle of its x axis projected on the ground, from +x toward +y.
double yaw_of(const Eigen::Quaterniond& q_enu_flu);

}  // namespace kestrel::fc
