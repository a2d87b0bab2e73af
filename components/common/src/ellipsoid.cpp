#include "kestrel/common/ellipsoid.hpp"

#include <algorithm>

namespace kestrel {

Eigen::Matrix3d MovingEllipsoid::theta() const {
  Eigen::Vector3d inv = semi_axes.cwiseProduct(semi_axes).cwiseInverse();
  return rotation * inv.asDiagonal() * rotation.transpose();
}

double MovingEllipsoid::mahalanobis_sq(const Eigen::Vector3d& p, double t) const {
  Eigen::Vector3d local = rotation.transpose() * (p - center_at(t));
  return local.cwiseQuotient(semi_axes).squaredNorm();
}

double MovingEllipsoid::distance_lower_bound(const Eigen::Vector3d& p, double t) const {
  if (contains(p, t)) return 0.0;
  return std::max(0.0, (p - center_at(t)).norm() - semi_axes.maxCoeff());
}

}  // namespace kestrel
