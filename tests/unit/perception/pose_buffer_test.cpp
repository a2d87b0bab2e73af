#include "kestrel/perception/pose_buffer.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

using kestrel::perception::PoseBuffer;
using kestrel::perception::StampedPose;

namespace {

StampedPose pose(double t, Eigen::Vector3d p, double yaw_rad) {
  return {t, p, Eigen::Quaterniond(Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()))};
}

double yaw_of(const Eigen::Isometry3d& T) { return std::atan2(T.linear()(1, 0), T.linear()(0, 0)); }

}  // namespace

TEST(PoseBuffer, InterpolatesPositionLinearlyAndRotationBySlerp) {
  PoseBuffer buffer(0.05, 2.0);
  ASSERT_EQ(buffer.add(pose(1.00, {0, 0, 0}, 0.0)), PoseBuffer::Insert::kOk);
  ASSERT_EQ(buffer.add(pose(1.02, {0.2, -0.4, 0.02}, M_PI / 2)), PoseBuffer::Insert::kOk);
  Eigen::Isometry3d T;
  // Halfway: half of each translation, 45 degrees of yaw.
  ASSERT_EQ(buffer.lookup(1.01, &T), PoseBuffer::Lookup::kOk);
  EXPECT_NEAR((T.translation() - Eigen::Vector3d(0.1, -0.2, 0.01)).norm(), 0.0, 1e-12);
  EXPECT_NEAR(yaw_of(T), M_PI / 4, 1e-12);
  // A quarter of the way: slerp turns at constant rate, so 22.5 degrees.
  ASSERT_EQ(buffer.lookup(1.005, &T), PoseBuffer::Lookup::kOk);
  EXPECT_NEAR((T.translation() - Eigen::Vector3d(0.05, -0.1, 0.005)).norm(), 0.0, 1e-12);
  EXPECT_NEAR(yaw_of(T), M_PI / 8, 1e-12);
  // The ends are the samples themselves.
  ASSERT_EQ(buffer.lookup(1.02, &T), PoseBuffer::Lookup::kOk);
  EXPECT_NEAR(yaw_of(T), M_PI / 2, 1e-12);
  EXPECT_NEAR(T.translation().x(), 0.2, 1e-12);
}

TEST(PoseBuffer, SlerpTakesTheShortWayAcrossPlusMinusPi) {
  PoseBuffer buffer(0.05, 2.0);
  buffer.add(pose(0.0, {0, 0, 0}, M_PI - 0.1));
  buffer.add(pose(0.02, {0, 0, 0}, -M_PI + 0.1));  // 0.2 rad further, through pi
  Eigen::Isometry3d T;
  ASSERT_EQ(buffer.lookup(0.01, &T), PoseBuffer::Lookup::kOk);
  EXPECT_NEAR(std::abs(yaw_of(T)), M_PI, 1e-9);
}

TEST(PoseBuffer, GapRuleRejectsBracketsWiderThanMaxGap) {
  PoseBuffer buffer(0.05, 10.0);
  buffer.add(pose(2.00, {0, 0, 0}, 0));
  buffer.add(pose(2.04, {0, 0, 0}, 0));  // 40 ms: fine
  buffer.add(pose(2.14, {1, 0, 0}, 0));  // 100 ms: a gap
  Eigen::Isometry3d T;
  EXPECT_EQ(buffer.lookup(2.03, &T), PoseBuffer::Lookup::kOk);
  EXPECT_EQ(buffer.lookup(2.05, &T), PoseBuffer::Lookup::kGap);
  EXPECT_EQ(buffer.lookup(2.13, &T), PoseBuffer::Lookup::kGap);
  // Exactly on a sample needs no bracket, even at a gap's edge.
  EXPECT_EQ(buffer.lookup(2.04, &T), PoseBuffer::Lookup::kOk);
  EXPECT_EQ(buffer.lookup(2.14, &T), PoseBuffer::Lookup::kOk);
  EXPECT_NEAR(T.translation().x(), 1.0, 1e-12);
}

TEST(PoseBuffer, OutsideTheBufferIsTooOldOrTooNewNeverExtrapolated) {
  PoseBuffer buffer(0.05, 10.0);
  Eigen::Isometry3d T;
  EXPECT_EQ(buffer.lookup(1.0, &T), PoseBuffer::Lookup::kEmpty);
  buffer.add(pose(1.0, {0, 0, 0}, 0));
  buffer.add(pose(1.01, {0, 0, 0}, 0));
  EXPECT_EQ(buffer.lookup(0.999, &T), PoseBuffer::Lookup::kTooOld);
  EXPECT_EQ(buffer.lookup(1.011, &T), PoseBuffer::Lookup::kTooNew);
}

TEST(PoseBuffer, RejectsNonIncreasingAndInvalidSamples) {
  PoseBuffer buffer(0.05, 10.0);
  EXPECT_EQ(buffer.add(pose(1.0, {0, 0, 0}, 0)), PoseBuffer::Insert::kOk);
  EXPECT_EQ(buffer.add(pose(1.0, {0, 0, 0}, 0)), PoseBuffer::Insert::kNotIncreasing);
  EXPECT_EQ(buffer.add(pose(0.9, {0, 0, 0}, 0)), PoseBuffer::Insert::kNotIncreasing);
  StampedPose bad = pose(1.1, {0, 0, 0}, 0);
  bad.orientation.coeffs() *= 2.0;
  EXPECT_EQ(buffer.add(bad), PoseBuffer::Insert::kInvalid);
  bad = pose(1.1, {std::numeric_limits<double>::quiet_NaN(), 0, 0}, 0);
  EXPECT_EQ(buffer.add(bad), PoseBuffer::Insert::kInvalid);
  bad = pose(std::numeric_limits<double>::infinity(), {0, 0, 0}, 0);
  EXPECT_EQ(buffer.add(bad), PoseBuffer::Insert::kInvalid);
  EXPECT_EQ(buffer.size(), 1u);
  // A quaternion off by a little is renormalised.
  StampedPose slightly = pose(1.01, {0, 0, 0}, 0.3);
  slightly.orientation.coeffs() *= 1.005;
  EXPECT_EQ(buffer.add(slightly), PoseBuffer::Insert::kOk);
  Eigen::Isometry3d T;
  ASSERT_EQ(buffer.lookup(1.01, &T), PoseBuffer::Lookup::kOk);
  EXPECT_NEAR(T.linear().determinant(), 1.0, 1e-12);
}

TEST(PoseBuffer, KeepsOnlyTheHistoryWindow) {
  PoseBuffer buffer(0.05, 1.0);
  for (int k = 0; k <= 300; ++k) buffer.add(pose(0.01 * k, {0, 0, 0}, 0));
  EXPECT_NEAR(buffer.newest_stamp(), 3.0, 1e-12);
  EXPECT_GE(buffer.oldest_stamp(), 2.0 - 1e-9);
  EXPECT_LE(buffer.oldest_stamp(), 2.0 + 0.01 + 1e-9);
}
