#include "kestrel/sim/fc_endpoint_frames.hpp"

#include <cmath>

#include "kestrel/sim/quadrotor.hpp"

namespace kestrel::sim::frames {
namespace {

constexpr double kHalfPi = 1.57079632679489661923;
constexpr double kInvSqrt2 = 0.70710678118654752440;

// Rotation taking ENU coordinates to NED ones: π about the axis (1, 1, 0)/√2 (swaps x and y,
// negates z). As a rotation it is its own inverse.
Eigen::Quaterniond q_ned_enu() { return {0.0, kInvSqrt2, kInvSqrt2, 0.0}; }
// FRD coordinates to FLU ones: π about x (negates y and z); its own inverse too.
Eigen::Quaterniond q_flu_frd() { return {0.0, 1.0, 0.0, 0.0}; }

}  // namespace

Eigen::Vector3d ned_from_enu(const Eigen::Vector3d& v) { return {v.y(), v.x(), -v.z()}; }
Eigen::Vector3d enu_from_ned(const Eigen::Vector3d& v) { return {v.y(), v.x(), -v.z()}; }
Eigen::Vector3d frd_from_flu(const Eigen::Vector3d& v) { return {v.x(), -v.y(), -v.z()}; }
Eigen::Vector3d flu_from_frd(const Eigen::Vector3d& v) { return {v.x(), -v.y(), -v.z()}; }

Eigen::Quaterniond q_ned_frd_from_enu_flu(const Eigen::Quaterniond& q_enu_flu) {
  Eigen::Quaterniond q = q_ned_enu() * q_enu_flu * q_flu_frd();
  if (q.w() < 0.0) q.coeffs() = -q.coeffs();  // one of the two signs, w ≥ 0, for stable output
  return q.normalized();
}

Eigen::Quaterniond q_enu_flu_from_ned_frd(const Eigen::Quaterniond& q_ned_frd) {
  // q_enu_ned = q_ned_enu⁻¹ and q_frd_flu = q_flu_frd⁻¹; both are π rotations, so the
  // inverse is the same rotation (the quaternion's sign does not matter).
  Eigen::Quaterniond q = q_ned_enu().conjugate() * q_ned_frd * q_flu_frd().conjugate();
  if (q.w() < 0.0) q.coeffs() = -q.coeffs();
  return q.normalized();
}

double yaw_ned_from_enu(double yaw_enu_rad) { return wrap_pi(kHalfPi - yaw_enu_rad); }
double yaw_enu_from_ned(double yaw_ned_rad) { return wrap_pi(kHalfPi - yaw_ned_rad); }

}  // namespace kestrel::sim::frames
