// A moving ellipsoid obstacle (paper §III-C): the set of points p with
// (p - c(t))^T Theta (p - c(t)) <= 1, c(t) = position + (t - stamp) velocity,
// Theta = R diag(1 / semi_axes^2) R^T, R = rotation (world <- ellipsoid axes).
// semi_axes here already include any inflation. Units: metres, seconds, world frame.
#pragma once

#include <Eigen/Core>

namespace kestrel {

struct MovingEllipsoid {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // centre at `stamp`
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
  Eigen::Vector3d semi_axes = Eigen::Vector3d::Ones();
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  double stamp = 0.0;  // s
  // 1-sigma error of the velocity along its worst axis (0: exact, as the simulator's truth): a
  // predictor may grow the ellipsoid with it (a young track's velocity is a guess).
  double velocity_sigma_mps = 0.0;

  Eigen::Vector3d center_at(double t) const { return position + (t - stamp) * velocity; }
  Eigen::Matrix3d theta() const;
  // (p - c)^T Theta (p - c): < 1 inside, 1 on the surface.
  double mahalanobis_sq(const Eigen::Vector3d& p, double t) const;
  bool contains(const Eigen::Vector3d& p, double t) const { return mahalanobis_sq(p, t) <= 1.0; }
  // A lower bound of the Euclidean distance from p to the surface (0 inside): the distance
  // to the centre less the largest semi-axis, or, inside the sphere of the smallest axis, exact.
  double distance_lower_bound(const Eigen::Vector3d& p, double t) const;
};

}  // namespace kestrel
