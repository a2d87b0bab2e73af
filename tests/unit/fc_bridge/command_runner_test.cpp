// Command sequences: one send per step, retries with rising confirmation, timeouts when the
// flight controller never answers, IN_PROGRESS, failures, steps that wait for their time.
#include <gtest/gtest.h>

#include <cmath>

#include "kestrel/fc/autopilot.hpp"
#include "kestrel/fc/command_runner.hpp"
#include "kestrel/mavlink/autopilot_modes.hpp"
#include "kestrel/mavlink/enums.hpp"

namespace kestrel::fc {
namespace {

namespace ml = kestrel::mavlink;

struct Sent {
  std::vector<ml::CommandLong> commands;
  std::function<void(const ml::CommandLong&)> sink() {
    return [this](const ml::CommandLong& c) { commands.push_back(c); };
  }
};

ml::CommandAck ack(std::uint16_t command, std::uint8_t result) {
  ml::CommandAck a;
  a.command = command;
  a.result = result;
  return a;
}

CommandRunnerConfig config() {
  CommandRunnerConfig c;
  c.retry_interval_s = 0.5;
  c.max_attempts = 3;
  c.in_progress_timeout_s = 2.0;
  return c;
}

const CommandRequest kArm{42, static_cast<std::uint8_t>(CommandKind::Arm), 0.0F};

TEST(CommandRunner, SendsOnceAndFinishesOnAccepted) {
  CommandRunner r(config());
  Sent sent;
  r.start(kArm, {{"arm", arm_command(true, {}), 0.0}}, 10.0);
  EXPECT_TRUE(r.busy());
  EXPECT_FALSE(r.poll(10.0, sent.sink()));
  ASSERT_EQ(sent.commands.size(), 1u);
  EXPECT_EQ(sent.commands[0].command, ml::mav_cmd::kComponentArmDisarm);
  EXPECT_EQ(sent.commands[0].param1, 1.0F);
  EXPECT_EQ(sent.commands[0].confirmation, 0);
  EXPECT_FALSE(r.poll(10.1, sent.sink()));  // before the retry interval: nothing
  EXPECT_EQ(sent.commands.size(), 1u);
  r.on_ack(ack(ml::mav_cmd::kComponentArmDisarm, ml::mav_result::kAccepted), 10.2);
  const auto reply = r.poll(10.2, sent.sink());
  ASSERT_TRUE(reply);
  EXPECT_EQ(reply->request_id, 42u);
  EXPECT_EQ(reply->result, CommandResult::Accepted);
  EXPECT_FALSE(r.busy());
  EXPECT_EQ(r.take_accepted_step(), std::optional<std::size_t>(0));
}

TEST(CommandRunner, RetriesThenTimesOut) {
  CommandRunner r(config());
  Sent sent;
  r.start(kArm, {{"arm", arm_command(true, {}), 0.0}}, 0.0);
  std::optional<CommandReply> reply;
  for (double t = 0.0; t < 5.0 && !reply; t += 0.02) reply = r.poll(t, sent.sink());
  ASSERT_TRUE(reply);
  EXPECT_EQ(reply->result, CommandResult::Timeout);
  EXPECT_NE(reply->message.find("never answered (3 attempts)"), std::string::npos) << reply->message;
  ASSERT_EQ(sent.commands.size(), 3u);
  for (int i = 0; i < 3; ++i) EXPECT_EQ(sent.commands[i].confirmation, i);
}

TEST(CommandRunner, AcksForOtherCommandsAreIgnored) {
  CommandRunner r(config());
  Sent sent;
  r.start(kArm, {{"arm", arm_command(true, {}), 0.0}}, 0.0);
  r.poll(0.0, sent.sink());
  r.on_ack(ack(ml::mav_cmd::kSetMessageInterval, ml::mav_result::kDenied), 0.1);
  EXPECT_FALSE(r.poll(0.1, sent.sink()));
  EXPECT_TRUE(r.busy());
}

TEST(CommandRunner, FailureEndsTheSequenceWithTheFcsResult) {
  CommandRunner r(config());
  Sent sent;
  const CommandRequest takeoff{7, static_cast<std::uint8_t>(CommandKind::Takeoff), 2.0F};
  r.start(takeoff,
          {{"switch to GUIDED", control_mode_command(Autopilot::ArduPilot, {}), 0.0},
           {"take off", ardupilot_takeoff_command(2.0, {}), 0.0}},
          0.0);
  r.poll(0.0, sent.sink());
  r.on_ack(ack(ml::mav_cmd::kDoSetMode, ml::mav_result::kAccepted), 0.1);
  EXPECT_FALSE(r.poll(0.1, sent.sink()));  // the next step goes out at once
  ASSERT_EQ(sent.commands.size(), 2u);
  EXPECT_EQ(sent.commands[1].command, ml::mav_cmd::kNavTakeoff);
  EXPECT_EQ(sent.commands[1].param7, 2.0F);
  auto a = ack(ml::mav_cmd::kNavTakeoff, ml::mav_result::kTemporarilyRejected);
  a.result_param2 = 9;
  r.on_ack(a, 0.2);
  const auto reply = r.poll(0.2, sent.sink());
  ASSERT_TRUE(reply);
  EXPECT_EQ(reply->result, CommandResult::TemporarilyRejected);
  EXPECT_NE(reply->message.find("take off: flight controller answered temporarily-rejected (detail 9)"),
            std::string::npos)
      << reply->message;
}

TEST(CommandRunner, InProgressWaitsThenTimesOut) {
  CommandRunner r(config());
  Sent sent;
  r.start(kArm, {{"arm", arm_command(true, {}), 0.0}}, 0.0);
  r.poll(0.0, sent.sink());
  r.on_ack(ack(ml::mav_cmd::kComponentArmDisarm, ml::mav_result::kInProgress), 0.1);
  for (double t = 0.1; t < 2.0; t += 0.1) EXPECT_FALSE(r.poll(t, sent.sink()));
  EXPECT_EQ(sent.commands.size(), 1u);  // no resend while in progress
  const auto reply = r.poll(2.2, sent.sink());
  ASSERT_TRUE(reply);
  EXPECT_EQ(reply->result, CommandResult::Timeout);
}

TEST(CommandRunner, StepWaitsForItsEarliestTime) {
  CommandRunner r(config());
  Sent sent;
  r.start(kArm, {{"switch to OFFBOARD", control_mode_command(Autopilot::Px4, {}), 5.0}}, 4.0);
  EXPECT_FALSE(r.poll(4.9, sent.sink()));
  EXPECT_TRUE(sent.commands.empty());
  r.poll(5.0, sent.sink());
  ASSERT_EQ(sent.commands.size(), 1u);
  EXPECT_EQ(sent.commands[0].param1, ml::mav_mode_flag::kCustomModeEnabled);
  EXPECT_EQ(sent.commands[0].param2, 6.0F);  // PX4 main mode OFFBOARD
}

TEST(CommandRunner, CancelAndEmptySequence) {
  CommandRunner r(config());
  Sent sent;
  r.start(kArm, {{"arm", arm_command(true, {}), 0.0}}, 0.0);
  const auto c = r.cancel(CommandResult::NoLink, "link lost");
  ASSERT_TRUE(c);
  EXPECT_EQ(c->result, CommandResult::NoLink);
  EXPECT_FALSE(r.busy());
  EXPECT_FALSE(r.cancel(CommandResult::NoLink, "again"));
  r.start(kArm, {}, 0.0);
  const auto done = r.poll(0.0, sent.sink());
  ASSERT_TRUE(done);
  EXPECT_EQ(done->result, CommandResult::Accepted);
}

TEST(Autopilot, CommandEncodings) {
  const CommandTarget t{1, 1};
  auto land = land_command(Autopilot::Px4, t);
  EXPECT_EQ(land.command, ml::mav_cmd::kNavLand);
  EXPECT_TRUE(std::isnan(land.param5) && std::isnan(land.param6) && std::isnan(land.param7));
  land = land_command(Autopilot::ArduPilot, t);
  EXPECT_EQ(land.command, ml::mav_cmd::kDoSetMode);
  EXPECT_EQ(land.param2, 9.0F);  // LAND
  EXPECT_EQ(control_mode_command(Autopilot::ArduPilot, t).param2, 4.0F);  // GUIDED
  EXPECT_EQ(message_interval_command(331, 100.0, t).param2, 10000.0F);    // us
  EXPECT_EQ(arm_command(false, t).param1, 0.0F);
  EXPECT_EQ(mode_name(Autopilot::Px4, 393216), "OFFBOARD");
  EXPECT_EQ(mode_name(Autopilot::Px4, ml::px4_custom_mode(4, 3)), "AUTO.LOITER");
  EXPECT_TRUE(is_fc_hold_mode(Autopilot::Px4, ml::px4_custom_mode(4, 3)));
  EXPECT_TRUE(is_landing_mode(Autopilot::Px4, ml::px4_custom_mode(4, 6)));
  EXPECT_TRUE(is_control_mode(Autopilot::ArduPilot, 4));
  EXPECT_EQ(mode_name(Autopilot::ArduPilot, 17), "BRAKE");
  EXPECT_EQ(mode_name(Autopilot::ArduPilot, 99), "custom 0x00000063");
}

}  // namespace
}  // namespace kestrel::fc
