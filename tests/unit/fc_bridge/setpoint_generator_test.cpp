// The setpoint generator: switching to a new trajectory at its start time without a jump,
// refusing one that would jump, braking continuously from a trajectory, the heading rules.
#include <gtest/gtest.h>

#include <cmath>

#include "kestrel/fc/angles.hpp"
#include "kestrel/fc/setpoint_generator.hpp"
#include "kestrel/planning/bspline_fit.hpp"

namespace kestrel::fc {
namespace {

constexpr double kT0 = 1.7e9;

// A straight line along +x at speed v from x0, as a cubic B-spline (equally spaced control points).
trajectory::Trajectory line(std::uint32_t id, double start_s, double x0, double v, int n = 20, double dt = 0.1) {
  trajectory::Trajectory t;
  t.trajectory_id = id;
  t.start_time_s = start_s;
  t.knot_span_s = dt;
  // The curve at the segment start is (Q0 + 4 Q1 + Q2) / 6 = Q1: put Q1 at x0.
  for (int i = 0; i < n; ++i) t.control_points.emplace_back(x0 + v * dt * (i - 1), 0.0, 1.5);
  return t;
}

std::shared_ptr<const FlightTrajectory> checked(const trajectory::Trajectory& t, double received) {
  auto c = check_trajectory(t, received, TrajectoryLimits{}, Geofence{});
  EXPECT_TRUE(c.trajectory) << c.message;
  return c.trajectory;
}

GeneratorConfig travel_config() {
  GeneratorConfig c;
  c.yaw.mode = YawMode::Travel;
  c.yaw.max_rate_radps = 1.0;
  c.max_velocity_jump_mps = 2.0;  // joining a 1 m/s line from a hold is fine
  return c;
}

TEST(SetpointGenerator, NoRuleNoSetpoint) {
  SetpointGenerator g(travel_config());
  EXPECT_FALSE(g.sample(kT0, nullptr).setpoint);
  g.track_vehicle();
  EXPECT_FALSE(g.sample(kT0, nullptr).setpoint);  // nothing to track without odometry
}

TEST(SetpointGenerator, SwitchesAtTheStartTimeWithoutAJump) {
  SetpointGenerator g(travel_config());
  g.hold({0, 0, 1.5});
  g.set_following(true);
  // First trajectory from the hold point, 1 m/s along x.
  g.offer(checked(line(1, kT0, 0.0, 1.0), kT0));
  ASSERT_TRUE(g.sample(kT0, nullptr).switched);
  // A replan made at kT0 + 0.5 for kT0 + 0.6, starting where the old one is then: x = 0.6.
  g.offer(checked(line(2, kT0 + 0.6, 0.6, 1.0), kT0 + 0.5));
  double last_x = -1.0;
  for (int i = 1; i <= 60; ++i) {
    const double now = kT0 + 0.02 * i;
    const auto tick = g.sample(now, nullptr);
    ASSERT_TRUE(tick.setpoint);
    EXPECT_EQ(tick.setpoint->trajectory_id, now < kT0 + 0.6 - 1e-9 ? 1u : 2u) << i;
    EXPECT_NEAR(tick.setpoint->position.x(), 0.02 * i, 1e-6) << i;  // continuous: 1 m/s throughout
    EXPECT_NEAR(tick.setpoint->velocity.x(), 1.0, 1e-6);
    if (last_x >= 0) {
      EXPECT_NEAR(tick.setpoint->position.x() - last_x, 0.02, 1e-6);
    }
    last_x = tick.setpoint->position.x();
  }
}

TEST(SetpointGenerator, RefusesATrajectoryThatWouldJump) {
  GeneratorConfig c = travel_config();
  c.max_jump_m = 0.3;
  SetpointGenerator g(c);
  g.hold({0, 0, 1.5});
  g.set_following(true);
  g.offer(checked(line(5, kT0, 1.0, 0.5), kT0));  // starts 1 m away
  const auto tick = g.sample(kT0 + 0.01, nullptr);
  EXPECT_FALSE(tick.switched);
  EXPECT_NE(tick.refused.find("trajectory 5 refused (jump)"), std::string::npos) << tick.refused;
  EXPECT_NE(tick.refused.find("1.00 m"), std::string::npos) << tick.refused;
  EXPECT_EQ(g.rule(), RuleKind::Hold);
  EXPECT_EQ(tick.setpoint->position, Eigen::Vector3d(0, 0, 1.5));
  EXPECT_FALSE(g.pending());
}

TEST(SetpointGenerator, RefusesAVelocityJump) {
  SetpointGenerator g(travel_config());
  g.hold({0, 0, 1.5});
  g.set_following(true);
  g.offer(checked(line(6, kT0, 0.0, 2.5), kT0));  // 2.5 m/s from a standstill (limit 1 m/s)
  EXPECT_FALSE(g.sample(kT0, nullptr).refused.empty());
}

TEST(SetpointGenerator, WaitsForFollowing) {
  SetpointGenerator g(travel_config());
  g.hold({0, 0, 1.5});
  g.offer(checked(line(1, kT0, 0.0, 1.0), kT0));
  EXPECT_FALSE(g.sample(kT0 + 0.02, nullptr).switched);
  EXPECT_EQ(g.rule(), RuleKind::Hold);
  g.set_following(true);
  EXPECT_TRUE(g.sample(kT0 + 0.04, nullptr).switched);
}

TEST(SetpointGenerator, BrakeContinuesTheTrajectoryExactly) {
  GeneratorConfig c = travel_config();
  c.brake_deceleration_mps2 = 2.0;
  SetpointGenerator g(c);
  g.hold({0, 0, 1.5});
  g.set_following(true);
  g.offer(checked(line(1, kT0, 0.0, 1.0), kT0));
  g.sample(kT0, nullptr);
  g.brake(kT0 + 0.5, nullptr);  // at x = 0.5, 1 m/s: stops 0.25 m further after 0.5 s
  EXPECT_EQ(g.rule(), RuleKind::Brake);
  const auto at_start = g.sample(kT0 + 0.5, nullptr).setpoint;
  EXPECT_NEAR(at_start->position.x(), 0.5, 1e-6);
  EXPECT_NEAR(at_start->velocity.x(), 1.0, 1e-6);
  EXPECT_EQ(at_start->source, SetpointSource::Brake);
  const auto later = g.sample(kT0 + 0.75, nullptr).setpoint;
  EXPECT_NEAR(later->position.x(), 0.5 + 0.25 - 0.0625, 1e-6);
  const auto stopped = g.sample(kT0 + 2.0, nullptr).setpoint;
  EXPECT_NEAR(stopped->position.x(), 0.75, 1e-6);
  EXPECT_EQ(stopped->velocity, Eigen::Vector3d::Zero());
  EXPECT_EQ(stopped->source, SetpointSource::Hold);
  g.brake(kT0 + 2.1, nullptr);  // braking again while held: the hold stays
  EXPECT_NEAR(g.sample(kT0 + 2.2, nullptr).setpoint->position.x(), 0.75, 1e-6);
}

TEST(SetpointGenerator, BrakeAfterTheEndStartsAtTheEnd) {
  SetpointGenerator g(travel_config());
  g.hold({0, 0, 1.5});
  g.set_following(true);
  const auto t = checked(line(1, kT0, 0.0, 1.0, 8), kT0);  // 0.5 s long, ends moving at x = 0.5
  g.offer(t);
  g.sample(kT0, nullptr);
  g.brake(t->end_time() + 0.013, nullptr);  // noticed a little after the end
  const auto s = g.sample(t->end_time() + 0.013, nullptr).setpoint;
  // From (0.5, 1 m/s) at the end time, 13 ms of 2 m/s^2 braking later:
  EXPECT_NEAR(s->position.x(), 0.5 + 0.013 - 0.5 * 2.0 * 0.013 * 0.013, 1e-6);
  EXPECT_NEAR(s->velocity.x(), 1.0 - 2.0 * 0.013, 1e-6);
}

TEST(SetpointGenerator, BrakeFromOdometryWhenNothingIsCommanded) {
  SetpointGenerator g(travel_config());
  g.track_vehicle();
  VehicleOdometry o;
  o.position_enu = {3, 4, 2};
  o.velocity_enu = {0, -1, 0};
  g.brake(kT0, &o);
  EXPECT_EQ(g.rule(), RuleKind::Brake);
  EXPECT_NEAR(g.sample(kT0 + 5, &o).setpoint->position.y(), 3.75, 1e-9);
  SetpointGenerator blind(travel_config());
  blind.brake(kT0, nullptr);  // no commanded state and no odometry: no setpoint at all
  EXPECT_EQ(blind.rule(), RuleKind::None);
}

TEST(SetpointGenerator, TrackVehicleFollowsOdometryAndItsHeading) {
  SetpointGenerator g(travel_config());
  g.track_vehicle();
  VehicleOdometry o;
  o.position_enu = {1, 2, 3};
  o.q_enu_flu = Eigen::Quaterniond(Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitZ()));
  const auto s = g.sample(kT0, &o).setpoint;
  ASSERT_TRUE(s);
  EXPECT_EQ(s->position, o.position_enu);
  EXPECT_EQ(s->velocity, Eigen::Vector3d::Zero());
  EXPECT_NEAR(s->yaw_rad, 0.7, 1e-12);
}

TEST(SetpointGenerator, YawTurnsTowardTravelAtTheRateLimit) {
  SetpointGenerator g(travel_config());  // 1 rad/s
  VehicleOdometry o;
  o.position_enu = {0, 0, 1.5};         // heading 0 (east)
  g.hold(o.position_enu);
  g.set_following(true);
  trajectory::Trajectory north = line(1, kT0, 0.0, 1.0);
  for (auto& q : north.control_points) q = Eigen::Vector3d(0.0, q.x(), 1.5);  // along +y: yaw pi/2
  g.offer(checked(north, kT0));
  g.sample(kT0, &o);
  for (int i = 1; i <= 100; ++i) {
    const auto s = g.sample(kT0 + 0.02 * i, &o).setpoint;
    ASSERT_TRUE(s);
    // dt between stamps near 1.7e9 s carries ~2e-7 s of rounding, so the steps do too.
    EXPECT_NEAR(s->yaw_rad, std::min(M_PI_2, 0.02 * i), 1e-5) << i;
    if (0.02 * i < M_PI_2 - 0.02) {
      EXPECT_NEAR(s->yaw_rate_radps, 1.0, 1e-12);
    }
  }
}

TEST(SetpointGenerator, FixedYaw) {
  GeneratorConfig c;
  c.yaw.mode = YawMode::Fixed;
  c.yaw.fixed_yaw_rad = -1.0;
  c.yaw.max_rate_radps = 10.0;
  SetpointGenerator g(c);
  g.hold({0, 0, 1});
  EXPECT_NEAR(g.sample(kT0, nullptr).setpoint->yaw_rad, -1.0, 1e-12);
}

TEST(SetpointGenerator, TrajectoryYawSpline) {
  GeneratorConfig c;
  c.yaw.mode = YawMode::Trajectory;
  c.yaw.max_rate_radps = 10.0;
  c.max_velocity_jump_mps = 2.0;
  SetpointGenerator g(c);
  g.hold({0, 0, 1.5});
  g.set_following(true);
  trajectory::Trajectory t = line(1, kT0, 0.0, 1.0);  // travels along +x (yaw 0) ...
  t.yaw_control_points.assign(t.control_points.size(), 0.4);  // ... but its yaw spline says 0.4
  g.offer(checked(t, kT0));
  for (int i = 0; i < 5; ++i) g.sample(kT0 + 0.02 * i, nullptr);  // 0.2 rad per tick: there after 2
  EXPECT_NEAR(g.sample(kT0 + 0.1, nullptr).setpoint->yaw_rad, 0.4, 1e-9);
}

TEST(SetpointGenerator, TakeoffRule) {
  SetpointGenerator g(travel_config());
  g.takeoff({1, 1, 0}, 1.5, kT0, 0.5);
  auto s = g.sample(kT0 + 1.0, nullptr).setpoint;
  EXPECT_EQ(s->source, SetpointSource::Takeoff);
  EXPECT_NEAR(s->position.z(), 0.5, 1e-6);
  EXPECT_NEAR(s->velocity.z(), 0.5, 1e-12);
  s = g.sample(kT0 + 4.0, nullptr).setpoint;
  EXPECT_NEAR(s->position.z(), 1.5, 1e-12);
}

}  // namespace
}  // namespace kestrel::fc
