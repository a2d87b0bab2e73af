#include "kestrel/fc/frames.hpp"

#include <cmath>

namespace kestrel::fc {
namespace {

// The two fixed rotations as quaternions. R_enu_ned swaps x and y and negates z: a rotation of pi
// about the axis (1, 1, 0)/sqrt(2). R_frd_flu = diag(1, -1, -1): a rotation of pi about x.
const Eigen::Quaterniond& q_enu_ned() {
  static const Eigen::Quaterniond q(0.0, M_SQRT1_2, M_SQRT1_2, 0.0);
  return q;
}
const Eigen::Quaterniond& q_frd_flu() {
  static const Eigen::Quaterniond q(0.0, 1.0, 0.0, 0.0);
  return q;
}

}  // namespace

Eigen::Vector3d ned_to_enu(const Eigen::Vector3d& v) { return {v.y(), v.x(), -v.z()}; }
Eigen::Vector3d enu_to_ned(const Eigen::Vector3d& v) { return {v.y(), v.x(), -v.z()}; }
Eigen::Vector3d frd_to_flu(const Eigen::Vector3d& v) { return {v.x(), -v.y(), -v.z()}; }
Eigen::Vector3d flu_to_frd(const Eigen::Vector3d& v) { return {v.x(), -v.y(), -v.z()}; }

Eigen::Quaterniond ned_frd_to_enu_flu(const Eigen::Quaterniond& q_ned_frd) {
  Eigen::Quaterniond q = q_enu_ned() * q_ned_frd.normalized() * q_frd_flu();
  if (q.w() < 0.0) q.coeffs() = -q.coeffs();  // one sign for one attitude: w >= 0
  return q;
}

Eigen::Quaterniond enu_flu_to_ned_frd(const Eigen::Quaterniond& q_enu_flu) {
  // Both fixed rotations are their own inverses.
  Eigen::Quaterniond q = q_enu_ned() * q_enu_flu.normalized() * q_frd_flu();
  if (q.w() < 0.0) q.coeffs() = -q.coeffs();
  return q;
}

double wrap_angle(double a) {
  a = std::remainder(a, 2.0 * M_PI);  // [-pi, pi]
  if (a <= -M_PI) a += 2.0 * M_PI;
  return a;
}

double yaw_ned_to_enu(double yaw_ned) { return wrap_angle(M_PI_2 - yaw_ned); }
double yaw_enu_to_ned(double yaw_enu) { return wrap_angle(M_PI_2 - yaw_enu); }

double yaw_of(const Eigen::Quaterniond& q_enu_flu) {
  const Eigen::Vector3d x = q_enu_flu * Eigen::Vector3d::UnitX();
  return std::atan2(x.y(), x.x());
}

}  // namespace kestrel::fc
