#include "kestrel/planning/predicted_obstacles.hpp"

#include <algorithm>

namespace kestrel::planning {

PredictedObstacles::PredictedObstacles(const std::vector<MovingEllipsoid>& ellipsoids, double extra_clearance_m,
                                       double horizon_end_s)
    : horizon_end_s_(horizon_end_s) {
  items_.reserve(ellipsoids.size());
  for (const MovingEllipsoid& e : ellipsoids) {
    const Eigen::Vector3d axes = e.semi_axes.array() + extra_clearance_m;
    Item item;
    item.position = e.position;
    item.velocity = e.velocity;
    item.stamp = e.stamp;
    item.theta = e.rotation * axes.cwiseProduct(axes).cwiseInverse().asDiagonal() * e.rotation.transpose();
    item.radius = axes.maxCoeff();
    items_.push_back(item);
  }
}

bool PredictedObstacles::collides(const Eigen::Vector3d& p, double t, int* which) const {
  if (t > horizon_end_s_) return false;
  for (std::size_t j = 0; j < items_.size(); ++j) {
    if (collides(j, p, t)) {
      if (which) *which = static_cast<int>(j);
      return true;
    }
  }
  return false;
}

bool PredictedObstacles::collides(const Eigen::Vector3d& p, double t, const std::vector<int>& subset,
                                  int* which) const {
  if (t > horizon_end_s_) return false;
  for (int j : subset) {
    if (collides(static_cast<std::size_t>(j), p, t)) {
      if (which) *which = j;
      return true;
    }
  }
  return false;
}

void PredictedObstacles::near(const Eigen::Vector3d& center, double radius, double t0, double t1,
                              std::vector<int>* out) const {
  out->clear();
  t1 = std::min(t1, horizon_end_s_);
  if (t1 < t0) return;
  for (std::size_t j = 0; j < items_.size(); ++j) {
    const Item& it = items_[j];
    // Closest approach of the centre's segment c(t0)..c(t1) to `center`.
    const Eigen::Vector3d a = it.center_at(t0);
    const Eigen::Vector3d ab = it.center_at(t1) - a;
    const double len2 = ab.squaredNorm();
    double s = len2 > 0.0 ? (center - a).dot(ab) / len2 : 0.0;
    s = std::clamp(s, 0.0, 1.0);
    const double reach = radius + it.radius;
    if ((a + s * ab - center).squaredNorm() <= reach * reach) out->push_back(static_cast<int>(j));
  }
}

}  // namespace kestrel::planning
