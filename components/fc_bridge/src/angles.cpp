#include "kestrel/fc/angles.hpp"

#include <cmath>

namespace kestrel::fc {

double wrap_angle(double a) {
  a = std::remainder(a, 2.0 * M_PI);  // [-pi, pi]
  if (a <= -M_PI) a += 2.0 * M_PI;
  return a;
}

double yaw_of(const Eigen::Quaterniond& q_enu_flu) {
  const Eigen::Vector3d x = q_enu_flu * Eigen::Vector3d::UnitX();
  return std::atan2(x.y(), x.x());
}

}  // namespace kestrel::fc
