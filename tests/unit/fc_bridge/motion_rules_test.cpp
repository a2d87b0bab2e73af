// Brake and take-off rules against constant-acceleration kinematics done by hand.
#include <gtest/gtest.h>

#include "kestrel/fc/motion_rules.hpp"

namespace kestrel::fc {
namespace {

void expect_vec(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double eps = 1e-12) {
  EXPECT_NEAR(a.x(), b.x(), eps);
  EXPECT_NEAR(a.y(), b.y(), eps);
  EXPECT_NEAR(a.z(), b.z(), eps);
}

TEST(BrakeRule, StopsWhereConstantDecelerationSays) {
  // 1.5 m/s along (3, 4, 0)/5 from (1, 2, 1.5) at t = 10 s, braking at 2 m/s^2:
  // stops after 0.75 s, 0.5625 m further: at (1 + 0.3375, 2 + 0.45, 1.5).
  const Eigen::Vector3d v = Eigen::Vector3d(3, 4, 0) / 5 * 1.5;
  const BrakeRule b({1, 2, 1.5}, v, 10.0, 2.0);
  EXPECT_NEAR(b.stop_time(), 10.75, 1e-12);
  expect_vec(b.stop_point(), {1.3375, 2.45, 1.5});
  // Half way in time: speed 0.75 m/s, travelled 1.5 * 0.375 - 0.5 * 2 * 0.375^2 = 0.421875 m.
  const Kinematics k = b.sample(10.375);
  expect_vec(k.velocity, Eigen::Vector3d(3, 4, 0) / 5 * 0.75);
  expect_vec(k.position, Eigen::Vector3d(1, 2, 1.5) + Eigen::Vector3d(3, 4, 0) / 5 * 0.421875);
  expect_vec(k.acceleration, -Eigen::Vector3d(3, 4, 0) / 5 * 2.0);
  // At the start: the exact start state (continuous command).
  expect_vec(b.sample(10.0).position, {1, 2, 1.5});
  expect_vec(b.sample(10.0).velocity, v);
  // After the stop: held, at rest.
  for (double t : {10.75, 11.0, 100.0}) {
    expect_vec(b.sample(t).position, b.stop_point());
    expect_vec(b.sample(t).velocity, Eigen::Vector3d::Zero());
    expect_vec(b.sample(t).acceleration, Eigen::Vector3d::Zero());
  }
}

TEST(BrakeRule, FromRestHoldsAtOnce) {
  const BrakeRule b({1, 1, 1}, Eigen::Vector3d::Zero(), 0.0, 3.0);
  EXPECT_EQ(b.stop_time(), 0.0);
  expect_vec(b.sample(0.0).position, {1, 1, 1});
}

TEST(BrakeRule, VerticalMotionToo) {
  // Descending at 1 m/s braking at 2 m/s^2: stops 0.25 m lower.
  const BrakeRule b({0, 0, 2}, {0, 0, -1}, 0.0, 2.0);
  expect_vec(b.stop_point(), {0, 0, 1.75});
  expect_vec(brake_stop_point({0, 0, 2}, {0, 0, -1}, 2.0), {0, 0, 1.75});
}

TEST(BrakeRule, RejectsBadInput) {
  EXPECT_THROW(BrakeRule({0, 0, 0}, {1, 0, 0}, 0.0, 0.0), std::invalid_argument);
  EXPECT_THROW(BrakeRule({0, 0, NAN}, {1, 0, 0}, 0.0, 1.0), std::invalid_argument);
}

TEST(TakeoffRule, ClimbsAtTheRateThenHolds) {
  const TakeoffRule r({2, 3, 0.05}, 1.5, 100.0, 0.5);  // 1.45 m at 0.5 m/s: 2.9 s
  EXPECT_NEAR(r.end_time(), 102.9, 1e-12);
  expect_vec(r.sample(99.0).position, {2, 3, 0.05});      // before the start: at the start
  expect_vec(r.sample(101.0).position, {2, 3, 0.55});
  expect_vec(r.sample(101.0).velocity, {0, 0, 0.5});
  expect_vec(r.sample(103.0).position, {2, 3, 1.5});
  expect_vec(r.sample(103.0).velocity, Eigen::Vector3d::Zero());
  EXPECT_THROW(TakeoffRule({0, 0, 2}, 1.5, 0.0, 0.5), std::invalid_argument);  // target below
}

}  // namespace
}  // namespace kestrel::fc
