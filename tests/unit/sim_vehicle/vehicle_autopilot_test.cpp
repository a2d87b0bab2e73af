// The flight logic in ENU, without MAVLink: arming checks, takeoff, hold, land and auto-disarm,
// OFFBOARD availability and its loss failsafe, the battery.
#include "kestrel/sim/vehicle_autopilot.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace kestrel::sim {
namespace {

constexpr double kDt = 0.002;

// Steps the autopilot for `seconds`; `each` runs before every step.
void run(VehicleAutopilot& ap, double seconds, const std::function<void()>& each = {}) {
  const int steps = static_cast<int>(std::lround(seconds / kDt));
  for (int i = 0; i < steps; ++i) {
    if (each) each();
    ap.step(kDt);
  }
}

TrajectorySetpoint position_setpoint(const Eigen::Vector3d& p) {
  TrajectorySetpoint sp;
  sp.position_m = p;
  sp.yaw_rad = 0.0;
  return sp;
}

// Streams `sp` at rate_hz while running.
std::function<void()> stream(VehicleAutopilot& ap, const TrajectorySetpoint& sp, double rate_hz) {
  const std::uint64_t period_us = static_cast<std::uint64_t>(std::lround(1e6 / rate_hz));
  return [&ap, sp, period_us] {
    if (ap.time_us() % period_us == 0) ap.submit_offboard_setpoint(sp);
  };
}

// Armed and hovering at 2 m above (1, 2, 0), in AUTO.LOITER.
VehicleAutopilot hovering(const VehicleParams& params = {}) {
  VehicleAutopilot ap(params, Eigen::Vector3d(1, 2, 0), 0.0);
  EXPECT_EQ(ap.arm(false), CommandResult::kAccepted);
  EXPECT_EQ(ap.takeoff(2.0), CommandResult::kAccepted);
  run(ap, 6.0);
  EXPECT_EQ(ap.mode(), FlightMode::kAutoLoiter);
  return ap;
}

TEST(VehicleAutopilot, BootsDisarmedLandedInHold) {
  VehicleAutopilot ap(VehicleParams{}, Eigen::Vector3d(3, 4, 0), 0.5);
  EXPECT_FALSE(ap.armed());
  EXPECT_TRUE(ap.landed());
  EXPECT_EQ(ap.mode(), FlightMode::kAutoLoiter);
  EXPECT_EQ(ap.landed_state(), LandedState::kOnGround);
  run(ap, 1.0);
  EXPECT_EQ(ap.quadrotor().state().position_m, Eigen::Vector3d(3, 4, 0));
  EXPECT_EQ(ap.time_us(), 1000000u);
}

TEST(VehicleAutopilot, TakeoffClimbsAtTakeoffSpeedThenHoldsAtTheTarget) {
  VehicleAutopilot ap(VehicleParams{}, Eigen::Vector3d(1, 2, 0), 0.0);
  ASSERT_EQ(ap.arm(false), CommandResult::kAccepted);
  ASSERT_EQ(ap.takeoff(1.5), CommandResult::kAccepted);
  EXPECT_EQ(ap.mode(), FlightMode::kAutoTakeoff);
  double max_climb = 0.0;
  bool saw_takeoff_state = false;
  run(ap, 4.0, [&] {
    max_climb = std::max(max_climb, ap.quadrotor().state().velocity_mps.z());
    saw_takeoff_state = saw_takeoff_state || ap.landed_state() == LandedState::kTakeoff;
  });
  EXPECT_TRUE(saw_takeoff_state);
  EXPECT_LE(max_climb, 1.03 * 1.5);  // MPC_TKO_SPEED, plus the velocity loop's overshoot
  EXPECT_EQ(ap.mode(), FlightMode::kAutoLoiter);
  EXPECT_EQ(ap.landed_state(), LandedState::kInAir);
  run(ap, 5.0);
  EXPECT_NEAR((ap.quadrotor().state().position_m - Eigen::Vector3d(1, 2, 1.5)).norm(), 0.0, 0.01);
  EXPECT_EQ(ap.disarm(false), CommandResult::kTemporarilyRejected);  // not landed
  EXPECT_TRUE(ap.armed());
}

TEST(VehicleAutopilot, TakeoffWhileDisarmedWaitsForArmingAsPx4Does) {
  VehicleAutopilot ap(VehicleParams{}, Eigen::Vector3d::Zero(), 0.0);
  ASSERT_EQ(ap.takeoff(std::nan("")), CommandResult::kAccepted);  // default 2.5 m
  run(ap, 2.0);
  EXPECT_EQ(ap.mode(), FlightMode::kAutoTakeoff);
  EXPECT_TRUE(ap.landed());
  ASSERT_EQ(ap.arm(false), CommandResult::kAccepted);
  run(ap, 6.0);
  EXPECT_EQ(ap.mode(), FlightMode::kAutoLoiter);
  EXPECT_NEAR(ap.quadrotor().state().position_m.z(), 2.5, 0.1);
}

TEST(VehicleAutopilot, TakeoffBelowTheMinimumIsRaisedToIt) {
  VehicleAutopilot ap(VehicleParams{}, Eigen::Vector3d::Zero(), 0.0);
  ASSERT_EQ(ap.arm(false), CommandResult::kAccepted);
  ASSERT_EQ(ap.takeoff(0.1), CommandResult::kAccepted);
  run(ap, 4.0);
  EXPECT_NEAR(ap.quadrotor().state().position_m.z(), 0.5, 0.1);
  EXPECT_EQ(ap.takeoff(INFINITY), CommandResult::kDenied);
}

TEST(VehicleAutopilot, LandDescendsAtLandSpeedThenDisarmsAfterTouchdown) {
  VehicleAutopilot ap = hovering();
  ASSERT_EQ(ap.land(), CommandResult::kAccepted);
  EXPECT_EQ(ap.landed_state(), LandedState::kLanding);
  // Descent at MPC_LAND_SPEED; the vertical velocity PI overshoots by ~7 % (−0.75 m/s at
  // 1.1 s), decaying with its slow pole Ki/Kp = 0.5 /s.
  run(ap, 1.5);
  EXPECT_NEAR(ap.quadrotor().state().velocity_mps.z(), -0.7, 0.06);
  EXPECT_NEAR(ap.quadrotor().state().velocity_mps.head<2>().norm(), 0.0, 0.01);
  double touchdown_s = -1.0, landed_s = -1.0, disarmed_s = -1.0;
  run(ap, 8.0, [&] {
    if (touchdown_s < 0 && ap.quadrotor().state().on_ground) touchdown_s = ap.time_s();
    if (landed_s < 0 && ap.landed()) landed_s = ap.time_s();
    if (disarmed_s < 0 && !ap.armed()) disarmed_s = ap.time_s();
  });
  ASSERT_GT(touchdown_s, 0.0);
  EXPECT_LE(ap.quadrotor().state().last_touchdown_speed_mps, 0.75);
  EXPECT_NEAR(landed_s - touchdown_s, 0.5, 0.01);   // land_detect_time_s
  EXPECT_NEAR(disarmed_s - landed_s, 2.0, 0.01);    // disarm_after_land_s
  EXPECT_FALSE(ap.armed());
  EXPECT_EQ(ap.mode(), FlightMode::kAutoLoiter);    // back to Hold after disarming, as PX4
  EXPECT_NEAR((ap.quadrotor().state().position_m - Eigen::Vector3d(1, 2, 0)).norm(), 0.0, 0.02);
  EXPECT_EQ(ap.counters().auto_disarms, 1u);
  run(ap, 0.5);
  EXPECT_NEAR(ap.quadrotor().state().thrust, 0.0, 1e-6);
}

TEST(VehicleAutopilot, ArmedButNeverAirborneDisarmsAfterThePreflightTimeout) {
  VehicleAutopilot ap(VehicleParams{}, Eigen::Vector3d::Zero(), 0.0);
  ASSERT_EQ(ap.arm(false), CommandResult::kAccepted);
  run(ap, 9.99);
  EXPECT_TRUE(ap.armed());
  run(ap, 0.02);
  EXPECT_FALSE(ap.armed());  // COM_DISARM_PRFLT = 10 s
}

TEST(VehicleAutopilot, OffboardNeedsAStreamFasterThan2Hz) {
  VehicleAutopilot ap(VehicleParams{}, Eigen::Vector3d::Zero(), 0.0);
  EXPECT_FALSE(ap.offboard_available());
  // Disarmed, PX4 accepts any mode; arming then checks the stream.
  ASSERT_EQ(ap.set_mode(FlightMode::kOffboard), CommandResult::kAccepted);
  EXPECT_EQ(ap.arm(false), CommandResult::kTemporarilyRejected);
  // A stream at 1.67 Hz (gaps of 0.6 s > 0.5 s) never makes OFFBOARD available.
  const TrajectorySetpoint sp = position_setpoint({0, 0, 1});
  run(ap, 5.0, stream(ap, sp, 1.0 / 0.6));
  EXPECT_FALSE(ap.offboard_available());
  EXPECT_EQ(ap.arm(false), CommandResult::kTemporarilyRejected);
  // At 2.5 Hz (gaps 0.4 s) it does, after offboard_min_setpoints = 5 of them.
  run(ap, 1.0, stream(ap, sp, 2.5));
  EXPECT_FALSE(ap.offboard_available());  // 3 within 0.4 s of each other so far
  run(ap, 1.2, stream(ap, sp, 2.5));
  EXPECT_TRUE(ap.offboard_available());
  EXPECT_EQ(ap.arm(false), CommandResult::kAccepted);
}

TEST(VehicleAutopilot, OffboardInFlightFollowsTheStreamAndHoldsWhenItStops) {
  VehicleAutopilot ap = hovering();
  const Eigen::Vector3d target(3.0, 1.0, 2.5);
  const TrajectorySetpoint sp = position_setpoint(target);
  EXPECT_EQ(ap.set_mode(FlightMode::kOffboard), CommandResult::kTemporarilyRejected);
  EXPECT_EQ(ap.mode(), FlightMode::kAutoLoiter);
  run(ap, 0.3, stream(ap, sp, 20.0));
  ASSERT_EQ(ap.set_mode(FlightMode::kOffboard), CommandResult::kAccepted);
  double last_setpoint_s = 0.0;
  const auto feed = stream(ap, sp, 20.0);
  run(ap, 8.0, [&] {
    if (ap.time_us() % 50000 == 0) last_setpoint_s = ap.time_s();
    feed();
  });
  EXPECT_NEAR((ap.quadrotor().state().position_m - target).norm(), 0.0, 0.02);
  // The stream stops: OFFBOARD lasts until the last setpoint is 0.5 s old, then Hold.
  double lost_after_s = -1.0;
  run(ap, 1.0, [&] {
    if (lost_after_s < 0 && ap.mode() != FlightMode::kOffboard) lost_after_s = ap.time_s() - last_setpoint_s;
  });
  EXPECT_GT(lost_after_s, 0.5);
  EXPECT_LE(lost_after_s, 0.5 + 2 * kDt);
  EXPECT_EQ(ap.mode(), FlightMode::kAutoLoiter);
  EXPECT_EQ(ap.counters().offboard_losses, 1u);
  run(ap, 5.0);
  EXPECT_NEAR((ap.quadrotor().state().position_m - target).norm(), 0.0, 0.02);
  // PX4 makes the fallback the mode: a stream that comes back does not resume OFFBOARD.
  run(ap, 1.0, stream(ap, position_setpoint({0, 0, 3}), 20.0));
  EXPECT_EQ(ap.mode(), FlightMode::kAutoLoiter);
  bool critical = false;
  for (const AutopilotEvent& e : ap.take_events()) {
    critical = critical || (e.severity == AutopilotEvent::Severity::kCritical &&
                            e.text.find("offboard signal lost") != std::string::npos);
  }
  EXPECT_TRUE(critical);
}

TEST(VehicleAutopilot, OffboardOnTheGroundIdlesUntilTheSetpointAsksToClimb) {
  // OFFBOARD on the ground with a setpoint 1 m to the east at ground level for 5 s: PX4 keeps
  // the motors at idle (no takeoff request), and no integrator winds up meanwhile (5 s · 0.4 ·
  // 0.95 m/s would be 1.9 m/s² stored). Raised to 1.5 m, it then flies a plain 1 m step.
  VehicleAutopilot ap(VehicleParams{}, Eigen::Vector3d::Zero(), 0.0);
  run(ap, 0.3, stream(ap, position_setpoint({1, 0, 0}), 20.0));
  ASSERT_EQ(ap.set_mode(FlightMode::kOffboard), CommandResult::kAccepted);
  ASSERT_EQ(ap.arm(false), CommandResult::kAccepted);
  run(ap, 5.0, stream(ap, position_setpoint({1, 0, 0}), 20.0));
  EXPECT_TRUE(ap.landed());
  EXPECT_TRUE(ap.armed());
  EXPECT_EQ(ap.quadrotor().state().position_m, Eigen::Vector3d::Zero());
  EXPECT_NEAR(ap.quadrotor().state().thrust, 0.0, 1e-9);
  double peak_x = 0.0;
  run(ap, 8.0, [&, feed = stream(ap, position_setpoint({1, 0, 1.5}), 20.0)] {
    feed();
    peak_x = std::max(peak_x, ap.quadrotor().state().position_m.x());
  });
  EXPECT_LT(peak_x, 1.13);  // the 1 m step's bound (position_controller_test)
  EXPECT_NEAR((ap.quadrotor().state().position_m - Eigen::Vector3d(1, 0, 1.5)).norm(), 0.0, 0.03);
}

TEST(VehicleAutopilot, InvalidSetpointsAreCountedAndAreNoKeepalive) {
  VehicleAutopilot ap(VehicleParams{}, Eigen::Vector3d::Zero(), 0.0);
  TrajectorySetpoint bad;
  bad.position_m = Eigen::Vector3d(1, 1, kAbsent);  // nothing for z
  run(ap, 1.0, stream(ap, bad, 20.0));
  EXPECT_EQ(ap.counters().setpoints_invalid, 20u);
  EXPECT_EQ(ap.counters().setpoints_accepted, 0u);
  EXPECT_FALSE(ap.offboard_available());
}

TEST(VehicleAutopilot, ForcedDisarmInTheAirStopsTheMotors) {
  VehicleAutopilot ap = hovering();
  ASSERT_EQ(ap.disarm(true), CommandResult::kAccepted);
  EXPECT_EQ(ap.arm(false), CommandResult::kTemporarilyRejected);  // falling: not landed
  run(ap, 2.0);
  EXPECT_TRUE(ap.quadrotor().state().on_ground);
  EXPECT_GT(ap.quadrotor().state().last_touchdown_speed_mps, 4.0);  // ~2 m free fall: 6.2 m/s
  EXPECT_FALSE(ap.armed());
}

TEST(VehicleAutopilot, BatteryDrainsWithTheHoverCurrent) {
  // Hovering 60 s draws idle + hover current = 14.8 A: 14.8 · 60 / 3600 / 2.2 = 11.2 % of 2200 mAh.
  VehicleAutopilot ap = hovering();
  const double before = ap.battery().remaining();
  run(ap, 60.0);
  EXPECT_NEAR(before - ap.battery().remaining(), 14.8 * 60.0 / 3600.0 / 2.2, 0.002);
  EXPECT_NEAR(ap.battery().current_a(), 14.8, 0.05);
  // Voltage: 4 cells at 3.5 + 0.7·remaining, minus 14.8 A · 0.02 Ω.
  EXPECT_NEAR(ap.battery().voltage_v(), 4 * (3.5 + 0.7 * ap.battery().remaining()) - 14.8 * 0.02, 0.01);
}

TEST(VehicleAutopilot, LowBatteryRefusesArmingUnlessForced) {
  VehicleParams p;
  p.battery.initial_remaining = 0.10;  // below low_remaining = 0.15
  VehicleAutopilot ap(p, Eigen::Vector3d::Zero(), 0.0);
  EXPECT_EQ(ap.arm(false), CommandResult::kTemporarilyRejected);
  EXPECT_EQ(ap.arm(true), CommandResult::kAccepted);
  ap.step(kDt);
  std::vector<std::string> texts;
  for (const AutopilotEvent& e : ap.take_events()) texts.push_back(e.text);
  EXPECT_NE(std::find(texts.begin(), texts.end(), "Low battery"), texts.end());
  EXPECT_EQ(std::find(texts.begin(), texts.end(), "Critical battery, land now"), texts.end());  // 10 % > 7 %
}

TEST(VehicleAutopilot, RejectsSlowSteps) {
  VehicleAutopilot ap(VehicleParams{}, Eigen::Vector3d::Zero(), 0.0);
  EXPECT_THROW(ap.step(0.01), std::invalid_argument);
}

}  // namespace
}  // namespace kestrel::sim
