// The flight-controller endpoint driven through the kestrel_mavlink codec as a client drives
// PX4 SITL: the flight arm -> takeoff -> OFFBOARD refused -> stream -> OFFBOARD -> converge ->
// stream lost -> Hold -> land -> disarmed, with garbage bytes interleaved; type_mask
// semantics; refusals; telemetry contents and rates; TIMESYNC; message intervals.
#include "kestrel/sim/fc_endpoint.hpp"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "kestrel/mavlink/autopilot_modes.hpp"
#include "kestrel/mavlink/udp_link.hpp"
#include "mavlink_client.hpp"

namespace kestrel::sim {
namespace {

namespace mav = kestrel::mavlink;
namespace tm = mav::position_target_typemask;
using test::MavlinkClient;

constexpr double kPi = 3.14159265358979323846;
const std::uint32_t kHold = mav::px4_custom_mode(mav::px4_main_mode::kAuto, mav::px4_auto_sub_mode::kLoiter);
const std::uint32_t kTakeoff = mav::px4_custom_mode(mav::px4_main_mode::kAuto, mav::px4_auto_sub_mode::kTakeoff);
const std::uint32_t kLand = mav::px4_custom_mode(mav::px4_main_mode::kAuto, mav::px4_auto_sub_mode::kLand);
const std::uint32_t kOffboard = mav::px4_custom_mode(mav::px4_main_mode::kOffboard);

bool every(const MavlinkClient& c, double period_s) {
  return c.autopilot.time_us() % static_cast<std::uint64_t>(std::lround(period_s * 1e6)) == 0;
}

// Arms and takes off to `altitude_m` through COMMAND_LONG; returns when Hold is reported.
void arm_and_take_off(MavlinkClient& c, float altitude_m) {
  ASSERT_EQ(c.command(mav::mav_cmd::kComponentArmDisarm, 1.0F), mav::mav_result::kAccepted);
  ASSERT_EQ(c.command(mav::mav_cmd::kNavTakeoff, 0, 0, 0, NAN, NAN, NAN, altitude_m), mav::mav_result::kAccepted);
  ASSERT_TRUE(c.run_until([&] { return c.heartbeat && c.mode() == kHold && c.armed(); }, 8.0));
}

TEST(FcEndpoint, FlightThroughMavlinkWithGarbageInterleaved) {
  MavlinkClient c;
  std::mt19937 rng(20240611);
  std::uniform_int_distribution<int> byte(0, 255), length(1, 40);
  std::size_t garbage_bytes = 0;
  // Garbage of every byte value, start bytes included, before and after real frames.
  const auto garbage = [&] {
    std::vector<std::uint8_t> g(static_cast<std::size_t>(length(rng)));
    for (auto& b : g) b = static_cast<std::uint8_t>(byte(rng));
    garbage_bytes += g.size();
    return g;
  };

  // Boot: disarmed, Hold, standby, a PX4 quadrotor.
  c.run(1.1);
  ASSERT_TRUE(c.heartbeat);
  EXPECT_EQ(c.heartbeat->type, mav::mav_type::kQuadrotor);
  EXPECT_EQ(c.heartbeat->autopilot, mav::mav_autopilot::kPx4);
  EXPECT_EQ(c.mode(), kHold);
  EXPECT_FALSE(c.armed());
  EXPECT_EQ(c.heartbeat->system_status, mav::mav_state::kStandby);
  EXPECT_EQ(c.extended_sys_state->landed_state, mav::mav_landed_state::kOnGround);

  // Arm, take off to 1.5 m.
  arm_and_take_off(c, 1.5F);
  EXPECT_EQ(c.heartbeat->system_status, mav::mav_state::kActive);
  EXPECT_NE(std::find(c.modes_seen.begin(), c.modes_seen.end(), kTakeoff), c.modes_seen.end());
  EXPECT_NE(std::find(c.landed_states_seen.begin(), c.landed_states_seen.end(), mav::mav_landed_state::kTakeoff),
            c.landed_states_seen.end());
  c.run(3.0);
  EXPECT_NEAR(c.position_enu().z(), 1.5, 0.05);
  EXPECT_EQ(c.extended_sys_state->landed_state, mav::mav_landed_state::kInAir);

  // OFFBOARD without a setpoint stream: refused, as PX4 refuses it.
  EXPECT_EQ(c.set_mode(mav::px4_main_mode::kOffboard), mav::mav_result::kTemporarilyRejected);

  // Stream position setpoints at 20 Hz, each datagram wrapped in garbage, plus garbage-only
  // datagrams: target 2 m east, 1 m north, 2.5 m up, facing north = NED (1, 2, −2.5), yaw 0.
  const Eigen::Vector3d target_enu(2.0, 1.0, 2.5);
  const mav::SetPositionTargetLocalNed sp = test::position_target_ned(1.0F, 2.0F, -2.5F, 0.0F);
  const auto stream = [&] {
    if (!every(c, 0.05)) return;
    std::vector<std::uint8_t> datagram = garbage();
    const mav::EncodedFrame f = c.sender.encode(sp);
    datagram.insert(datagram.end(), f.data(), f.data() + f.size);
    const std::vector<std::uint8_t> tail = garbage();
    datagram.insert(datagram.end(), tail.begin(), tail.end());
    c.send_bytes(datagram.data(), datagram.size());
    const std::vector<std::uint8_t> noise = garbage();
    c.send_bytes(noise.data(), noise.size());
  };
  c.run(0.5, stream);
  EXPECT_EQ(c.set_mode(mav::px4_main_mode::kOffboard), mav::mav_result::kAccepted);
  c.run(8.0, stream);
  EXPECT_EQ(c.mode(), kOffboard);
  EXPECT_NEAR((c.position_enu() - target_enu).norm(), 0.0, 0.03);
  EXPECT_NEAR(c.velocity_enu().norm(), 0.0, 0.02);
  const Eigen::Vector3d nose = c.attitude_enu_flu() * Eigen::Vector3d::UnitX();
  EXPECT_NEAR(std::atan2(nose.y(), nose.x()), kPi / 2, 0.01);  // NED yaw 0 = facing north
  // LOCAL_POSITION_NED says the same as ODOMETRY.
  EXPECT_NEAR(c.local_position->x, c.odometry->x, 0.01);
  EXPECT_NEAR(c.local_position->z, c.odometry->z, 0.01);

  // Stop the stream: after 0.5 s PX4's offboard-loss failsafe holds; the next heartbeat says so.
  const Eigen::Vector3d where = c.position_enu();
  c.run(0.51);
  EXPECT_EQ(c.autopilot.mode(), FlightMode::kAutoLoiter);
  ASSERT_TRUE(c.run_until([&] { return c.mode() == kHold; }, 1.1));
  bool told = false;
  for (const std::string& t : c.texts) told = told || t.find("offboard signal lost") != std::string::npos;
  EXPECT_TRUE(told);
  double drift = 0.0;
  c.run(5.0, [&] { drift = std::max(drift, (c.position_enu() - where).norm()); });
  EXPECT_LT(drift, 0.05);

  // Land: descends, touches down, disarms itself (COM_DISARM_LAND), back to Hold.
  EXPECT_EQ(c.command(mav::mav_cmd::kNavLand), mav::mav_result::kAccepted);
  ASSERT_TRUE(c.run_until([&] { return c.mode() == kLand; }, 1.1));
  ASSERT_TRUE(c.run_until([&] { return !c.armed(); }, 15.0));
  EXPECT_NEAR(c.position_enu().z(), 0.0, 1e-6);
  EXPECT_NEAR((c.position_enu() - Eigen::Vector3d(target_enu.x(), target_enu.y(), 0.0)).norm(), 0.0, 0.05);
  c.run(0.3);
  EXPECT_EQ(c.extended_sys_state->landed_state, mav::mav_landed_state::kOnGround);
  EXPECT_EQ(c.heartbeat->system_status, mav::mav_state::kStandby);

  // Every garbage byte was counted and skipped; every real frame got through.
  const FcEndpointCounters n = c.endpoint.counters();
  EXPECT_EQ(n.parser.bytes_dropped + n.parser.bytes_skipped, garbage_bytes);
  EXPECT_GT(n.parser.bad_crc + n.parser.incomplete + n.parser.bad_incompat_flags + n.parser.unknown_message, 0u);
  EXPECT_EQ(n.setpoints_in, n.setpoints_accepted);
  EXPECT_EQ(n.setpoints_accepted, 170u);  // 8.5 s at 20 Hz
  EXPECT_EQ(n.commands_in, 5u);  // arm, takeoff, OFFBOARD refused, OFFBOARD, land
  EXPECT_EQ(n.commands_accepted, 4u);
  EXPECT_EQ(n.commands_refused, 1u);
}

TEST(FcEndpoint, VelocityOnlySetpointFliesThatVelocity) {
  MavlinkClient c;
  arm_and_take_off(c, 2.0F);
  mav::SetPositionTargetLocalNed sp;
  sp.target_system = 1;
  sp.target_component = 1;
  sp.type_mask = tm::kXIgnore | tm::kYIgnore | tm::kZIgnore | tm::kAxIgnore | tm::kAyIgnore | tm::kAzIgnore |
                 tm::kYawIgnore | tm::kYawRateIgnore;
  sp.vx = 1.0F;   // north
  sp.vy = 0.5F;   // east
  sp.vz = -0.2F;  // climbing
  sp.x = 100.0F;  // ignored, as every masked field
  sp.afx = 50.0F;
  sp.yaw = 2.0F;
  const auto stream = [&] {
    if (every(c, 0.05)) c.send(sp);
  };
  c.run(0.5, stream);
  ASSERT_EQ(c.set_mode(mav::px4_main_mode::kOffboard), mav::mav_result::kAccepted);
  const double yaw_before = c.autopilot.quadrotor().state().yaw_rad;
  // The velocity integrator takes up the drag with the PI loop's slow pole (Ki/Kp = 0.22 /s):
  // 0.1 m/s of error at first, 0.6 mm/s after 14 s.
  c.run(12.0, stream);
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  int n = 0;
  c.run(2.0, [&] {
    stream();
    if (every(c, 0.01)) {
      mean += c.velocity_enu();
      ++n;
    }
  });
  mean /= n;
  EXPECT_NEAR((mean - Eigen::Vector3d(0.5, 1.0, 0.2)).norm(), 0.0, 0.005);  // ENU: east 0.5, north 1, up 0.2
  EXPECT_NEAR(c.autopilot.quadrotor().state().yaw_rad, yaw_before, 1e-3);  // yaw ignored: held
}

TEST(FcEndpoint, AccelerationAndYawRateFields) {
  // An acceleration feed-forward with velocity 0 in z and a yaw rate (NED, clockwise +):
  // the vehicle turns clockwise seen from above, i.e. its ENU yaw decreases.
  MavlinkClient c;
  arm_and_take_off(c, 2.0F);
  mav::SetPositionTargetLocalNed sp;
  sp.target_system = 1;
  sp.target_component = 1;
  sp.type_mask = tm::kXIgnore | tm::kYIgnore | tm::kZIgnore | tm::kVxIgnore | tm::kVyIgnore | tm::kYawIgnore;
  sp.afx = 0.5F;  // north
  sp.afy = 0.0F;
  sp.afz = 0.0F;
  sp.vz = 0.0F;
  sp.yaw_rate = 0.5F;
  const auto stream = [&] {
    if (every(c, 0.05)) c.send(sp);
  };
  c.run(0.5, stream);
  ASSERT_EQ(c.set_mode(mav::px4_main_mode::kOffboard), mav::mav_result::kAccepted);
  const double yaw0 = c.autopilot.quadrotor().state().yaw_rad;
  c.run(2.0, stream);
  const QuadrotorState& s = c.autopilot.quadrotor().state();
  EXPECT_NEAR(wrap_pi(s.yaw_rad - yaw0), -0.5 * 2.0, 0.1);
  EXPECT_GT(s.velocity_mps.y(), 0.7);   // accelerating north: ~0.5 m/s² for 2 s, less drag
  EXPECT_NEAR(s.velocity_mps.x(), 0.0, 0.05);
}

TEST(FcEndpoint, SetpointsPx4WouldNotTakeAreCountedAndIgnored) {
  MavlinkClient c;
  mav::SetPositionTargetLocalNed body = test::position_target_ned(5, 5, -5, 0);
  body.coordinate_frame = mav::mav_frame::kBodyNed;
  mav::SetPositionTargetLocalNed force = test::position_target_ned(0, 0, -1, 0);
  force.type_mask = tm::kXIgnore | tm::kYIgnore | tm::kVxIgnore | tm::kVyIgnore | tm::kVzIgnore | tm::kForceSet;
  mav::SetPositionTargetLocalNed nothing;
  nothing.target_system = 1;
  nothing.type_mask = 0x0FFF & ~tm::kForceSet;  // everything ignored
  mav::SetPositionTargetLocalNed other = test::position_target_ned(0, 0, -1, 0);
  other.target_system = 7;
  mav::SetPositionTargetLocalNed no_z = test::position_target_ned(0, 0, -1, 0);
  no_z.type_mask |= tm::kZIgnore;  // z has neither position, velocity nor acceleration
  mav::SetPositionTargetLocalNed infinite = test::position_target_ned(INFINITY, 0, -1, 0);
  for (const auto& sp : {body, force, nothing, other, no_z, infinite}) c.send(sp);
  const FcEndpointCounters n = c.endpoint.counters();
  EXPECT_EQ(n.setpoints_in, 6u);
  EXPECT_EQ(n.setpoints_unsupported_frame, 1u);
  EXPECT_EQ(n.setpoints_wrong_target, 1u);
  EXPECT_EQ(n.setpoints_rejected, 4u);
  EXPECT_EQ(n.setpoints_accepted, 0u);
  EXPECT_FALSE(c.autopilot.offboard_available());
  // target 0/0 (broadcast) is taken, as PX4 takes it.
  mav::SetPositionTargetLocalNed broadcast = test::position_target_ned(0, 0, -1, 0);
  broadcast.target_system = 0;
  broadcast.target_component = 0;
  c.send(broadcast);
  EXPECT_EQ(c.endpoint.counters().setpoints_accepted, 1u);
}

TEST(FcEndpoint, CommandRefusalsCarryPx4Results) {
  MavlinkClient c;
  // Addressed to another system: FAILED (PX4's answer).
  EXPECT_EQ(c.command(mav::mav_cmd::kComponentArmDisarm, 1.0F, 0, 0, 0, 0, 0, 0, 2), mav::mav_result::kFailed);
  EXPECT_FALSE(c.autopilot.armed());
  // Not simulated: RTL, MANUAL, a base mode without a custom mode.
  EXPECT_EQ(c.command(mav::mav_cmd::kNavReturnToLaunch), mav::mav_result::kUnsupported);
  EXPECT_EQ(c.set_mode(mav::px4_main_mode::kManual), mav::mav_result::kUnsupported);
  EXPECT_EQ(c.command(mav::mav_cmd::kDoSetMode, mav::mav_mode_flag::kAutoEnabled), mav::mav_result::kUnsupported);
  // Neither arm nor disarm.
  EXPECT_EQ(c.command(mav::mav_cmd::kComponentArmDisarm, 3.0F), mav::mav_result::kDenied);
  // Disarm in the air: refused; forced (param2 = 21196): the motors stop.
  arm_and_take_off(c, 2.0F);
  EXPECT_EQ(c.command(mav::mav_cmd::kComponentArmDisarm, 0.0F), mav::mav_result::kTemporarilyRejected);
  EXPECT_TRUE(c.autopilot.armed());
  EXPECT_EQ(c.command(mav::mav_cmd::kComponentArmDisarm, 0.0F, mav::kArmDisarmForceMagic), mav::mav_result::kAccepted);
  EXPECT_FALSE(c.autopilot.armed());
  c.run(1.5);
  EXPECT_TRUE(c.autopilot.quadrotor().state().on_ground);
  const FcEndpointCounters n = c.endpoint.counters();
  EXPECT_EQ(n.commands_wrong_target, 1u);
  EXPECT_EQ(n.commands_unsupported, 3u);
}

TEST(FcEndpoint, LegacySetModeIsAcknowledgedAsDoSetMode) {
  MavlinkClient c;
  mav::SetMode m;
  m.target_system = 1;
  m.base_mode = mav::mav_mode_flag::kCustomModeEnabled;
  m.custom_mode = mav::px4_custom_mode(mav::px4_main_mode::kPosctl);
  c.send(m);
  ASSERT_FALSE(c.acks.empty());
  EXPECT_EQ(c.acks.back().command, mav::mav_cmd::kDoSetMode);
  EXPECT_EQ(c.acks.back().result, mav::mav_result::kAccepted);
  EXPECT_EQ(c.acks.back().target_system, 255);
  EXPECT_EQ(c.acks.back().target_component, mav::mav_component::kOnboardComputer);
  c.run(1.1);
  EXPECT_EQ(c.mode(), mav::px4_custom_mode(mav::px4_main_mode::kPosctl));
  // POSCTL's flags, as PX4 sets them: manual input, stabilised, guided.
  EXPECT_EQ(c.heartbeat->base_mode, mav::mav_mode_flag::kCustomModeEnabled | mav::mav_mode_flag::kManualInputEnabled |
                                        mav::mav_mode_flag::kStabilizeEnabled | mav::mav_mode_flag::kGuidedEnabled);
}

TEST(FcEndpoint, TelemetryRatesAndContents) {
  MavlinkClient c(VehicleParams{}, Eigen::Vector3d(5.0, -3.0, 0.0));  // spawned 5 m east, 3 m south
  c.run(0.5);
  c.received.clear();
  c.run(10.0);
  // Each stream at its rate: 100 Hz, 1 Hz, 2 Hz, 5 Hz, on multiples of its interval.
  EXPECT_EQ(c.received[mav::Odometry::kMessageId], 1000);
  EXPECT_EQ(c.received[mav::LocalPositionNed::kMessageId], 1000);
  EXPECT_EQ(c.received[mav::AttitudeQuaternion::kMessageId], 1000);
  EXPECT_EQ(c.received[mav::Heartbeat::kMessageId], 10);
  EXPECT_EQ(c.received[mav::SysStatus::kMessageId], 20);
  EXPECT_EQ(c.received[mav::ExtendedSysState::kMessageId], 50);
  // ODOMETRY as PX4 sends it: local NED pose and velocity, estimator "autopilot", time since boot.
  const mav::Odometry& o = *c.odometry;
  EXPECT_EQ(o.frame_id, mav::mav_frame::kLocalNed);
  EXPECT_EQ(o.child_frame_id, mav::mav_frame::kLocalNed);
  EXPECT_EQ(o.estimator_type, mav::mav_estimator_type::kAutopilot);
  EXPECT_EQ(o.time_usec, 10500000u);
  EXPECT_FLOAT_EQ(o.x, -3.0F);  // world origin = local origin (local_origin_at_spawn false)
  EXPECT_FLOAT_EQ(o.y, 5.0F);
  EXPECT_FLOAT_EQ(o.z, 0.0F);
  // Spawned with ENU yaw 0 (facing east) = NED yaw 90°: q = (cos 45°, 0, 0, sin 45°).
  EXPECT_NEAR(o.q[0], std::sqrt(0.5), 1e-6);
  EXPECT_NEAR(o.q[3], std::sqrt(0.5), 1e-6);
  EXPECT_GT(o.pose_covariance[0], 0.0F);
  EXPECT_TRUE(std::isnan(o.pose_covariance[1]));
  EXPECT_EQ(c.attitude->time_boot_ms, 10500u);
  // SYS_STATUS: 4S, 10.5 s of 0.8 A idle drawn from 2200 mAh, sagging by 0.8 A · 0.02 Ω.
  const double remaining = 1.0 - 0.8 * 10.5 / 3.6 / 2200.0;
  EXPECT_NEAR(c.sys_status->voltage_battery, 1000.0 * (4 * (3.5 + 0.7 * remaining) - 0.8 * 0.02), 1.0);
  EXPECT_EQ(c.sys_status->current_battery, 80);
  EXPECT_EQ(c.sys_status->battery_remaining, 100);
}

TEST(FcEndpoint, LocalOriginAtSpawnLikeAnEkfOrigin) {
  VehicleParams p;
  p.endpoint.local_origin_at_spawn = true;
  MavlinkClient c(p, Eigen::Vector3d(5.0, -3.0, 0.0));
  c.run(0.1);
  EXPECT_FLOAT_EQ(c.odometry->x, 0.0F);
  EXPECT_FLOAT_EQ(c.odometry->y, 0.0F);
  EXPECT_EQ(c.position_enu(), Eigen::Vector3d(5.0, -3.0, 0.0));  // back in the world
  // Setpoints are in the local frame too: NED (0, 0, −2) is 2 m above the spawn point.
  arm_and_take_off(c, 1.0F);
  const mav::SetPositionTargetLocalNed sp = test::position_target_ned(0, 0, -2, 0);
  c.run(0.5, [&] {
    if (every(c, 0.05)) c.send(sp);
  });
  ASSERT_EQ(c.set_mode(mav::px4_main_mode::kOffboard), mav::mav_result::kAccepted);
  c.run(6.0, [&] {
    if (every(c, 0.05)) c.send(sp);
  });
  EXPECT_NEAR((c.autopilot.quadrotor().state().position_m - Eigen::Vector3d(5.0, -3.0, 2.0)).norm(), 0.0, 0.03);
}

TEST(FcEndpoint, MessageIntervals) {
  MavlinkClient c;
  c.run(0.1);
  // ODOMETRY at 50 Hz.
  EXPECT_EQ(c.command(mav::mav_cmd::kSetMessageInterval, mav::Odometry::kMessageId, 20000), mav::mav_result::kAccepted);
  c.received.clear();
  c.run(2.0);
  EXPECT_EQ(c.received[mav::Odometry::kMessageId], 100);
  EXPECT_EQ(c.received[mav::LocalPositionNed::kMessageId], 200);
  // −1 disables, 0 restores the default.
  EXPECT_EQ(c.command(mav::mav_cmd::kSetMessageInterval, mav::LocalPositionNed::kMessageId, -1), mav::mav_result::kAccepted);
  EXPECT_EQ(c.command(mav::mav_cmd::kSetMessageInterval, mav::Odometry::kMessageId, 0), mav::mav_result::kAccepted);
  c.received.clear();
  c.run(1.0);
  EXPECT_EQ(c.received[mav::LocalPositionNed::kMessageId], 0);
  EXPECT_EQ(c.received[mav::Odometry::kMessageId], 100);
  // A message we don't stream.
  EXPECT_EQ(c.command(mav::mav_cmd::kSetMessageInterval, 147.0F, 100000), mav::mav_result::kFailed);
}

TEST(FcEndpoint, TimesyncRepliesWithItsOwnClock) {
  MavlinkClient c;
  c.run(1.234);
  mav::Timesync request;
  request.tc1 = 0;
  request.ts1 = 777000;
  c.send(request);
  ASSERT_TRUE(c.timesync);
  EXPECT_EQ(c.timesync->tc1, 1234000000);  // ns since the FC booted
  EXPECT_EQ(c.timesync->ts1, 777000);
  EXPECT_EQ(c.timesync->target_system, 255);
  // A reply (tc1 != 0) from someone else is not answered.
  c.timesync.reset();
  request.tc1 = 5;
  c.send(request);
  EXPECT_FALSE(c.timesync);
  EXPECT_EQ(c.endpoint.counters().timesync_requests, 1u);
}

TEST(FcEndpoint, SurvivesMegabytesOfNoiseAndStreamBytes) {
  MavlinkClient c;
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> byte(0, 255);
  std::size_t total = 0;
  for (int d = 0; d < 2000; ++d) {
    std::vector<std::uint8_t> g(static_cast<std::size_t>(1 + d % 600));
    for (auto& b : g) b = static_cast<std::uint8_t>(d % 5 == 0 ? 0xFD : byte(rng));  // some all-start-byte ones
    total += g.size();
    c.send_bytes(g.data(), g.size());
  }
  // Then a byte stream (serial): a command split into single bytes, garbage between frames.
  mav::CommandLong arm;
  arm.command = mav::mav_cmd::kComponentArmDisarm;
  arm.param1 = 1;
  arm.target_system = 1;
  arm.target_component = 1;
  const mav::EncodedFrame f = c.sender.encode(arm);
  std::vector<mav::EncodedFrame> replies;
  for (std::size_t i = 0; i < f.size; ++i) c.endpoint.handle_bytes(f.data() + i, 1, replies);
  ASSERT_EQ(replies.size(), 1u);
  EXPECT_TRUE(c.autopilot.armed());
  const FcEndpointCounters n = c.endpoint.counters();
  EXPECT_EQ(n.parser.bytes_received, total + f.size);
  EXPECT_EQ(n.parser.frames_ok, 1u);  // no garbage passed for a frame
  EXPECT_EQ(n.parser.bytes_dropped + n.parser.bytes_skipped, total);
  EXPECT_EQ(n.commands_in, 1u);
}

TEST(FcEndpoint, OverUdpLoopbackAsTheProcessWillRunIt) {
  // The vehicle side binds a free port and replies to whoever wrote last (PX4's onboard-link
  // style); the client writes to it. Arm, and read the ack, heartbeats and odometry back.
  VehicleParams params;
  VehicleAutopilot autopilot(params, Eigen::Vector3d::Zero(), 0.0);
  FcEndpoint endpoint(autopilot, params.endpoint);
  mav::UdpLinkConfig vehicle_config;
  vehicle_config.bind_address = "127.0.0.1";
  vehicle_config.bind_port = 0;
  mav::UdpLink vehicle_link(vehicle_config);
  mav::UdpLinkConfig client_config;
  client_config.bind_address = "127.0.0.1";
  client_config.bind_port = 0;
  client_config.remote = mav::UdpEndpoint{"127.0.0.1", vehicle_link.local_port()};
  mav::UdpLink client_link(client_config);

  mav::Sender client(255, mav::mav_component::kOnboardComputer);
  mav::CommandLong arm;
  arm.command = mav::mav_cmd::kComponentArmDisarm;
  arm.param1 = 1;
  arm.target_system = 1;
  arm.target_component = 1;
  const mav::EncodedFrame f = client.encode(arm);
  ASSERT_TRUE(client_link.send(f.data(), f.size));

  std::vector<std::uint8_t> buffer(65536);
  std::vector<mav::EncodedFrame> out;
  // Vehicle: take the command (waiting up to 1 s for it), then 0.5 s of simulation.
  const std::size_t n = vehicle_link.receive(buffer.data(), buffer.size(), 1.0);
  ASSERT_GT(n, 0u);
  endpoint.handle_datagram(buffer.data(), n, out);
  for (int i = 0; i < 250; ++i) {
    autopilot.step(0.002);
    endpoint.poll(out);
  }
  for (const auto& frame : out) ASSERT_TRUE(vehicle_link.send(frame.data(), frame.size));
  // Client: every datagram back, through its own parser.
  mav::Parser parser;
  std::optional<mav::CommandAck> ack;
  int heartbeats = 0, odometries = 0;
  for (std::size_t i = 0; i < out.size(); ++i) {
    const std::size_t m = client_link.receive(buffer.data(), buffer.size(), 1.0);
    ASSERT_GT(m, 0u) << "datagram " << i << " of " << out.size();
    parser.push(buffer.data(), m);
    parser.end_of_datagram();
    mav::Frame frame;
    while (parser.next(frame)) {
      if (auto a = mav::decode<mav::CommandAck>(frame)) ack = a;
      if (auto h = mav::decode<mav::Heartbeat>(frame)) {
        ++heartbeats;
        EXPECT_NE(h->base_mode & mav::mav_mode_flag::kSafetyArmed, 0);
      }
      if (mav::decode<mav::Odometry>(frame)) ++odometries;
    }
  }
  ASSERT_TRUE(ack);
  EXPECT_EQ(ack->command, mav::mav_cmd::kComponentArmDisarm);
  EXPECT_EQ(ack->result, mav::mav_result::kAccepted);
  EXPECT_EQ(heartbeats, 1);   // at t = 0.002 s; the next is due at 1 s
  EXPECT_EQ(odometries, 51);  // at the first poll (0.002 s), then at 0.01, 0.02, ... 0.5 s
  EXPECT_EQ(parser.counters().bytes_dropped, 0u);
}

}  // namespace
}  // namespace kestrel::sim
