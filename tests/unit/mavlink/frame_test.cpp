// Frames against bytes worked out by hand (header layout from the spec, CRC from the bitwise
// reference in crc_test; node-mavlink 2.3.0 writes the same bytes), truncation, sequence numbers.
#include "kestrel/mavlink/frame.hpp"

#include <gtest/gtest.h>

#include <stdexcept>
#include <vector>

#include "kestrel/mavlink/autopilot_modes.hpp"
#include "kestrel/mavlink/enums.hpp"
#include "kestrel/mavlink/messages.hpp"

namespace kestrel::mavlink {
namespace {

std::vector<std::uint8_t> bytes(const EncodedFrame& f) { return {f.data(), f.data() + f.size}; }

Heartbeat armed_px4_offboard() {
  Heartbeat hb;
  hb.custom_mode = px4_custom_mode(px4_main_mode::kOffboard);  // 6 << 16 = 0x00060000
  hb.type = mav_type::kQuadrotor;                              // 2
  hb.autopilot = mav_autopilot::kPx4;                          // 12
  hb.base_mode = mav_mode_flag::kCustomModeEnabled | mav_mode_flag::kSafetyArmed;  // 0x81
  hb.system_status = mav_state::kActive;                       // 4
  hb.mavlink_version = 3;
  return hb;
}

TEST(Frame, HeartbeatV2ByHand) {
  Sender sender(1, 1);
  for (int i = 0; i < 7; ++i) sender.encode(Heartbeat{});
  const std::vector<std::uint8_t> expected = {
      0xFD, 0x09, 0x00, 0x00, 0x07, 0x01, 0x01, 0x00, 0x00, 0x00,  // STX len flags flags seq sys comp msgid
      0x00, 0x00, 0x06, 0x00,                                      // custom_mode 0x00060000 LE
      0x02, 0x0C, 0x81, 0x04, 0x03,                                // type autopilot base_mode status version
      0x91, 0x23};                                                 // CRC 0x2391 LE (CRC_EXTRA 50)
  EXPECT_EQ(bytes(sender.encode(armed_px4_offboard())), expected);
}

TEST(Frame, HeartbeatV1ByHand) {
  std::array<std::uint8_t, Heartbeat::kLength> payload{};
  armed_px4_offboard().encode(payload.data());
  const auto frame = encode_frame_v1({7, 1, 1, Heartbeat::kMessageId}, Heartbeat::kCrcExtra, payload.data(),
                                     payload.size());
  const std::vector<std::uint8_t> expected = {0xFE, 0x09, 0x07, 0x01, 0x01, 0x00, 0x00, 0x00, 0x06, 0x00, 0x02,
                                              0x0C, 0x81, 0x04, 0x03, 0xCF, 0x22};
  EXPECT_EQ(bytes(frame), expected);
}

TEST(Frame, AllZeroPayloadKeepsOneByte) {
  // mavlink.io: trailing zeros are removed but the first payload byte never is; the reference
  // C library's _mav_trim_payload agrees. (node-mavlink 2.3.0 sends length 0 instead; the
  // parser accepts both, see parser_test.)
  Heartbeat zero;
  zero.mavlink_version = 0;
  Sender sender(1, 1);
  const std::vector<std::uint8_t> expected = {0xFD, 0x01, 0x00, 0x00, 0x00, 0x01, 0x01,
                                              0x00, 0x00, 0x00, 0x00, 0xD5, 0x2C};
  EXPECT_EQ(bytes(sender.encode(zero)), expected);
}

TEST(Frame, TrailingZerosAreTruncated) {
  const std::uint8_t payload[] = {5, 0, 7, 0, 0, 0};
  EXPECT_EQ(truncated_payload_length(payload, 6), 3u);
  EXPECT_EQ(truncated_payload_length(payload, 2), 1u);
  EXPECT_EQ(truncated_payload_length(payload, 0), 0u);
  // COMMAND_ACK without its extension fields travels as its 3 base bytes.
  CommandAck ack;
  ack.command = mav_cmd::kComponentArmDisarm;
  ack.result = mav_result::kDenied;
  Sender sender(1, 1);
  const auto frame = sender.encode(ack);
  EXPECT_EQ(frame.bytes[1], 3);
  EXPECT_EQ(frame.size, kHeaderLengthV2 + 3 + kChecksumLength);
  // A zero inside the payload stays: only the tail is cut.
  ack.result = mav_result::kAccepted;
  ack.target_component = 191;
  EXPECT_EQ(sender.encode(ack).bytes[1], 10);
}

TEST(Frame, SequenceNumbersWrapAround) {
  Sender sender(42, 191);
  for (int i = 0; i < 300; ++i) {
    const auto frame = sender.encode(Heartbeat{});
    ASSERT_EQ(frame.bytes[4], static_cast<std::uint8_t>(i % 256)) << i;
    ASSERT_EQ(frame.bytes[5], 42);
    ASSERT_EQ(frame.bytes[6], 191);
  }
  EXPECT_EQ(sender.next_sequence(), 300 % 256);
  // Each sender counts on its own.
  Sender other(42, 1);
  EXPECT_EQ(other.encode(Heartbeat{}).bytes[4], 0);
}

TEST(Frame, TwentyFourBitMessageIdLittleEndian) {
  const std::uint8_t payload[] = {1};
  const auto frame = encode_frame_v2({0, 1, 1, 0x123456}, 0, payload, 1);
  EXPECT_EQ(frame.bytes[7], 0x56);
  EXPECT_EQ(frame.bytes[8], 0x34);
  EXPECT_EQ(frame.bytes[9], 0x12);
}

TEST(Frame, ProgrammingErrorsThrow) {
  std::array<std::uint8_t, 256> payload{};
  EXPECT_THROW(encode_frame_v2({0, 1, 1, 0}, 0, payload.data(), 256), std::invalid_argument);
  EXPECT_THROW(encode_frame_v2({0, 1, 1, 0x1000000}, 0, payload.data(), 1), std::invalid_argument);
  EXPECT_THROW(encode_frame_v1({0, 1, 1, 331}, 0, payload.data(), 1), std::invalid_argument);
  EXPECT_NO_THROW(encode_frame_v2({0, 1, 1, 0xFFFFFF}, 0, payload.data(), 255));
}

TEST(AutopilotModes, Px4CustomModeLayout) {
  // Values as PX4 reports them in HEARTBEAT.custom_mode.
  EXPECT_EQ(px4_custom_mode(px4_main_mode::kOffboard), 393216u);
  EXPECT_EQ(px4_custom_mode(px4_main_mode::kPosctl), 196608u);
  EXPECT_EQ(px4_custom_mode(px4_main_mode::kAuto, px4_auto_sub_mode::kLoiter), 50593792u);
  EXPECT_EQ(px4_custom_mode(px4_main_mode::kAuto, px4_auto_sub_mode::kTakeoff), 33816576u);
  EXPECT_EQ(px4_custom_mode(px4_main_mode::kAuto, px4_auto_sub_mode::kLand), 100925440u);
  EXPECT_EQ(px4_main_mode_of(100925440u), px4_main_mode::kAuto);
  EXPECT_EQ(px4_sub_mode_of(100925440u), px4_auto_sub_mode::kLand);
  EXPECT_EQ(copter_mode::kGuided, 4u);
  EXPECT_EQ(copter_mode::kBrake, 17u);
}

}  // namespace
}  // namespace kestrel::mavlink
