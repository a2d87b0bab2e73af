#include "kestrel/runtime/convert.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace kestrel::runtime;

TEST(Convert, TimeRoundTripsAndNormalisesNegatives) {
  auto t = to_time_msg(int64_t{1'700'000'000'123'456'789});
  EXPECT_EQ(t.sec(), 1700000000);
  EXPECT_EQ(t.nanosec(), 123456789u);
  EXPECT_EQ(to_ns(t), 1'700'000'000'123'456'789);
  auto n = to_time_msg(int64_t{-1});  // one nanosecond before the epoch
  EXPECT_EQ(n.sec(), -1);
  EXPECT_EQ(n.nanosec(), 999999999u);
  EXPECT_NEAR(to_seconds(to_time_msg(12.25)), 12.25, 1e-9);
}

TEST(Convert, PoseRoundTrip) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  T.translation() = Eigen::Vector3d(1, -2, 3);
  Eigen::Isometry3d back = from_msg(to_pose(T));
  EXPECT_TRUE(back.isApprox(T, 1e-12));
  geometry_msgs::msg::Point p;
  p.x(std::nan(""));
  EXPECT_FALSE(is_finite(p));
}
