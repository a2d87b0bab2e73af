// The heading along a trajectory faces the direction of travel, and is kept when creeping.
#include <gtest/gtest.h>

#include <vector>

#include "kestrel/planning/yaw_planner.hpp"

namespace kestrel::planning {
namespace {

using Eigen::Vector3d;

// A cubic B-spline along +x at speed_mps: evenly spaced control points, knot span 0.1 s.
UniformBspline straight_line(double speed_mps, double start_time_s, int n = 40) {
  std::vector<Vector3d> cps;
  for (int i = 0; i < n; ++i) cps.emplace_back(speed_mps * 0.1 * i, 0.0, 1.0);
  return UniformBspline(cps, 3, 0.1, start_time_s);
}

TEST(YawPlanner, TheHeadingTurnsToTheDirectionOfTravelAtTheRateLimit) {
  const UniformBspline line = straight_line(2.0, 100.0);
  YawConfig cfg;  // 1.5 rad/s: 0.15 rad per 0.1 s knot span
  const std::vector<double> y = yaw_control_points(line, 0.5, 0.0, cfg);
  ASSERT_EQ(static_cast<int>(y.size()), line.num_control_points());
  // The first three continue the start (yaw 0.5, at rest); then 0.35, 0.20, 0.05, 0 (+x).
  EXPECT_DOUBLE_EQ(y[0], 0.5);
  EXPECT_DOUBLE_EQ(y[2], 0.5);
  EXPECT_NEAR(y[3], 0.35, 1e-12);
  EXPECT_NEAR(y[4], 0.20, 1e-12);
  EXPECT_NEAR(y[5], 0.05, 1e-12);
  for (std::size_t i = 6; i < y.size(); ++i) EXPECT_NEAR(y[i], 0.0, 1e-12) << i;
}

TEST(YawPlanner, BelowTheMinimumSpeedTheHeadingIsKept) {
  const UniformBspline creeping = straight_line(0.1, 100.0);  // below min_speed_mps 0.3
  const std::vector<double> y = yaw_control_points(creeping, 0.7, 0.0, YawConfig{});
  for (double v : y) EXPECT_DOUBLE_EQ(v, 0.7);
}

}  // namespace
}  // namespace kestrel::planning
