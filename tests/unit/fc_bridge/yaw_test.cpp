// Yaw: direction of travel with its analytic rate, and the rate limiter against step responses
// worked out by hand (including the wrap at +-pi).
#include <gtest/gtest.h>

#include <cmath>

#include "kestrel/fc/angles.hpp"
#include "kestrel/fc/yaw.hpp"

namespace kestrel::fc {
namespace {

TEST(TravelYaw, DirectionAndRate) {
  // Going north-west at 1 m/s: yaw 135 deg.
  auto t = travel_yaw(Eigen::Vector3d(-1, 1, 0) / std::sqrt(2.0), Eigen::Vector3d::Zero(), 0.3);
  ASSERT_TRUE(t);
  EXPECT_NEAR(t->yaw_rad, 3 * M_PI / 4, 1e-12);
  EXPECT_NEAR(t->rate_radps, 0.0, 1e-12);
  // A circle of radius 2 m at 1 m/s, counter-clockwise, at its east point: velocity north,
  // centripetal acceleration 0.5 m/s^2 west; yaw rate v / r = 0.5 rad/s.
  t = travel_yaw({0, 1, 0}, {-0.5, 0, 0}, 0.3);
  ASSERT_TRUE(t);
  EXPECT_NEAR(t->yaw_rad, M_PI_2, 1e-12);
  EXPECT_NEAR(t->rate_radps, 0.5, 1e-12);
  // Vertical speed does not count; too slow: no direction.
  EXPECT_FALSE(travel_yaw({0.1, 0.1, 2.0}, Eigen::Vector3d::Zero(), 0.3));
}

TEST(YawRateLimiter, StepIsRateLimited) {
  YawRateLimiter l(1.0);  // 1 rad/s
  l.reset(0.0);
  // Target 0.51 rad: 0.02 rad per 20 ms step at 1 rad/s for 25 steps, the last 0.01 rad in the 26th.
  for (int i = 1; i <= 26; ++i) {
    const YawTarget y = l.step({0.51, 0.0}, 0.02);
    EXPECT_NEAR(y.yaw_rad, std::min(0.51, 0.02 * i), 1e-12) << i;
    EXPECT_NEAR(y.rate_radps, i <= 25 ? 1.0 : 0.0, 1e-12) << i;
  }
  EXPECT_NEAR(l.step({0.51, 0.0}, 0.02).yaw_rad, 0.51, 1e-12);
}

TEST(YawRateLimiter, TurnsTheShortWayAcrossPi) {
  YawRateLimiter l(2.0);
  l.reset(3.0);  // just below +pi
  // Target -3.0 is 0.283 rad away through +-pi (not 6 rad the other way): positive turn.
  YawTarget y = l.step({-3.0, 0.0}, 0.05);  // 0.1 rad
  EXPECT_NEAR(y.yaw_rad, 3.1, 1e-12);
  EXPECT_GT(y.rate_radps, 0.0);
  y = l.step({-3.0, 0.0}, 0.05);  // 3.2 wraps to 3.2 - 2 pi
  EXPECT_NEAR(y.yaw_rad, 3.2 - 2 * M_PI, 1e-12);
  y = l.step({-3.0, 0.0}, 0.05);  // remaining 0.083 < 0.1: reached
  EXPECT_NEAR(y.yaw_rad, -3.0, 1e-12);
}

TEST(YawRateLimiter, FeedForwardRateIsClampedWhenTracking) {
  YawRateLimiter l(0.5);
  l.reset(1.0);
  const YawTarget y = l.step({1.0, 0.8}, 0.02);  // on target, target turning at 0.8 rad/s
  EXPECT_NEAR(y.yaw_rad, 1.0, 1e-12);
  EXPECT_NEAR(y.rate_radps, 0.5, 1e-12);
}

TEST(YawRateLimiter, ZeroDtDoesNotMove) {
  YawRateLimiter l(1.0);
  l.reset(0.2);
  EXPECT_NEAR(l.step({1.0, 0.0}, 0.0).yaw_rad, 0.2, 1e-12);
}

TEST(YawConfig, Validation) {
  YawConfig c;
  c.max_rate_radps = 0.0;
  EXPECT_THROW(c.validate(), std::invalid_argument);
  c = {};
  c.min_speed_mps = -1.0;
  EXPECT_THROW(c.validate(), std::invalid_argument);
  EXPECT_THROW(YawRateLimiter(0.0), std::invalid_argument);
}

}  // namespace
}  // namespace kestrel::fc
