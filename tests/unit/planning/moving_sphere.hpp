// Test helper: a moving obstacle that is a sphere of radius r at p, moving at v, seen at stamp.
#pragma once

#include <Eigen/Core>

#include "kestrel/common/ellipsoid.hpp"

namespace kestrel::planning::test {

inline MovingEllipsoid sphere(const Eigen::Vector3d& p, const Eigen::Vector3d& v, double r, double stamp) {
  MovingEllipsoid e;
  e.position = p;
  e.velocity = v;
  e.semi_axes = Eigen::Vector3d(r, r, r);
  e.stamp = stamp;
  return e;
}

}  // namespace kestrel::planning::test
