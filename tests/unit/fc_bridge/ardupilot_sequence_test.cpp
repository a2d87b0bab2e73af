// ArduCopter's GUIDED protocol frame by frame. There is no ArduPilot simulator here, so the test
// plays ArduCopter's side as its documentation describes it (ardupilot.org, "Copter Commands in
// Guided Mode"): HEARTBEAT with MAV_AUTOPILOT_ARDUPILOTMEGA and the COPTER_MODE number in
// custom_mode, COMMAND_ACK per COMMAND_LONG, position from ODOMETRY. It checks every
// COMMAND_LONG the bridge sends, in order, and when its setpoint stream starts and stops.
#include <gtest/gtest.h>

#include <cmath>

#include "kestrel/fc/bridge.hpp"
#include "kestrel/mavlink/autopilot_modes.hpp"
#include "kestrel/mavlink/enums.hpp"
#include "kestrel/mavlink/messages.hpp"
#include "kestrel/mavlink/parser.hpp"

namespace kestrel::fc {
namespace {

namespace ml = kestrel::mavlink;
constexpr double kT0 = 1.7e9;

class ScriptedCopter {
 public:
  explicit ScriptedCopter(BridgeConfig config = make_config()) {
    BridgeOutputs o;
    o.send = [this](const std::uint8_t* d, std::size_t n) {
      parser_.push(d, n);
      parser_.end_of_datagram();
      ml::Frame f;
      while (parser_.next(f)) {
        if (auto c = ml::decode<ml::CommandLong>(f)) {
          if (c->command != ml::mav_cmd::kSetMessageInterval) commands.push_back(*c);
        }
        if (auto s = ml::decode<ml::SetPositionTargetLocalNed>(f)) setpoints.push_back(*s);
      }
      return true;
    };
    o.command_reply = [this](const CommandReply& r) { replies.push_back(r); };
    bridge = std::make_unique<Bridge>(config, o, t);
  }
  static BridgeConfig make_config() {
    BridgeConfig c;
    c.fc.autopilot = Autopilot::ArduPilot;
    c.ground_link.source = GroundLinkSource::None;
    c.planner.enabled = false;
    return c;
  }

  template <class M>
  void from_fc(const M& m) {
    const ml::EncodedFrame f = fc_.encode(m);
    bridge->on_mavlink_bytes(f.data(), f.size, true, t);
  }
  void heartbeat(std::uint8_t autopilot = ml::mav_autopilot::kArdupilotmega) {
    ml::Heartbeat hb;
    hb.type = ml::mav_type::kQuadrotor;
    hb.autopilot = autopilot;
    hb.base_mode = ml::mav_mode_flag::kCustomModeEnabled | (armed ? ml::mav_mode_flag::kSafetyArmed : 0);
    hb.custom_mode = mode;
    from_fc(hb);
  }
  void odometry() {
    ml::Odometry o;
    o.time_usec = static_cast<std::uint64_t>((t - kT0) * 1e6);
    o.z = static_cast<float>(-z);  // NED
    o.frame_id = ml::mav_frame::kLocalNed;
    o.child_frame_id = ml::mav_frame::kBodyFrd;
    from_fc(o);
  }
  void landed(std::uint8_t state) {
    ml::ExtendedSysState e;
    e.landed_state = state;
    from_fc(e);
  }
  void ack(std::uint16_t command, std::uint8_t result = ml::mav_result::kAccepted) {
    ml::CommandAck a;
    a.command = command;
    a.result = result;
    a.target_system = 1;
    a.target_component = 191;
    from_fc(a);
  }
  // 20 ms of the copter's life: odometry each tick, a heartbeat each second, one bridge tick.
  void run(double seconds) {
    for (double end = t + seconds; t < end; t += 0.02) {
      odometry();
      if (t >= next_heartbeat) {
        heartbeat();
        next_heartbeat += 1.0;
      }
      bridge->tick(t);
    }
  }

  double t = kT0;
  double next_heartbeat = kT0;
  bool armed = false;
  std::uint32_t mode = ml::copter_mode::kLoiter;
  double z = 0.0;
  std::unique_ptr<Bridge> bridge;
  std::vector<ml::CommandLong> commands;
  std::vector<ml::SetPositionTargetLocalNed> setpoints;
  std::vector<CommandReply> replies;

 private:
  ml::Sender fc_{1, 1};
  ml::Parser parser_;
};

TEST(ArduPilotSequence, ArmTakeoffHoldLand) {
  ScriptedCopter c;
  c.landed(ml::mav_landed_state::kOnGround);
  c.run(0.5);
  ASSERT_TRUE(c.bridge->status(c.t).link_up);
  EXPECT_EQ(c.bridge->status(c.t).mode, "LOITER");

  // ARM: one COMPONENT_ARM_DISARM(1).
  c.bridge->on_command({1, static_cast<std::uint8_t>(CommandKind::Arm), 0.0F}, c.t);
  ASSERT_EQ(c.commands.size(), 1u);
  EXPECT_EQ(c.commands[0].command, ml::mav_cmd::kComponentArmDisarm);
  EXPECT_EQ(c.commands[0].param1, 1.0F);
  EXPECT_EQ(c.commands[0].target_system, 1);
  EXPECT_EQ(c.commands[0].target_component, 1);
  c.armed = true;
  c.ack(ml::mav_cmd::kComponentArmDisarm);
  ASSERT_EQ(c.replies.size(), 1u);
  EXPECT_EQ(c.replies[0].result, CommandResult::Accepted);

  // TAKEOFF to 2 m: GUIDED first, then NAV_TAKEOFF with the height above home; no setpoints while
  // the copter climbs by itself.
  c.bridge->on_command({2, static_cast<std::uint8_t>(CommandKind::Takeoff), 2.0F}, c.t);
  ASSERT_EQ(c.commands.size(), 2u);
  EXPECT_EQ(c.commands[1].command, ml::mav_cmd::kDoSetMode);
  EXPECT_EQ(c.commands[1].param1, ml::mav_mode_flag::kCustomModeEnabled);
  EXPECT_EQ(c.commands[1].param2, 4.0F);  // GUIDED
  c.mode = ml::copter_mode::kGuided;
  c.ack(ml::mav_cmd::kDoSetMode);
  ASSERT_EQ(c.commands.size(), 3u);
  EXPECT_EQ(c.commands[2].command, ml::mav_cmd::kNavTakeoff);
  EXPECT_FLOAT_EQ(c.commands[2].param7, 2.0F);
  c.ack(ml::mav_cmd::kNavTakeoff);
  ASSERT_EQ(c.replies.size(), 2u);
  EXPECT_EQ(c.replies[1].result, CommandResult::Accepted) << c.replies[1].message;
  const std::size_t before_climb = c.setpoints.size();
  c.landed(ml::mav_landed_state::kTakeoff);
  for (int i = 0; i < 20; ++i) {
    c.z = std::min(2.0, c.z + 0.1);
    c.run(0.1);
  }
  EXPECT_EQ(c.bridge->status(c.t).phase, FlightPhase::Airborne);
  // Setpoints only once it was up: a hold at 2 m (NED z = -2).
  ASSERT_GT(c.setpoints.size(), before_climb);
  EXPECT_FLOAT_EQ(c.setpoints.back().z, -2.0F);
  EXPECT_EQ(c.setpoints.back().coordinate_frame, ml::mav_frame::kLocalNed);

  // HOLD while in GUIDED: the bridge's own setpoints, no COMMAND_LONG.
  c.bridge->on_command({3, static_cast<std::uint8_t>(CommandKind::Hold), 0.0F}, c.t);
  EXPECT_EQ(c.commands.size(), 3u);
  EXPECT_EQ(c.replies.back().result, CommandResult::Accepted);

  // LAND: DO_SET_MODE LAND; the stream stops.
  c.bridge->on_command({4, static_cast<std::uint8_t>(CommandKind::Land), 0.0F}, c.t);
  ASSERT_EQ(c.commands.size(), 4u);
  EXPECT_EQ(c.commands[3].command, ml::mav_cmd::kDoSetMode);
  EXPECT_EQ(c.commands[3].param2, 9.0F);  // LAND
  c.mode = ml::copter_mode::kLand;
  c.ack(ml::mav_cmd::kDoSetMode);
  EXPECT_EQ(c.replies.back().result, CommandResult::Accepted);
  EXPECT_EQ(c.bridge->status(c.t).phase, FlightPhase::Landing);
  const std::size_t at_land = c.setpoints.size();
  c.run(1.0);
  EXPECT_EQ(c.setpoints.size(), at_land);
  c.z = 0.0;
  c.landed(ml::mav_landed_state::kOnGround);
  c.run(0.1);
  EXPECT_EQ(c.bridge->status(c.t).phase, FlightPhase::Ground);
}

TEST(ArduPilotSequence, RefusedTakeoffIsReportedWithTheFcsResult) {
  ScriptedCopter c;
  c.landed(ml::mav_landed_state::kOnGround);
  c.armed = true;
  c.mode = ml::copter_mode::kGuided;
  c.run(0.5);
  c.bridge->on_command({1, static_cast<std::uint8_t>(CommandKind::Takeoff), 1.5F}, c.t);
  ASSERT_EQ(c.commands.size(), 1u);  // already GUIDED: straight to NAV_TAKEOFF
  EXPECT_EQ(c.commands[0].command, ml::mav_cmd::kNavTakeoff);
  c.ack(ml::mav_cmd::kNavTakeoff, ml::mav_result::kFailed);
  ASSERT_EQ(c.replies.size(), 1u);
  EXPECT_EQ(c.replies[0].result, CommandResult::Failed);
  EXPECT_EQ(c.replies[0].message, "take off: flight controller answered failed");
  EXPECT_EQ(c.bridge->status(c.t).phase, FlightPhase::Ground);
}

TEST(ArduPilotSequence, WrongAutopilotNeverBringsTheLinkUp) {
  ScriptedCopter c;  // configured for ArduPilot
  for (int i = 0; i < 5; ++i) {
    c.heartbeat(ml::mav_autopilot::kPx4);
    c.odometry();
    c.bridge->tick(c.t);
    c.t += 0.1;
  }
  EXPECT_FALSE(c.bridge->status(c.t).link_up);
  EXPECT_FALSE(c.bridge->status(c.t).autopilot_seen);
}

}  // namespace
}  // namespace kestrel::fc
