// Every message through encode -> frame -> parser -> decode, field by field; extension fields
// zero-filled from short payloads; field values at their byte offsets for a hand-checked few.
#include "kestrel/mavlink/messages.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "kestrel/mavlink/enums.hpp"
#include "kestrel/mavlink/parser.hpp"
#include "sample_messages.hpp"

namespace kestrel::mavlink {
namespace {

template <class M>
Frame through_parser(const M& m, Sender& sender) {
  const auto encoded = sender.encode(m);
  Parser parser;
  parser.push(encoded.data(), encoded.size);
  Frame frame;
  EXPECT_TRUE(parser.next(frame)) << M::kName;
  EXPECT_EQ(parser.counters().frames_ok, 1u);
  EXPECT_EQ(parser.counters().bytes_dropped, 0u);
  return frame;
}

TEST(Messages, RoundTripEveryMessage) {
  Sender sender(3, 191);
  testing::for_each_message_type([&](auto m0) {
    using M = decltype(m0);
    for (std::uint64_t seed = 1; seed <= 20; ++seed) {
      const M m = testing::filled<M>(seed * 1000 + M::kMessageId);
      const Frame frame = through_parser(m, sender);
      EXPECT_EQ(frame.message_id, M::kMessageId);
      EXPECT_EQ(frame.payload_length, M::kLength) << M::kName;  // last field non-zero: nothing cut
      const auto decoded = decode<M>(frame);
      ASSERT_TRUE(decoded.has_value()) << M::kName;
      ASSERT_EQ(testing::fields_text(*decoded), testing::fields_text(m)) << M::kName << " seed " << seed;
    }
  });
}

// visit() binds each wire name to a member; members are declared in wire order, so a visit
// that binds a name to the wrong member (v("vx", m.vy)) shows as addresses out of order.
struct AddressRecorder {
  std::vector<const void*> addresses;
  std::size_t bytes = 0;
  template <class T>
  void operator()(const char*, const T& field) {
    addresses.push_back(&field);
    bytes += sizeof(T);
  }
};

TEST(Messages, VisitFollowsTheDeclarationOrderAndCoversEveryByte) {
  testing::for_each_message_type([](auto m) {
    using M = decltype(m);
    AddressRecorder r;
    M::visit(m, r);
    for (std::size_t i = 1; i < r.addresses.size(); ++i) {
      EXPECT_LT(r.addresses[i - 1], r.addresses[i]) << M::kName << " field " << i;
    }
    EXPECT_EQ(r.bytes, M::kLength) << M::kName;
  });
}

TEST(Messages, DecodeOfAnotherMessageIsEmpty) {
  Sender sender(1, 1);
  const Frame frame = through_parser(Heartbeat{}, sender);
  EXPECT_FALSE(decode<CommandLong>(frame).has_value());
  EXPECT_TRUE(decode<Heartbeat>(frame).has_value());
}

TEST(Messages, MissingExtensionsReadAsZero) {
  // ODOMETRY with its extensions zero travels without them (230 bytes) and decodes with zeros.
  auto odom = testing::filled<Odometry>(5);
  odom.reset_counter = 0;
  odom.estimator_type = 0;
  odom.quality = 0;
  Sender sender(1, 1);
  const Frame frame = through_parser(odom, sender);
  EXPECT_EQ(frame.payload_length, Odometry::kBaseLength);
  EXPECT_EQ(testing::fields_text(*decode<Odometry>(frame)), testing::fields_text(odom));
  // A v1 COMMAND_ACK has only the 3 base bytes; its extensions decode as zero.
  CommandAck ack;
  ack.command = mav_cmd::kNavTakeoff;
  ack.result = mav_result::kAccepted;
  std::array<std::uint8_t, CommandAck::kLength> payload{};
  ack.encode(payload.data());
  const auto v1 = encode_frame_v1({0, 1, 1, CommandAck::kMessageId}, CommandAck::kCrcExtra, payload.data(),
                                  CommandAck::kBaseLength);
  Parser parser;
  parser.push(v1.data(), v1.size);
  Frame f;
  ASSERT_TRUE(parser.next(f));
  EXPECT_EQ(f.version, 1);
  const auto back = decode<CommandAck>(f);
  EXPECT_EQ(back->command, 22);
  EXPECT_EQ(back->progress, 0);
  EXPECT_EQ(back->result_param2, 0);
}

TEST(Messages, FieldOffsetsByHand) {
  // COMMAND_LONG: param1..7 at 0..27, command at 28, target_system 30, component 31, confirmation 32.
  CommandLong c;
  c.param1 = 1.0F;  // 0x3F800000
  c.param7 = -2.0F;  // 0xC0000000
  c.command = mav_cmd::kComponentArmDisarm;  // 400 = 0x0190
  c.target_system = 1;
  c.target_component = 1;
  c.confirmation = 2;
  std::array<std::uint8_t, CommandLong::kLength> p{};
  c.encode(p.data());
  EXPECT_EQ(p[0], 0x00);
  EXPECT_EQ(p[3], 0x3F);
  EXPECT_EQ(p[2], 0x80);
  EXPECT_EQ(p[27], 0xC0);
  EXPECT_EQ(p[28], 0x90);
  EXPECT_EQ(p[29], 0x01);
  EXPECT_EQ(p[30], 1);
  EXPECT_EQ(p[31], 1);
  EXPECT_EQ(p[32], 2);
  // COMMAND_ACK extensions keep definition order: progress 3, result_param2 4..7 (LE), targets 8, 9.
  CommandAck a;
  a.command = 400;
  a.result = mav_result::kInProgress;
  a.progress = 50;
  a.result_param2 = -2;  // 0xFFFFFFFE
  a.target_system = 255;
  a.target_component = 190;
  std::array<std::uint8_t, CommandAck::kLength> q{};
  a.encode(q.data());
  const std::array<std::uint8_t, 10> expected = {0x90, 0x01, 5, 50, 0xFE, 0xFF, 0xFF, 0xFF, 255, 190};
  EXPECT_EQ(q, expected);
  // TIMESYNC int64 little-endian.
  Timesync t;
  t.tc1 = -1;
  t.ts1 = 0x0102030405060708LL;
  std::array<std::uint8_t, Timesync::kLength> r{};
  t.encode(r.data());
  for (int i = 0; i < 8; ++i) EXPECT_EQ(r[i], 0xFF);
  for (int i = 0; i < 8; ++i) EXPECT_EQ(r[8 + i], 8 - i);
}

TEST(Messages, NanSurvivesTheRoundTrip) {
  // PX4 reads NaN in a setpoint field as "not set".
  SetPositionTargetLocalNed sp;
  sp.yaw = std::numeric_limits<float>::quiet_NaN();
  sp.x = 1.5F;
  sp.type_mask = position_target_typemask::kYawRateIgnore;
  Sender sender(1, 1);
  const auto back = decode<SetPositionTargetLocalNed>(through_parser(sp, sender));
  EXPECT_TRUE(std::isnan(back->yaw));
  EXPECT_EQ(back->x, 1.5F);
  EXPECT_EQ(back->coordinate_frame, mav_frame::kLocalNed);
}

TEST(Messages, StatustextHelpers) {
  Statustext s;
  s.set_text("takeoff detected");
  EXPECT_EQ(s.text_string(), "takeoff detected");
  EXPECT_EQ(s.text[16], '\0');
  const std::string long_text(80, 'x');
  s.set_text(long_text);
  EXPECT_EQ(s.text_string(), std::string(50, 'x'));  // cut at 50, no terminator on the wire
  Sender sender(1, 1);
  EXPECT_EQ(decode<Statustext>(through_parser(s, sender))->text_string(), std::string(50, 'x'));
}

TEST(Messages, UnknownIdsHaveNoInfo) {
  EXPECT_EQ(find_message_info(2), nullptr);
  EXPECT_EQ(find_message_info(0xFFFFFF), nullptr);
  ASSERT_NE(find_message_info(331), nullptr);
  EXPECT_EQ(find_message_info(331)->crc_extra, 91);
}

}  // namespace
}  // namespace kestrel::mavlink
