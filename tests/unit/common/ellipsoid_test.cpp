#include "kestrel/common/ellipsoid.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

using kestrel::MovingEllipsoid;

TEST(Ellipsoid, MovesWithItsVelocity) {
  MovingEllipsoid e;
  e.position = {1, 0, 1};
  e.velocity = {2, 0, 0};
  e.semi_axes = {0.5, 0.3, 0.9};
  e.stamp = 10.0;
  EXPECT_TRUE((e.center_at(10.5) - Eigen::Vector3d(2, 0, 1)).norm() < 1e-12);
  // On the surface along each axis: mahalanobis 1.
  EXPECT_NEAR(e.mahalanobis_sq({2.5, 0, 1}, 10.5), 1.0, 1e-12);
  EXPECT_NEAR(e.mahalanobis_sq({2, 0.3, 1}, 10.5), 1.0, 1e-12);
  EXPECT_NEAR(e.mahalanobis_sq({2, 0, 1.9}, 10.5), 1.0, 1e-12);
  EXPECT_FALSE(e.contains({2.5, 0, 1}, 10.0));  // it has not arrived yet
}

TEST(Ellipsoid, ThetaMatchesThePapersDefinitionUnderRotation) {
  MovingEllipsoid e;
  e.semi_axes = {2.0, 1.0, 1.0};
  e.rotation = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  // The long axis now points along world y: (0, 2, 0) is on the surface, (2, 0, 0) outside.
  EXPECT_NEAR(e.mahalanobis_sq({0, 2, 0}, 0), 1.0, 1e-12);
  EXPECT_NEAR(e.mahalanobis_sq({2, 0, 0}, 0), 4.0, 1e-12);
  Eigen::Vector3d x(0.3, -0.7, 0.2);
  EXPECT_NEAR(x.dot(e.theta() * x), e.mahalanobis_sq(x, 0), 1e-12);
}

TEST(Ellipsoid, DistanceLowerBound) {
  MovingEllipsoid e;
  e.semi_axes = {1, 1, 1};
  EXPECT_NEAR(e.distance_lower_bound({3, 0, 0}, 0), 2.0, 1e-12);  // exact for a sphere
  EXPECT_EQ(e.distance_lower_bound({0.5, 0, 0}, 0), 0.0);
}
