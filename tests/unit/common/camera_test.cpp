#include "kestrel/common/camera.hpp"

#include <gtest/gtest.h>

#include <cmath>

using kestrel::PinholeCamera;

TEST(Camera, D455FieldOfViewIsAbout87By58Degrees) {
  auto cam = PinholeCamera::d455_848x480();
  const double deg = 180.0 / M_PI;
  // 2 atan(424 / 426) and 2 atan(240 / 426), worked out by hand.
  EXPECT_NEAR(cam.horizontal_fov_rad() * deg, 89.73, 0.05);
  EXPECT_NEAR(cam.vertical_fov_rad() * deg, 58.79, 0.05);
}

TEST(Camera, ProjectAndBackProjectAreInverse) {
  auto cam = PinholeCamera::d455_848x480();
  Eigen::Vector3d p(0.5, -0.25, 2.0);
  double u, v;
  ASSERT_TRUE(cam.project(p, &u, &v));
  EXPECT_NEAR(u, 426.0 * 0.25 + 424.0, 1e-12);
  EXPECT_NEAR(v, -426.0 * 0.125 + 240.0, 1e-12);
  EXPECT_TRUE((cam.back_project(u, v, 2.0) - p).norm() < 1e-12);
  EXPECT_FALSE(cam.project(Eigen::Vector3d(0, 0, -1), &u, &v));
}

TEST(Camera, ForwardCameraLooksAlongBodyX) {
  Eigen::Isometry3d T_body_camera = kestrel::camera_extrinsic(Eigen::Vector3d(0.1, 0, 0), 0, 0, 0);
  // Optical z (forward) is body +x; optical x (right) is body -y; optical y (down) is body -z.
  EXPECT_TRUE((T_body_camera * Eigen::Vector3d(0, 0, 1) - Eigen::Vector3d(1.1, 0, 0)).norm() < 1e-12);
  EXPECT_TRUE((T_body_camera.linear() * Eigen::Vector3d(1, 0, 0) - Eigen::Vector3d(0, -1, 0)).norm() < 1e-12);
  EXPECT_TRUE((T_body_camera.linear() * Eigen::Vector3d(0, 1, 0) - Eigen::Vector3d(0, 0, -1)).norm() < 1e-12);
  // Pitched down by 90 degrees (positive pitch about body y turns x toward -z): looks at the ground.
  Eigen::Isometry3d down = kestrel::camera_extrinsic(Eigen::Vector3d::Zero(), 0, M_PI / 2, 0);
  EXPECT_TRUE((down.linear() * Eigen::Vector3d(0, 0, 1) - Eigen::Vector3d(0, 0, -1)).norm() < 1e-12);
}
