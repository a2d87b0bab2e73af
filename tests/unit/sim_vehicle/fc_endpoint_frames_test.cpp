// NED/FRD <-> ENU/FLU conversions against hand-worked values.
#include "kestrel/sim/fc_endpoint_frames.hpp"

#include <cmath>

#include <gtest/gtest.h>

namespace kestrel::sim::frames {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;

// ZYX Euler angles (yaw about z, then pitch about the new y, then roll about the new x),
// built from axis rotations only: independent of the code under test.
Eigen::Quaterniond zyx(double yaw, double pitch, double roll) {
  return Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
         Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX());
}

// Same rotation (either sign of the quaternion).
void expect_same_rotation(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) {
  EXPECT_NEAR(std::abs(a.dot(b)), 1.0, 1e-12) << "a = " << a.coeffs().transpose() << ", b = " << b.coeffs().transpose();
}

TEST(Frames, PointEastNorthUpIsNorthEastDown) {
  // 1 m east, 2 m north, 3 m up = 2 m north, 1 m east, 3 m below the origin's down axis.
  EXPECT_EQ(ned_from_enu({1, 2, 3}), Eigen::Vector3d(2, 1, -3));
  EXPECT_EQ(enu_from_ned({2, 1, -3}), Eigen::Vector3d(1, 2, 3));
}

TEST(Frames, VelocityAndBodyVectors) {
  // Climbing at 0.5 m/s while flying north at 4 m/s: vz = −0.5 in NED.
  EXPECT_EQ(ned_from_enu({0, 4, 0.5}), Eigen::Vector3d(4, 0, -0.5));
  // A body rate about "left" (FLU y) is minus the rate about "right" (FRD y); up vs down likewise.
  EXPECT_EQ(frd_from_flu({0.1, 0.2, 0.3}), Eigen::Vector3d(0.1, -0.2, -0.3));
  EXPECT_EQ(flu_from_frd({0.1, -0.2, -0.3}), Eigen::Vector3d(0.1, 0.2, 0.3));
}

TEST(Frames, AbsentFieldsStayAbsent) {
  const Eigen::Vector3d v = enu_from_ned({NAN, 1.0, NAN});
  EXPECT_EQ(v.x(), 1.0);
  EXPECT_TRUE(std::isnan(v.y()));
  EXPECT_TRUE(std::isnan(v.z()));
}

TEST(Frames, Yaw90EnuIsYaw0Ned) {
  // Facing north: ENU yaw 90° (from east, counter-clockwise) is NED yaw 0 (from north, clockwise).
  EXPECT_NEAR(yaw_ned_from_enu(90 * kDeg), 0.0, 1e-15);
  EXPECT_NEAR(yaw_ned_from_enu(0.0), 90 * kDeg, 1e-15);          // facing east
  EXPECT_NEAR(yaw_ned_from_enu(180 * kDeg), -90 * kDeg, 1e-15);  // facing west
  EXPECT_NEAR(yaw_enu_from_ned(-90 * kDeg), -kPi, 1e-15);         // west, wrapped to [−π, π)
  EXPECT_NEAR(yaw_enu_from_ned(kPi), -90 * kDeg, 1e-15);          // south
  EXPECT_DOUBLE_EQ(yaw_rate_ned_from_enu(0.5), -0.5);
  // The attitude: level, facing north, is the identity in NED/FRD.
  expect_same_rotation(q_ned_frd_from_enu_flu(zyx(90 * kDeg, 0, 0)), Eigen::Quaterniond::Identity());
  // Level facing east: NED yaw 90°.
  expect_same_rotation(q_ned_frd_from_enu_flu(Eigen::Quaterniond::Identity()), zyx(90 * kDeg, 0, 0));
}

TEST(Frames, RolledAndPitchedAttitude) {
  // Facing north-east (ENU yaw 45°), nose 20° up, right wing 10° down.
  //   FLU: pitch about the left axis, nose up = −20°; right wing down = roll +10° about forward.
  //   FRD: pitch about the right axis, nose up = +20°; right wing down = roll +10°;
  //   NED yaw = 90° − 45° = 45°.
  const Eigen::Quaterniond q_enu_flu = zyx(45 * kDeg, -20 * kDeg, 10 * kDeg);
  const Eigen::Quaterniond q_ned_frd = zyx(45 * kDeg, 20 * kDeg, 10 * kDeg);
  expect_same_rotation(q_ned_frd_from_enu_flu(q_enu_flu), q_ned_frd);
  expect_same_rotation(q_enu_flu_from_ned_frd(q_ned_frd), q_enu_flu);
  // The nose direction, rotated into each world frame, is the same physical direction.
  const Eigen::Vector3d nose_enu = q_enu_flu * Eigen::Vector3d::UnitX();
  const Eigen::Vector3d nose_ned = q_ned_frd_from_enu_flu(q_enu_flu) * Eigen::Vector3d::UnitX();
  EXPECT_NEAR((ned_from_enu(nose_enu) - nose_ned).norm(), 0.0, 1e-12);
  EXPECT_GT(nose_enu.z(), 0.0);  // nose up
  EXPECT_NEAR(nose_enu.z(), std::sin(20 * kDeg), 1e-12);
  // The right wing points down in both.
  const Eigen::Vector3d right_enu = q_enu_flu * Eigen::Vector3d(0, -1, 0);
  EXPECT_NEAR(right_enu.z(), -std::sin(10 * kDeg) * std::cos(20 * kDeg), 1e-12);
  EXPECT_NEAR((ned_from_enu(right_enu) - q_ned_frd * Eigen::Vector3d::UnitY()).norm(), 0.0, 1e-12);
}

TEST(Frames, AttitudeRoundTripForManyAttitudes) {
  for (int i = 0; i < 50; ++i) {
    const Eigen::Quaterniond q = zyx(0.37 * i - 3.0, 0.05 * i - 1.2, 0.11 * i - 2.5);
    expect_same_rotation(q_enu_flu_from_ned_frd(q_ned_frd_from_enu_flu(q)), q);
    EXPECT_GE(q_ned_frd_from_enu_flu(q).w(), 0.0);
    // Any body vector maps consistently.
    const Eigen::Vector3d b(0.3, -0.7, 0.2);
    EXPECT_NEAR((ned_from_enu(q * b) - q_ned_frd_from_enu_flu(q) * frd_from_flu(b)).norm(), 0.0, 1e-12);
  }
}

}  // namespace
}  // namespace kestrel::sim::frames
