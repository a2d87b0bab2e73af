#include <gtest/gtest.h>

#include <cmath>

#include "kestrel/capture/groundtruth.hpp"
#include "kestrel/common/camera.hpp"

namespace kestrel::capture {
namespace {

constexpr double kPi = 3.14159265358979323846;

TumPose pose_at(int64_t stamp_ns, const Eigen::Vector3d& t, const Eigen::Matrix3d& R = Eigen::Matrix3d::Identity()) {
  TumPose p;
  p.stamp_ns = stamp_ns;
  p.T_dataset_tracked.linear() = R;
  p.T_dataset_tracked.translation() = t;
  return p;
}

GroundtruthConfig kestrel_mount() {
  GroundtruthConfig c;
  c.T_body_camera = camera_extrinsic(Eigen::Vector3d(0.1, 0.0, 0.0), 0.0, 0.0, 0.0);  // config/perception.yaml
  return c;
}

// The camera (optical: z forward, x right, y down) at the dataset origin with identity rotation
// looks along the dataset's +z. The body (FLU) 0.1 m behind it has its forward axis x along
// dataset +z, its left axis y along dataset -x (the camera's right is x), its up axis z along
// dataset -y (the camera's down is y), and sits at (0, 0, -0.1).
TEST(Groundtruth, DatasetWorldAppliesTheMountingByHand) {
  const auto out = groundtruth_to_odometry({pose_at(5, Eigen::Vector3d::Zero())}, kestrel_mount());
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].stamp_ns, 5);
  EXPECT_NEAR((out[0].position_m - Eigen::Vector3d(0, 0, -0.1)).norm(), 0.0, 1e-15);
  const Eigen::Matrix3d R = out[0].q_world_body.toRotationMatrix();
  EXPECT_NEAR((R.col(0) - Eigen::Vector3d(0, 0, 1)).norm(), 0.0, 1e-15);   // forward
  EXPECT_NEAR((R.col(1) - Eigen::Vector3d(-1, 0, 0)).norm(), 0.0, 1e-15);  // left
  EXPECT_NEAR((R.col(2) - Eigen::Vector3d(0, -1, 0)).norm(), 0.0, 1e-15);  // up
  EXPECT_EQ(out[0].velocity_body_mps, Eigen::Vector3d::Zero());  // one pose: no motion known
}

// first_body: the first body pose is (0, 0, h) with identity rotation. The camera then moves 1 m
// along its optical z in 0.5 s and turns 90 degrees about its optical -y (a left turn, since optical
// y points down): the body has moved 1 m forward (+x) at 2 m/s and yawed +90 degrees at pi rad/s.
TEST(Groundtruth, FirstBodyWorldStartsAtTheGivenHeightFacingX) {
  GroundtruthConfig c = kestrel_mount();
  c.world = GroundtruthWorld::kFirstBody;
  c.first_body_height_m = 1.5;
  // Arbitrary start in the motion-capture frame: rotated, away from the origin.
  const Eigen::Matrix3d R0 = Eigen::AngleAxisd(0.7, Eigen::Vector3d(0.2, -1, 0.4).normalized()).toRotationMatrix();
  const Eigen::Vector3d t0(2.0, -1.0, 0.8);
  const Eigen::Matrix3d turn_left = Eigen::AngleAxisd(kPi / 2, Eigen::Vector3d(0, -1, 0)).toRotationMatrix();
  const auto out = groundtruth_to_odometry(
      {pose_at(0, t0, R0), pose_at(500'000'000, t0 + R0 * Eigen::Vector3d(0, 0, 1), R0 * turn_left)}, c);
  ASSERT_EQ(out.size(), 2u);
  EXPECT_NEAR((out[0].position_m - Eigen::Vector3d(0, 0, 1.5)).norm(), 0.0, 1e-12);
  EXPECT_NEAR(out[0].q_world_body.angularDistance(Eigen::Quaterniond::Identity()), 0.0, 1e-12);
  // The body's origin is 0.1 m behind the camera along its forward axis. After the turn, the body's
  // forward is world +y, so the body origin is at camera - 0.1 * (+y): camera at (1.1, 0, 1.5)
  // (it started 0.1 m ahead of the body at x = 0.1 and moved 1 m along x).
  EXPECT_NEAR((out[1].position_m - Eigen::Vector3d(1.1, -0.1, 1.5)).norm(), 0.0, 1e-12);
  const Eigen::Vector3d forward = out[1].q_world_body.toRotationMatrix().col(0);
  EXPECT_NEAR((forward - Eigen::Vector3d(0, 1, 0)).norm(), 0.0, 1e-12);
  // Two poses: one-sided differences. World velocity (1.1, -0.1, 0) / 0.5 s = (2.2, -0.2, 0) m/s;
  // in the first body frame (= world) that is the same; in the second, rotated by -90 degrees yaw.
  EXPECT_NEAR((out[0].velocity_body_mps - Eigen::Vector3d(2.2, -0.2, 0)).norm(), 0.0, 1e-9);
  EXPECT_NEAR((out[1].velocity_body_mps - Eigen::Vector3d(-0.2, -2.2, 0)).norm(), 0.0, 1e-9);
  EXPECT_NEAR((out[0].angular_velocity_body_radps - Eigen::Vector3d(0, 0, kPi)).norm(), 0.0, 1e-9);
}

// A marker body tracked instead of the camera: T_tracked_camera moves the camera 0.05 m along the
// marker's x; with identity marker pose the body lands 0.05 m further along dataset +x.
TEST(Groundtruth, TrackedToCameraIsApplied) {
  GroundtruthConfig c = kestrel_mount();
  c.T_tracked_camera.translation() = Eigen::Vector3d(0.05, 0, 0);
  const auto out = groundtruth_to_odometry({pose_at(0, Eigen::Vector3d::Zero())}, c);
  EXPECT_NEAR((out[0].position_m - Eigen::Vector3d(0.05, 0, -0.1)).norm(), 0.0, 1e-15);
}

// Central differences in the middle: constant velocity along x comes out exactly.
TEST(Groundtruth, CentralDifferenceInTheMiddle) {
  GroundtruthConfig c;
  // The body is the tracked camera here (the default mount is config/capture.yaml's, 0.1 m ahead,
  // looking forward), so the velocity along the camera's x is the body's.
  c.T_body_camera = Eigen::Isometry3d::Identity();
  std::vector<TumPose> p;
  for (int i = 0; i < 3; ++i) p.push_back(pose_at(i * 10'000'000LL, Eigen::Vector3d(0.03 * i, 0, 0)));
  const auto out = groundtruth_to_odometry(p, c);
  for (const auto& s : out) EXPECT_NEAR((s.velocity_body_mps - Eigen::Vector3d(3.0, 0, 0)).norm(), 0.0, 1e-9);
}

}  // namespace
}  // namespace kestrel::capture
