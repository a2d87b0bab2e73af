// Moving ellipsoids prepared for many collision queries at (point, time) (paper §IV-A eq. 3,
// §IV-B eq. 10). Each obstacle moves at constant velocity: c_j(t) = p_j + (t - stamp_j) v_j,
// and p collides with it at t when (p - c_j(t))^T Θ_j (p - c_j(t)) <= 1. The semi-axes given are
// already inflated (vehicle radius + margin, perception's job); extra_clearance_m is added to
// each of them here (a checker's extra safety).
//
// Predictions are trusted up to horizon_end_s (absolute time): queries at a later time see no
// obstacle. The search, the optimiser and the checker share one horizon so that what one
// ignores, none verifies (the 10 Hz replanning re-examines the far part).
//
// Input must be sanitised (sanitize_obstacles in input_checks.hpp). Immutable after construction.
#pragma once

#include <Eigen/Core>
#include <limits>
#include <vector>

#include "kestrel/common/ellipsoid.hpp"

namespace kestrel::planning {

class PredictedObstacles {
 public:
  struct Item {
    Eigen::Vector3d position;  // centre at `stamp`
    Eigen::Vector3d velocity;
    double stamp;
    Eigen::Matrix3d theta;  // R diag(1 / (a + clearance)^2) R^T
    double radius;          // largest semi-axis + clearance: a bounding sphere
    Eigen::Vector3d center_at(double t) const { return position + (t - stamp) * velocity; }
  };

  PredictedObstacles() = default;
  PredictedObstacles(const std::vector<MovingEllipsoid>& ellipsoids, double extra_clearance_m,
                     double horizon_end_s = std::numeric_limits<double>::infinity());

  std::size_t size() const { return items_.size(); }
  bool empty() const { return items_.empty(); }
  const Item& operator[](std::size_t j) const { return items_[j]; }
  double horizon_end() const { return horizon_end_s_; }

  double mahalanobis_sq(std::size_t j, const Eigen::Vector3d& p, double t) const {
    const Eigen::Vector3d d = p - items_[j].center_at(t);
    return d.dot(items_[j].theta * d);
  }
  // True if p is inside (<= 1) obstacle j at t; false after the horizon.
  bool collides(std::size_t j, const Eigen::Vector3d& p, double t) const {
    if (t > horizon_end_s_) return false;
    const Eigen::Vector3d d = p - items_[j].center_at(t);
    if (d.squaredNorm() > items_[j].radius * items_[j].radius) return false;
    return d.dot(items_[j].theta * d) <= 1.0;
  }
  // Any obstacle (or any of `subset`); *which (if given) receives the first one hit.
  bool collides(const Eigen::Vector3d& p, double t, int* which = nullptr) const;
  bool collides(const Eigen::Vector3d& p, double t, const std::vector<int>& subset, int* which = nullptr) const;

  // Indices of obstacles whose bounding sphere may come within `radius` of `center` at some time
  // in [t0, t1] (clipped to the horizon). Clears *out first.
  void near(const Eigen::Vector3d& center, double radius, double t0, double t1, std::vector<int>* out) const;

 private:
  std::vector<Item> items_;
  double horizon_end_s_ = std::numeric_limits<double>::infinity();
};

}  // namespace kestrel::planning
