// The quadrotor model against values worked out by hand: hover thrust, terminal velocities
// under linear + quadratic drag, first-order lags at their time constants, the yaw rate limit,
// ground contact.
#include "kestrel/sim/quadrotor.hpp"

#include <cmath>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "closed_loop.hpp"

namespace kestrel::sim {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;

// Speed at which k1·v + k2·v² balances a force F: the positive root of k2·v² + k1·v − F = 0.
double terminal_speed(double k1, double k2, double force_n) {
  return (-k1 + std::sqrt(k1 * k1 + 4.0 * k2 * force_n)) / (2.0 * k2);
}

TEST(Quadrotor, MaxAndHoverThrustFromMassAndThrustToWeight) {
  const QuadrotorParams p;  // 1.2 kg, T/W 2.2
  EXPECT_NEAR(p.max_thrust_n(), 2.2 * 1.2 * 9.80665, 1e-12);  // 25.889556 N
  EXPECT_NEAR(p.hover_thrust(), 1.0 / 2.2, 1e-15);
  EXPECT_NEAR(p.hover_thrust() * p.max_thrust_n(), 1.2 * 9.80665, 1e-12);
}

TEST(Quadrotor, HoverEquilibriumThrustIsWeight) {
  // Given the controller holding 2 m, when it has settled, then thrust = m·g along world up.
  const QuadrotorParams q;
  test::ClosedLoop loop(q, PositionControllerParams{}, Eigen::Vector3d(0, 0, 2));
  for (int i = 0; i < 10000; ++i) loop.step(test::hold_at({0, 0, 2}), 0.002);
  const QuadrotorState& s = loop.state();
  EXPECT_NEAR(s.thrust * q.max_thrust_n(), q.mass_kg * kGravity_mps2, 1e-4);
  EXPECT_NEAR(s.tilt_rad(), 0.0, 1e-9);
  EXPECT_NEAR(s.position_m.z(), 2.0, 1e-4);
  EXPECT_NEAR(s.velocity_mps.norm(), 0.0, 1e-5);
}

TEST(Quadrotor, TerminalVelocityFallingMatchesDragBalance) {
  // Motors off from 3 km: m·g = k1·v + k2·v², v = 17.463 m/s for the defaults.
  const QuadrotorParams p;
  Quadrotor quad(p, Eigen::Vector3d(0, 0, 3000), 0.0);
  for (int i = 0; i < 30000; ++i) quad.step(0.002);  // 60 s, > 30 time constants v/g
  const double expected = terminal_speed(p.drag_linear_n_per_mps, p.drag_quadratic_n_per_mps2, p.mass_kg * kGravity_mps2);
  EXPECT_NEAR(expected, 17.463, 1e-3);
  EXPECT_NEAR(-quad.state().velocity_mps.z(), expected, 1e-6);
  EXPECT_NEAR(quad.state().velocity_mps.head<2>().norm(), 0.0, 1e-12);
  EXPECT_NEAR(quad.state().acceleration_mps2.norm(), 0.0, 1e-6);
}

TEST(Quadrotor, TerminalVelocityLevelFlightAtFixedTilt) {
  // Thrust tilted 30° towards +x with its vertical part = m·g: level flight where
  // m·g·tan 30° = k1·v + k2·v², v = 12.755 m/s.
  const QuadrotorParams p;
  Quadrotor quad(p, Eigen::Vector3d(0, 0, 500), 0.0);
  QuadrotorCommand cmd;
  const double tilt = 30.0 * kDeg;
  cmd.thrust = p.mass_kg * kGravity_mps2 / std::cos(tilt) / p.max_thrust_n();
  cmd.thrust_direction_world = Eigen::Vector3d(std::sin(tilt), 0.0, std::cos(tilt));
  quad.set_command(cmd);
  for (int i = 0; i < 60000; ++i) quad.step(0.002);  // 120 s
  const double expected = terminal_speed(p.drag_linear_n_per_mps, p.drag_quadratic_n_per_mps2,
                                         p.mass_kg * kGravity_mps2 * std::tan(tilt));
  EXPECT_NEAR(expected, 12.755, 1e-3);
  EXPECT_NEAR(quad.state().velocity_mps.x(), expected, 1e-5);
  EXPECT_NEAR(quad.state().velocity_mps.y(), 0.0, 1e-9);
  EXPECT_NEAR(quad.state().velocity_mps.z(), 0.0, 1e-5);
  EXPECT_NEAR(quad.state().tilt_rad(), tilt, 1e-9);
}

class LagAtTau : public ::testing::TestWithParam<double> {};

TEST_P(LagAtTau, ThrustReaches63PercentAtItsTimeConstant) {
  const double dt = GetParam();
  const QuadrotorParams p;
  Quadrotor quad(p, Eigen::Vector3d(0, 0, 0), 0.0);
  QuadrotorCommand cmd;
  cmd.thrust = 0.3;  // below hover: stays on the ground while the motors spin up
  quad.set_command(cmd);
  const int steps = static_cast<int>(std::lround(p.thrust_time_constant_s / dt));
  for (int i = 0; i < steps; ++i) quad.step(dt);
  EXPECT_NEAR(quad.state().thrust, 0.3 * (1.0 - std::exp(-1.0)), 1e-12);  // 63.2 %
  EXPECT_TRUE(quad.state().on_ground);
}

TEST_P(LagAtTau, TiltReaches63PercentAtItsTimeConstant) {
  const double dt = GetParam();
  const QuadrotorParams p;
  Quadrotor quad(p, Eigen::Vector3d(0, 0, 100), 0.0);
  QuadrotorCommand cmd;
  cmd.thrust = 0.0;
  cmd.thrust_direction_world = Eigen::Vector3d(std::sin(20 * kDeg), 0.0, std::cos(20 * kDeg));
  quad.set_command(cmd);
  const int steps = static_cast<int>(std::lround(p.attitude_time_constant_s / dt));
  for (int i = 0; i < steps; ++i) quad.step(dt);
  EXPECT_NEAR(quad.state().tilt_rad(), 20 * kDeg * (1.0 - std::exp(-1.0)), 1e-9);
  // Tilting the thrust towards +x is a nose-down pitch: a positive rotation about body y (FLU).
  EXPECT_GT(quad.state().angular_velocity_body_radps.y(), 0.0);
  EXPECT_NEAR(quad.state().angular_velocity_body_radps.x(), 0.0, 1e-9);
}

TEST_P(LagAtTau, YawReaches63PercentAtItsTimeConstant) {
  const double dt = GetParam();
  const QuadrotorParams p;
  Quadrotor quad(p, Eigen::Vector3d(0, 0, 100), 0.0);
  QuadrotorCommand cmd;
  cmd.yaw_rad = 0.5;  // initial rate 0.5 / 0.15 = 3.3 rad/s, under the 200 °/s limit
  quad.set_command(cmd);
  const int steps = static_cast<int>(std::lround(p.yaw_time_constant_s / dt));
  for (int i = 0; i < steps; ++i) quad.step(dt);
  EXPECT_NEAR(quad.state().yaw_rad, 0.5 * (1.0 - std::exp(-1.0)), 1e-9);
  EXPECT_GT(quad.state().angular_velocity_body_radps.z(), 0.0);  // counter-clockwise from above
}

INSTANTIATE_TEST_SUITE_P(StepSizes, LagAtTau, ::testing::Values(0.001, 0.002, 0.005));

TEST(Quadrotor, YawRateNeverExceedsItsLimit) {
  const QuadrotorParams p;
  Quadrotor quad(p, Eigen::Vector3d(0, 0, 100), 0.0);
  QuadrotorCommand cmd;
  cmd.yaw_rad = 3.0;  // a first-order lag would start at 20 rad/s
  quad.set_command(cmd);
  double max_rate = 0.0;
  for (int i = 0; i < 2000; ++i) {  // 4 s: 0.86 s at the limit, then the lag's tail
    quad.step(0.002);
    max_rate = std::max(max_rate, std::abs(quad.state().angular_velocity_body_radps.z()));
  }
  EXPECT_NEAR(max_rate, p.max_yaw_rate_dps * kDeg, 1e-6);
  EXPECT_NEAR(quad.state().yaw_rad, 3.0, 1e-6);
}

TEST(Quadrotor, GroundIsAFloor) {
  // Dropped from 1 m with the motors off: never below z = 0, touches down at most at
  // sqrt(2 g h) = 4.43 m/s (drag makes it a little less), then rests.
  const QuadrotorParams p;
  Quadrotor quad(p, Eigen::Vector3d(0.5, -0.5, 1.0), 0.3);
  for (int i = 0; i < 2000; ++i) {
    quad.step(0.002);
    ASSERT_GE(quad.state().position_m.z(), 0.0);
  }
  const double free_fall = std::sqrt(2.0 * kGravity_mps2 * 1.0);
  EXPECT_LE(quad.state().last_touchdown_speed_mps, free_fall);
  EXPECT_GT(quad.state().last_touchdown_speed_mps, 0.95 * free_fall);
  EXPECT_TRUE(quad.state().on_ground);
  EXPECT_EQ(quad.state().position_m, Eigen::Vector3d(0.5, -0.5, 0.0));
  EXPECT_EQ(quad.state().velocity_mps, Eigen::Vector3d::Zero());
  EXPECT_NEAR(quad.state().yaw_rad, 0.3, 1e-12);
}

TEST(Quadrotor, RestsOnTheGroundUntilThrustExceedsWeight) {
  const QuadrotorParams p;
  Quadrotor quad(p, Eigen::Vector3d::Zero(), 0.0);
  QuadrotorCommand cmd;
  cmd.thrust = 0.99 * p.hover_thrust();
  cmd.thrust_direction_world = Eigen::Vector3d(1, 0, 1).normalized();  // tilt ignored on the legs
  quad.set_command(cmd);
  for (int i = 0; i < 1000; ++i) quad.step(0.002);
  EXPECT_TRUE(quad.state().on_ground);
  EXPECT_EQ(quad.state().position_m, Eigen::Vector3d::Zero());
  EXPECT_NEAR(quad.state().tilt_rad(), 0.0, 1e-12);
  cmd.thrust = 1.1 * p.hover_thrust();
  cmd.thrust_direction_world = Eigen::Vector3d::UnitZ();
  quad.set_command(cmd);
  for (int i = 0; i < 1000; ++i) quad.step(0.002);
  EXPECT_FALSE(quad.state().on_ground);
  EXPECT_GT(quad.state().position_m.z(), 0.1);
}

TEST(Quadrotor, AttitudeKeepsThrustDirectionAndYaw) {
  // attitude_from_thrust_direction: body z is the thrust direction, ZYX yaw is the yaw asked.
  const Eigen::Vector3d body_z = Eigen::Vector3d(0.3, -0.2, 1.0).normalized();
  const Eigen::Quaterniond q = attitude_from_thrust_direction(body_z, 1.2);
  EXPECT_NEAR((q * Eigen::Vector3d::UnitZ() - body_z).norm(), 0.0, 1e-12);
  const Eigen::Vector3d x = q * Eigen::Vector3d::UnitX();
  EXPECT_NEAR(std::atan2(x.y(), x.x()), 1.2, 1e-12);
}

TEST(Quadrotor, RejectsBadStepsAndParams) {
  Quadrotor quad(QuadrotorParams{}, Eigen::Vector3d::Zero(), 0.0);
  EXPECT_THROW(quad.step(0.0), std::invalid_argument);
  EXPECT_THROW(quad.step(0.0051), std::invalid_argument);  // slower than 200 Hz
  EXPECT_THROW(quad.step(std::nan("")), std::invalid_argument);
  QuadrotorParams bad;
  bad.thrust_to_weight = 0.9;  // cannot hover
  try {
    Quadrotor q(bad, Eigen::Vector3d::Zero(), 0.0);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("thrust_to_weight"));
  }
  EXPECT_THROW(Quadrotor(QuadrotorParams{}, Eigen::Vector3d(0, 0, -1), 0.0), std::invalid_argument);
}

TEST(Quadrotor, NonFiniteCommandTurnsMotorsOffInsteadOfPoisoningTheState) {
  Quadrotor quad(QuadrotorParams{}, Eigen::Vector3d(0, 0, 10), 0.0);
  QuadrotorCommand cmd;
  cmd.thrust = std::nan("");
  cmd.thrust_direction_world = Eigen::Vector3d::Constant(std::nan(""));
  quad.set_command(cmd);
  for (int i = 0; i < 100; ++i) quad.step(0.002);
  EXPECT_TRUE(quad.state().position_m.allFinite());
  EXPECT_TRUE(quad.state().q_world_body.coeffs().allFinite());
  EXPECT_EQ(quad.state().thrust, 0.0);
}

}  // namespace
}  // namespace kestrel::sim
