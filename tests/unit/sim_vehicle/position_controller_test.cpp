// The PX4-like position controller: its thrust mapping against hand-worked values, its limits,
// absent (NaN) setpoint fields, and its closed-loop step and tracking responses on the model.
#include "kestrel/sim/position_controller.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "closed_loop.hpp"

namespace kestrel::sim {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;
constexpr double kDt = 0.002;  // 500 Hz

ControllerInput at_rest(const Eigen::Vector3d& p) {
  ControllerInput in;
  in.position_m = p;
  return in;
}

double tilt_of(const Eigen::Vector3d& thrust) { return std::acos(thrust.normalized().z()); }

TEST(PositionController, HoldingPositionAtRestAsksForHoverThrustStraightUp) {
  PositionController c{PositionControllerParams{}};
  ControllerOutput out;
  ASSERT_TRUE(c.update(at_rest({1, 2, 3}), test::hold_at({1, 2, 3}, 0.4), kDt, out));
  EXPECT_NEAR((out.thrust_world - Eigen::Vector3d(0, 0, 1.0 / 2.2)).norm(), 0.0, 1e-15);
  EXPECT_DOUBLE_EQ(out.yaw_rad, 0.4);
}

TEST(PositionController, HorizontalAccelerationTiltsByItsAngleAndKeepsVerticalThrust) {
  // a_x = g·tan 20° asks for a 20° tilt; the vertical thrust stays the hover thrust, so the
  // collective is hover / cos 20° = 0.48372.
  PositionController c{PositionControllerParams{}};
  TrajectorySetpoint sp;
  sp.acceleration_mps2 = Eigen::Vector3d(kGravity_mps2 * std::tan(20 * kDeg), 0.0, kAbsent);
  sp.velocity_mps.z() = 0.0;
  ControllerOutput out;
  ASSERT_TRUE(c.update(at_rest({0, 0, 5}), sp, kDt, out));
  EXPECT_NEAR(tilt_of(out.thrust_world), 20 * kDeg, 1e-12);
  EXPECT_NEAR(out.thrust_world.norm(), (1.0 / 2.2) / std::cos(20 * kDeg), 1e-12);
  EXPECT_NEAR(out.thrust_world.norm(), 0.48372, 1e-5);
  EXPECT_NEAR(out.thrust_world.z(), 1.0 / 2.2, 1e-12);
}

TEST(PositionController, AccelerationLimitThenTiltLimit) {
  PositionControllerParams p;
  TrajectorySetpoint sp;
  sp.acceleration_mps2 = Eigen::Vector3d(0.0, 20.0, kAbsent);
  sp.velocity_mps.z() = 0.0;
  ControllerOutput out;
  // 20 m/s² is cut to max_accel_xy = 5 m/s²: tilt atan(5 / g) = 27.0°.
  PositionController limited(p);
  ASSERT_TRUE(limited.update(at_rest({0, 0, 5}), sp, kDt, out));
  EXPECT_NEAR(tilt_of(out.thrust_world), std::atan(5.0 / kGravity_mps2), 1e-12);
  EXPECT_NEAR(out.acceleration_setpoint_mps2.y(), 5.0, 1e-12);
  // With the acceleration limit lifted, the tilt limit (40°) binds; vertical thrust unchanged.
  p.max_accel_xy_mps2 = 50.0;
  PositionController tilted(p);
  ASSERT_TRUE(tilted.update(at_rest({0, 0, 5}), sp, kDt, out));
  EXPECT_NEAR(tilt_of(out.thrust_world), 40 * kDeg, 1e-9);
  EXPECT_NEAR(out.thrust_world.z(), 1.0 / 2.2, 1e-12);
  EXPECT_NEAR(out.thrust_world.x(), 0.0, 1e-15);
  EXPECT_GT(out.thrust_world.y(), 0.0);
}

TEST(PositionController, ThrustSaturatesAtThrustMaxKeepingTheHorizontalMargin) {
  PositionControllerParams p;
  p.max_accel_up_mps2 = 50.0;
  p.max_accel_xy_mps2 = 50.0;
  PositionController c(p);
  TrajectorySetpoint sp;
  sp.acceleration_mps2 = Eigen::Vector3d(0.0, 0.0, 40.0);  // needs 2.3× hover: beyond 1.0
  sp.velocity_mps.head<2>().setZero();
  ControllerOutput out;
  ASSERT_TRUE(c.update(at_rest({0, 0, 5}), sp, kDt, out));
  EXPECT_NEAR(out.thrust_world.norm(), 1.0, 1e-12);
  EXPECT_NEAR(out.thrust_world.z(), 1.0, 1e-12);
  // Vertical and horizontal demand together: vertical gets sqrt(1 − 0.3²), horizontal keeps 0.3.
  sp.acceleration_mps2 = Eigen::Vector3d(30.0, 0.0, 40.0);
  sp.velocity_mps.head<2>().setConstant(kAbsent);
  PositionController c2(p);
  ASSERT_TRUE(c2.update(at_rest({0, 0, 5}), sp, kDt, out));
  EXPECT_NEAR(out.thrust_world.z(), std::sqrt(1.0 - 0.09), 1e-12);
  EXPECT_NEAR(out.thrust_world.x(), 0.3, 1e-12);
  EXPECT_NEAR(out.thrust_world.norm(), 1.0, 1e-12);
}

TEST(PositionController, SpeedLimitKeepsThePositionCorrectionFirst) {
  PositionControllerParams p;
  p.max_speed_xy_mps = 3.0;
  PositionController c(p);
  // 2.105 m of error in x gives a 2.0 m/s correction (P = 0.95); a 20 m/s feed-forward in y is
  // shortened to fit: (2, sqrt(3² − 2²)) = (2, 2.236).
  TrajectorySetpoint sp = test::hold_at({2.0 / 0.95, 0, 5});
  sp.velocity_mps = Eigen::Vector3d(0.0, 20.0, 0.0);
  ControllerOutput out;
  ASSERT_TRUE(c.update(at_rest({0, 0, 5}), sp, kDt, out));
  EXPECT_NEAR(out.velocity_setpoint_mps.x(), 2.0, 1e-12);
  EXPECT_NEAR(out.velocity_setpoint_mps.y(), std::sqrt(5.0), 1e-12);
  // A correction alone beyond the limit is cut to it.
  PositionController c2(p);
  ASSERT_TRUE(c2.update(at_rest({0, 0, 5}), test::hold_at({30, 40, 5}), kDt, out));
  EXPECT_NEAR(out.velocity_setpoint_mps.head<2>().norm(), 3.0, 1e-12);
  EXPECT_NEAR(out.velocity_setpoint_mps.x() / out.velocity_setpoint_mps.y(), 0.75, 1e-12);
  // Vertical: up 3 m/s, down 1.5 m/s.
  ASSERT_TRUE(c2.update(at_rest({0, 0, 5}), test::hold_at({0, 0, 50}), kDt, out));
  EXPECT_NEAR(out.velocity_setpoint_mps.z(), 3.0, 1e-12);
  ASSERT_TRUE(c2.update(at_rest({0, 0, 50}), test::hold_at({0, 0, 5}), kDt, out));
  EXPECT_NEAR(out.velocity_setpoint_mps.z(), -1.5, 1e-12);
}

TEST(PositionController, RefusesSetpointsPx4WouldRefuse) {
  PositionController c{PositionControllerParams{}};
  ControllerOutput out;
  out.yaw_rad = 123.0;
  TrajectorySetpoint no_z;
  no_z.position_m = Eigen::Vector3d(1, 2, kAbsent);  // z has nothing
  EXPECT_FALSE(c.update(at_rest({0, 0, 1}), no_z, kDt, out));
  TrajectorySetpoint unpaired;
  unpaired.position_m = Eigen::Vector3d(1, kAbsent, 1);
  unpaired.velocity_mps = Eigen::Vector3d(kAbsent, 1, kAbsent);  // y by velocity, x by position
  EXPECT_FALSE(c.update(at_rest({0, 0, 1}), unpaired, kDt, out));
  TrajectorySetpoint infinite = test::hold_at({1, 2, 3});
  infinite.velocity_mps.x() = INFINITY;
  EXPECT_FALSE(c.update(at_rest({0, 0, 1}), infinite, kDt, out));
  EXPECT_EQ(out.yaw_rad, 123.0);  // untouched
}

TEST(PositionController, YawRateAloneIsIntegratedAndAbsentYawIsHeld) {
  PositionController c{PositionControllerParams{}};
  ControllerInput in = at_rest({0, 0, 5});
  in.yaw_rad = 0.2;
  TrajectorySetpoint sp = test::hold_at({0, 0, 5}, kAbsent);
  ControllerOutput out;
  ASSERT_TRUE(c.update(in, sp, 0.01, out));
  EXPECT_DOUBLE_EQ(out.yaw_rad, 0.2);  // held where it was
  sp.yaw_rate_radps = 1.0;
  for (int i = 0; i < 100; ++i) ASSERT_TRUE(c.update(in, sp, 0.01, out));
  EXPECT_NEAR(out.yaw_rad, 1.2, 1e-12);
  EXPECT_DOUBLE_EQ(out.yaw_rate_radps, 1.0);
}

// ---------------------------------------------------------------------------------------------
// Closed loop on the quadrotor model.

struct StepCase {
  int axis;           // 0: x (horizontal), 2: z (vertical)
  double step_m;
  double max_overshoot;   // fraction of the step
  double max_settling_s;  // into ±2 % of the step, and staying there
};

class StepResponse : public ::testing::TestWithParam<StepCase> {};

// Bounds: PX4's default gains give the loop a natural frequency of about 1.3 rad/s with
// ζ ≈ 0.7 (velocity P 1.8, position P 0.95), i.e. ~5 % overshoot on a pure double integrator;
// the velocity integrator and the 0.08 s attitude lag add a few percent (measured 10.1 % for
// 1 m, 8.2 % for 5 m, 4.4 % for 10 m, where the speed limit flattens the approach). Vertical
// gains are stiffer (velocity P 4): no overshoot. Settling measured 4.5 / 4.9 / 6.2 s.
TEST_P(StepResponse, WithinBoundsAndNeverBeyondALimit) {
  const StepCase k = GetParam();
  QuadrotorParams q;
  PositionControllerParams p;
  p.max_speed_xy_mps = 3.0;  // the 10 m step cruises at the limit
  test::ClosedLoop loop(q, p, Eigen::Vector3d(0, 0, 10));
  for (int i = 0; i < 5000; ++i) loop.step(test::hold_at({0, 0, 10}), kDt);  // settle in hover
  Eigen::Vector3d target(0, 0, 10);
  target[k.axis] += k.step_m;
  const double max_tilt = loop.controller.params().max_tilt_rad;
  double peak = -1e9, settled_at = 0.0, max_cross = 0.0;
  for (int i = 0; i < 10000; ++i) {  // 20 s
    const ControllerOutput out = loop.step(test::hold_at(target), kDt);
    const QuadrotorState& s = loop.state();
    const double t = (i + 1) * kDt;
    // Limits at every step: commanded and actual tilt, thrust, and the speed setpoint exactly;
    // the actual speed may pass the limited setpoint by the velocity loop's own overshoot.
    ASSERT_LE(tilt_of(out.thrust_world), max_tilt + 1e-12) << "t=" << t;
    ASSERT_LE(s.tilt_rad(), max_tilt + 1e-12) << "t=" << t;
    ASSERT_LE(out.thrust_world.norm(), p.thrust_max + 1e-12) << "t=" << t;
    ASSERT_GE(out.thrust_world.norm(), p.thrust_min - 1e-12) << "t=" << t;
    ASSERT_LE(s.thrust, p.thrust_max + 1e-12) << "t=" << t;
    ASSERT_LE(out.velocity_setpoint_mps.head<2>().norm(), p.max_speed_xy_mps + 1e-12) << "t=" << t;
    ASSERT_LE(out.velocity_setpoint_mps.z(), p.max_speed_up_mps + 1e-12) << "t=" << t;
    ASSERT_GE(out.velocity_setpoint_mps.z(), -p.max_speed_down_mps - 1e-12) << "t=" << t;
    ASSERT_LE(s.velocity_mps.head<2>().norm(), 1.03 * p.max_speed_xy_mps) << "t=" << t;
    ASSERT_LE(s.velocity_mps.z(), 1.03 * p.max_speed_up_mps) << "t=" << t;
    ASSERT_GE(s.velocity_mps.z(), -1.03 * p.max_speed_down_mps) << "t=" << t;
    ASSERT_LE(out.acceleration_setpoint_mps2.head<2>().norm(), p.max_accel_xy_mps2 + 1e-12) << "t=" << t;
    peak = std::max(peak, s.position_m[k.axis]);
    if (std::abs(s.position_m[k.axis] - target[k.axis]) > 0.02 * k.step_m) settled_at = t;
    Eigen::Vector3d cross = s.position_m - target;
    cross[k.axis] = 0.0;
    max_cross = std::max(max_cross, cross.norm());
  }
  const double overshoot = (peak - target[k.axis]) / k.step_m;
  RecordProperty("overshoot_percent", std::to_string(100.0 * overshoot));
  RecordProperty("settling_s", std::to_string(settled_at));
  EXPECT_LE(overshoot, k.max_overshoot);
  EXPECT_LE(settled_at, k.max_settling_s);
  EXPECT_LE(max_cross, 0.02 * std::max(1.0, k.step_m));  // the other axes barely move
  EXPECT_NEAR(loop.state().position_m[k.axis], target[k.axis], 0.005);
  EXPECT_TRUE(loop.ok);
}

INSTANTIATE_TEST_SUITE_P(Steps, StepResponse,
                         ::testing::Values(StepCase{0, 1.0, 0.13, 5.5}, StepCase{0, 5.0, 0.11, 6.0},
                                           StepCase{0, 10.0, 0.07, 7.5}, StepCase{2, 1.0, 0.01, 4.5},
                                           StepCase{2, 5.0, 0.01, 6.0}));

TEST(PositionController, TiltLimitBindsInClosedLoopWithoutOvershootingIt) {
  // An acceleration demand beyond what 40° can give: the actual tilt rises to exactly 40° and
  // stays; level flight (vertical held by velocity 0) at m·a_x = m·g·tan 40° − drag.
  QuadrotorParams q;
  PositionControllerParams p;
  p.max_accel_xy_mps2 = 50.0;
  test::ClosedLoop loop(q, p, Eigen::Vector3d(0, 0, 50));
  for (int i = 0; i < 5000; ++i) loop.step(test::hold_at({0, 0, 50}), kDt);
  TrajectorySetpoint sp;
  sp.acceleration_mps2 = Eigen::Vector3d(30.0, 0.0, kAbsent);
  sp.velocity_mps.z() = 0.0;
  for (int i = 0; i < 500; ++i) {  // 1 s: 12 attitude time constants
    loop.step(sp, kDt);
    ASSERT_LE(loop.state().tilt_rad(), 40 * kDeg + 1e-12);
  }
  const QuadrotorState& s = loop.state();
  EXPECT_NEAR(s.tilt_rad(), 40 * kDeg, 1e-5);  // 40°·e^(−12.5) still to go
  const double v = s.velocity_mps.norm();
  const double drag_n = (q.drag_linear_n_per_mps + q.drag_quadratic_n_per_mps2 * v) * v;
  EXPECT_NEAR(s.acceleration_mps2.x(), kGravity_mps2 * std::tan(40 * kDeg) - drag_n / q.mass_kg, 0.05);
  EXPECT_NEAR(s.velocity_mps.z(), 0.0, 0.05);
}

TEST(PositionController, VelocityOnlySetpointFliesThatVelocity) {
  test::ClosedLoop loop(QuadrotorParams{}, PositionControllerParams{}, Eigen::Vector3d(0, 0, 5));
  for (int i = 0; i < 2500; ++i) loop.step(test::hold_at({0, 0, 5}), kDt);
  TrajectorySetpoint sp;
  sp.velocity_mps = Eigen::Vector3d(1.0, -0.5, 0.3);
  // The drag (0.18 m/s²) leaves 0.1 m/s of error to the P term; the integrator removes it
  // with the PI loop's slow pole Ki/Kv = 0.22 /s: after 30 s, 0.1·e^(−6.7) ≈ 1e-4 m/s.
  for (int i = 0; i < 15000; ++i) loop.step(sp, kDt);
  EXPECT_NEAR((loop.state().velocity_mps - sp.velocity_mps).norm(), 0.0, 0.001);
  EXPECT_TRUE(loop.ok);
}

// Tracking a 2 m radius circle at 1.5 m/s (centripetal 1.125 m/s²), position error RMS over
// the second and later laps.
double circle_rms_m(bool feed_forward, bool drag) {
  QuadrotorParams q;
  if (!drag) q.drag_linear_n_per_mps = q.drag_quadratic_n_per_mps2 = 0.0;
  const double radius = 2.0, speed = 1.5, w = speed / radius;
  test::ClosedLoop loop(q, PositionControllerParams{}, Eigen::Vector3d(radius, 0, 2));
  for (int i = 0; i < 5000; ++i) loop.step(test::hold_at({radius, 0, 2}), kDt);
  const auto reference = [&](double t) {
    TrajectorySetpoint sp = test::hold_at({radius * std::cos(w * t), radius * std::sin(w * t), 2.0});
    if (feed_forward) {
      sp.velocity_mps = Eigen::Vector3d(-speed * std::sin(w * t), speed * std::cos(w * t), 0.0);
      sp.acceleration_mps2 = Eigen::Vector3d(-speed * w * std::cos(w * t), -speed * w * std::sin(w * t), 0.0);
    }
    return sp;
  };
  double sum_sq = 0.0;
  int n = 0;
  const int lap = static_cast<int>(2.0 * kPi / w / kDt);
  for (int i = 0; i < 4 * lap; ++i) {
    loop.step(reference(i * kDt), kDt);
    if (i < lap) continue;
    sum_sq += (loop.state().position_m - reference((i + 1) * kDt).position_m).squaredNorm();
    ++n;
  }
  EXPECT_TRUE(loop.ok);
  return std::sqrt(sum_sq / n);
}

TEST(PositionController, FeedForwardTracksACircle) {
  // Bounds from the linear error model (double integrator, P–PID loop, lags ignored):
  //   e = s·d / ((1 + Kd)s³ + (Kv + Kd·Kp)s² + (Kv·Kp + Ki)s + Ki·Kp) at s = jω, ω = 0.75 rad/s,
  // gives |e| = 0.138 m for the drag at 1.5 m/s (0.24 m/s², rotating with the vehicle); without
  // drag only the 0.11 s of attitude and motor lag remain (measured 0.043 m). Measured with drag
  // 0.103 m. Position feedback alone lags by ~1.7 m.
  const double with_ff = circle_rms_m(true, true);
  const double without_ff = circle_rms_m(false, true);
  const double no_drag = circle_rms_m(true, false);
  RecordProperty("rms_ff_m", std::to_string(with_ff));
  RecordProperty("rms_position_only_m", std::to_string(without_ff));
  RecordProperty("rms_ff_no_drag_m", std::to_string(no_drag));
  EXPECT_LT(with_ff, 0.15);
  EXPECT_LT(no_drag, 0.06);
  EXPECT_GT(without_ff, 10.0 * with_ff);
}

TEST(PositionController, BadParamsNameTheField) {
  PositionControllerParams p;
  p.thrust_min = 0.5;  // above hover thrust 0.4545
  try {
    PositionController c(p);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("hover_thrust"), std::string::npos) << e.what();
  }
  p = PositionControllerParams{};
  p.max_tilt_rad = 85 * kDeg;
  EXPECT_THROW(PositionController{p}, std::invalid_argument);
}

}  // namespace
}  // namespace kestrel::sim
