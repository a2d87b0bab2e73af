// The streaming parser: chunking, resynchronisation after garbage / corrupt CRC / truncated
// frames with exact counter values, unknown, signed and v1 frames, datagram ends, sequence gaps.
#include "kestrel/mavlink/parser.hpp"

#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "kestrel/mavlink/crc.hpp"
#include "kestrel/mavlink/enums.hpp"
#include "kestrel/mavlink/messages.hpp"
#include "sample_messages.hpp"

namespace kestrel::mavlink {
namespace {

using Bytes = std::vector<std::uint8_t>;

Bytes bytes(const EncodedFrame& f) { return {f.data(), f.data() + f.size}; }

void append(Bytes& out, const Bytes& more) { out.insert(out.end(), more.begin(), more.end()); }

bool has_start_byte(const Bytes& b, std::size_t from = 0, std::size_t to = SIZE_MAX) {
  for (std::size_t i = from; i < std::min(to, b.size()); ++i)
    if (b[i] == kStxV2 || b[i] == kStxV1) return true;
  return false;
}

// A heartbeat whose frame holds no byte 0xFD/0xFE after its start byte, so a resynchronising
// parser walks over its remains byte by byte (exact counts depend on that).
Bytes clean_heartbeat(Sender& sender, std::uint32_t custom_mode = 0x00060000) {
  for (;;) {
    Heartbeat hb;
    hb.custom_mode = custom_mode;
    hb.type = mav_type::kQuadrotor;
    hb.autopilot = mav_autopilot::kPx4;
    hb.base_mode = mav_mode_flag::kCustomModeEnabled;
    Bytes b = bytes(sender.encode(hb));
    if (!has_start_byte(b, 1)) return b;
  }
}

// Random bytes with no start byte among them.
Bytes clean_garbage(std::mt19937& rng, std::size_t n) {
  Bytes g(n);
  for (auto& b : g) {
    do b = static_cast<std::uint8_t>(rng()); while (b == kStxV2 || b == kStxV1);
  }
  return g;
}

struct Result {
  std::vector<Frame> frames;
  ParserCounters counters;
  std::size_t pending = 0;
};

// Feeds the stream in chunks of the given sizes (cycled) and drains after each.
Result parse(const Bytes& stream, const std::vector<std::size_t>& chunks = {SIZE_MAX}) {
  Parser parser;
  Result r;
  std::size_t i = 0, k = 0;
  Frame f;
  while (i < stream.size()) {
    const std::size_t n = std::min(chunks[k++ % chunks.size()], stream.size() - i);
    parser.push(stream.data() + i, n);
    i += n;
    while (parser.next(f)) r.frames.push_back(f);
  }
  r.counters = parser.counters();
  r.pending = parser.pending_bytes();
  return r;
}

// A mixed stream: every message type, several times, from one sender.
Bytes mixed_stream(Sender& sender, int rounds, std::vector<Bytes>* frames = nullptr) {
  Bytes out;
  for (int r = 0; r < rounds; ++r) {
    testing::for_each_message_type([&](auto m0) {
      using M = decltype(m0);
      const Bytes b = bytes(sender.encode(testing::filled<M>(r * 100 + M::kMessageId)));
      if (frames) frames->push_back(b);
      append(out, b);
    });
  }
  return out;
}

Bytes frame_bytes(const Frame& f) {  // re-encoded, to compare frames by their bytes
  const MessageInfo* info = find_message_info(f.message_id);
  return bytes(encode_frame_v2({f.sequence, f.system_id, f.component_id, f.message_id}, info->crc_extra,
                               f.payload.data(), f.payload_length));
}

TEST(Parser, AnyChunkingGivesTheSameFrames) {
  Sender sender(1, 1);
  std::vector<Bytes> sent;
  const Bytes stream = mixed_stream(sender, 4, &sent);
  for (const auto& chunks : std::vector<std::vector<std::size_t>>{{SIZE_MAX}, {1}, {2}, {3, 7, 1}, {64}, {279, 1}}) {
    const Result r = parse(stream, chunks);
    ASSERT_EQ(r.frames.size(), sent.size());
    for (std::size_t i = 0; i < sent.size(); ++i) ASSERT_EQ(frame_bytes(r.frames[i]), sent[i]) << i;
    EXPECT_EQ(r.counters.frames_ok, sent.size());
    EXPECT_EQ(r.counters.bytes_received, stream.size());
    EXPECT_EQ(r.counters.bytes_dropped, 0u);
    EXPECT_EQ(r.counters.bad_crc, 0u);
    EXPECT_EQ(r.counters.frames_lost, 0u);
    EXPECT_EQ(r.pending, 0u);
  }
}

TEST(Parser, GarbageBetweenFramesIsDroppedExactly) {
  std::mt19937 rng(11);
  Sender sender(1, 1);
  Bytes stream;
  std::size_t garbage = 0;
  for (int i = 0; i < 50; ++i) {
    const Bytes g = clean_garbage(rng, rng() % 40);
    garbage += g.size();
    append(stream, g);
    append(stream, clean_heartbeat(sender));
  }
  const Result r = parse(stream, {5});
  EXPECT_EQ(r.frames.size(), 50u);
  EXPECT_EQ(r.counters.bytes_dropped, garbage);
  EXPECT_EQ(r.counters.bad_crc + r.counters.unknown_message + r.counters.bad_incompat_flags, 0u);
}

TEST(Parser, CorruptPayloadCostsOneFrame) {
  Sender sender(1, 1);
  const Bytes a = clean_heartbeat(sender), b = clean_heartbeat(sender), c = clean_heartbeat(sender);
  Bytes bad = b;
  bad[12] ^= 0x01;  // a payload byte; CRC now wrong
  ASSERT_FALSE(has_start_byte(bad, 1));
  Bytes stream = a;
  append(stream, bad);
  append(stream, c);
  const Result r = parse(stream);
  ASSERT_EQ(r.frames.size(), 2u);
  EXPECT_EQ(r.frames[0].sequence, 0);
  EXPECT_EQ(r.frames[1].sequence, 2);
  EXPECT_EQ(r.counters.bad_crc, 1u);
  EXPECT_EQ(r.counters.bytes_dropped, bad.size());  // its start byte, then its remains as garbage
  EXPECT_EQ(r.counters.frames_lost, 1u);            // sequence 1 never arrived intact
}

TEST(Parser, CorruptChecksumCostsOneFrame) {
  Sender sender(1, 1);
  const Bytes a = clean_heartbeat(sender), c = clean_heartbeat(sender);
  Bytes bad = a;
  bad[bad.size() - 1] ^= 0x10;
  ASSERT_FALSE(has_start_byte(bad, 1));
  Bytes stream = bad;
  append(stream, c);
  const Result r = parse(stream, {1});
  ASSERT_EQ(r.frames.size(), 1u);
  EXPECT_EQ(r.counters.bad_crc, 1u);
  EXPECT_EQ(r.counters.bytes_dropped, bad.size());
}

TEST(Parser, TruncatedFrameThenGoodFrames) {
  // ODOMETRY cut after 20 bytes: its header claims 245 bytes, so the parser reads on into the
  // heartbeats behind it, finds the CRC wrong, drops the start byte and resynchronises.
  Sender sender(1, 1);
  Bytes odom = bytes(sender.encode(testing::filled<Odometry>(3)));
  odom.resize(20);
  ASSERT_FALSE(has_start_byte(odom, 1));
  Bytes stream = odom;
  for (int i = 0; i < 20; ++i) append(stream, clean_heartbeat(sender));
  const Result r = parse(stream, {7});
  EXPECT_EQ(r.frames.size(), 20u);
  EXPECT_EQ(r.counters.bad_crc, 1u);
  EXPECT_EQ(r.counters.bytes_dropped, 20u);
  EXPECT_EQ(r.pending, 0u);
}

TEST(Parser, RandomGarbageWithStartBytesNeverLosesRealFrames) {
  for (unsigned seed = 1; seed <= 20; ++seed) {
    std::mt19937 rng(seed);
    Sender sender(7, 1);
    Bytes stream;
    std::vector<Bytes> sent;
    std::size_t frame_bytes_total = 0;
    for (int i = 0; i < 60; ++i) {
      Bytes g(rng() % 80);
      for (auto& b : g) b = static_cast<std::uint8_t>(rng() % 4 == 0 ? (rng() % 2 ? kStxV2 : kStxV1) : rng());
      append(stream, g);
      testing::for_each_message_type([&](auto m0) {
        using M = decltype(m0);
        if (rng() % 13 != 0) return;
        const Bytes b = bytes(sender.encode(testing::filled<M>(rng())));
        sent.push_back(b);
        frame_bytes_total += b.size();
        append(stream, b);
      });
    }
    Parser parser;
    parser.push(stream.data(), stream.size());
    parser.end_of_datagram();  // nothing more comes: no false start may wait for more bytes
    std::vector<Bytes> got;
    Frame f;
    while (parser.next(f)) got.push_back(frame_bytes(f));
    ASSERT_EQ(got, sent) << "seed " << seed;
    const auto& c = parser.counters();
    EXPECT_EQ(parser.pending_bytes(), 0u);
    // Every byte is accounted for. (Garbage this full of start bytes does now and then look
    // like an unknown message's frame between two start bytes: skipped, never a real frame.)
    EXPECT_EQ(c.frames_ok, sent.size());
    EXPECT_EQ(c.unsupported_signed, 0u);
    EXPECT_EQ(c.bytes_received, frame_bytes_total + c.bytes_dropped + c.bytes_skipped) << "seed " << seed;
  }
}

TEST(Parser, PureNoiseNeitherThrowsNorGrows) {
  std::mt19937 rng(99);
  Parser parser;
  Frame f;
  std::size_t max_pending = 0;
  EXPECT_NO_THROW({
    for (int chunk = 0; chunk < 2000; ++chunk) {
      Bytes g(rng() % 600);
      for (auto& b : g) b = static_cast<std::uint8_t>(rng());
      parser.push(g.data(), g.size());
      while (parser.next(f)) {
      }
      max_pending = std::max(max_pending, parser.pending_bytes());
    }
  });
  // A candidate never needs more than one maximal frame plus the lookahead byte.
  EXPECT_LE(max_pending, kMaxFrameLength + 1);
  EXPECT_GT(parser.counters().bytes_dropped, 0u);
}

TEST(Parser, MavlinkV1HeartbeatIsDecoded) {
  std::array<std::uint8_t, Heartbeat::kLength> payload{};
  Heartbeat hb;
  hb.type = mav_type::kQuadrotor;
  hb.autopilot = mav_autopilot::kArdupilotmega;
  hb.custom_mode = 4;  // GUIDED
  hb.encode(payload.data());
  const Bytes v1 = bytes(encode_frame_v1({9, 1, 1, 0}, Heartbeat::kCrcExtra, payload.data(), payload.size()));
  Sender sender(1, 1);
  Bytes stream = v1;
  append(stream, clean_heartbeat(sender));
  const Result r = parse(stream);
  ASSERT_EQ(r.frames.size(), 2u);
  EXPECT_EQ(r.frames[0].version, 1);
  EXPECT_EQ(r.frames[0].sequence, 9);
  EXPECT_EQ(decode<Heartbeat>(r.frames[0])->custom_mode, 4u);
  EXPECT_EQ(r.frames[1].version, 2);
  EXPECT_EQ(r.counters.frames_v1, 1u);
  EXPECT_EQ(r.counters.frames_ok, 2u);
}

TEST(Parser, ZeroLengthPayloadIsZeroFilled) {
  // node-mavlink 2.3.0 sends an all-zero payload with length 0; the spec's minimum is 1.
  // Either way the message decodes as all zeros.
  const Bytes frame = bytes(encode_frame_v2({0, 1, 1, ExtendedSysState::kMessageId}, ExtendedSysState::kCrcExtra,
                                            nullptr, 0));
  ASSERT_EQ(frame[1], 0);
  const Result r = parse(frame);
  ASSERT_EQ(r.frames.size(), 1u);
  EXPECT_EQ(r.frames[0].payload_length, 0);
  const auto state = decode<ExtendedSysState>(r.frames[0]);
  EXPECT_EQ(state->landed_state, 0);
  EXPECT_EQ(state->vtol_state, 0);
}

// A v2 frame of a message this library doesn't know (SYSTEM_TIME, id 2, CRC_EXTRA 137).
Bytes unknown_frame(std::uint8_t seq) {
  const std::uint8_t payload[12] = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12};
  return bytes(encode_frame_v2({seq, 1, 1, 2}, 137, payload, sizeof payload));
}

TEST(Parser, UnknownMessageFollowedByAFrameIsSkippedWhole) {
  Sender sender(1, 1);
  const Bytes unknown = unknown_frame(0);
  ASSERT_FALSE(has_start_byte(unknown, 1));
  Bytes stream = unknown;
  append(stream, clean_heartbeat(sender));
  const Result r = parse(stream, {1});
  EXPECT_EQ(r.frames.size(), 1u);
  EXPECT_EQ(r.counters.unknown_message, 1u);
  EXPECT_EQ(r.counters.bytes_skipped, unknown.size());
  EXPECT_EQ(r.counters.bytes_dropped, 0u);
}

TEST(Parser, UnknownMessageFollowedByGarbageIsGarbage) {
  std::mt19937 rng(5);
  Sender sender(1, 1);
  const Bytes unknown = unknown_frame(0);
  const Bytes garbage = clean_garbage(rng, 30);
  Bytes stream = unknown;
  append(stream, garbage);
  append(stream, clean_heartbeat(sender));
  const Result r = parse(stream);
  EXPECT_EQ(r.frames.size(), 1u);
  EXPECT_EQ(r.counters.unknown_message, 0u);
  EXPECT_EQ(r.counters.bytes_dropped, unknown.size() + garbage.size());
}

TEST(Parser, UnknownMessageEndingADatagramIsSkippedAtOnce) {
  Parser parser;
  const Bytes unknown = unknown_frame(0);
  parser.push(unknown.data(), unknown.size());
  Frame f;
  EXPECT_FALSE(parser.next(f));
  EXPECT_EQ(parser.pending_bytes(), unknown.size());  // a stream can't tell yet
  parser.end_of_datagram();
  EXPECT_FALSE(parser.next(f));
  EXPECT_EQ(parser.pending_bytes(), 0u);
  EXPECT_EQ(parser.counters().unknown_message, 1u);
  EXPECT_EQ(parser.counters().bytes_dropped, 0u);
}

TEST(Parser, SignedFramesAreCountedAndSkipped) {
  Sender sender(1, 1);
  Bytes signed_frame = clean_heartbeat(sender);
  signed_frame[2] = kIncompatFlagSigned;
  const std::uint16_t crc = crc_accumulate(Heartbeat::kCrcExtra, crc16_mcrf4xx(signed_frame.data() + 1, 9 + 9));
  signed_frame[19] = static_cast<std::uint8_t>(crc & 0xFF);
  signed_frame[20] = static_cast<std::uint8_t>(crc >> 8);
  for (int i = 0; i < 13; ++i) signed_frame.push_back(static_cast<std::uint8_t>(0x10 + i));  // link id, time, sig
  ASSERT_FALSE(has_start_byte(signed_frame, 1));
  Bytes stream = signed_frame;
  append(stream, clean_heartbeat(sender));
  const Result r = parse(stream, {4});
  ASSERT_EQ(r.frames.size(), 1u);
  EXPECT_EQ(r.frames[0].sequence, 1);
  EXPECT_EQ(r.counters.unsupported_signed, 1u);
  EXPECT_EQ(r.counters.bytes_dropped, 0u);  // the 13 signature bytes belonged to the frame
  EXPECT_EQ(r.counters.frames_lost, 0u);
}

TEST(Parser, UnknownIncompatFlagsAreDiscarded) {
  Sender sender(1, 1);
  Bytes odd = clean_heartbeat(sender);
  odd[2] = 0x02;  // no such flag
  Bytes stream = odd;
  append(stream, clean_heartbeat(sender));
  const Result r = parse(stream);
  EXPECT_EQ(r.frames.size(), 1u);
  EXPECT_EQ(r.counters.bad_incompat_flags, 1u);
  EXPECT_EQ(r.counters.bytes_dropped, odd.size());
}

TEST(Parser, DatagramEndCutsOffATruncatedFrame) {
  Sender sender(1, 1);
  Bytes odom = bytes(sender.encode(testing::filled<Odometry>(8)));
  odom.resize(15);
  ASSERT_FALSE(has_start_byte(odom, 1));
  const Bytes hb = clean_heartbeat(sender);

  // As a byte stream the heartbeat waits behind the truncated frame's claimed 245 bytes ...
  {
    Parser parser;
    parser.push(odom.data(), odom.size());
    parser.push(hb.data(), hb.size());
    Frame f;
    EXPECT_FALSE(parser.next(f));
    EXPECT_EQ(parser.pending_bytes(), odom.size() + hb.size());
  }
  // ... as datagrams it comes out at once.
  Parser parser;
  parser.push(odom.data(), odom.size());
  parser.end_of_datagram();
  parser.push(hb.data(), hb.size());
  parser.end_of_datagram();
  Frame f;
  ASSERT_TRUE(parser.next(f));
  EXPECT_EQ(f.message_id, Heartbeat::kMessageId);
  EXPECT_FALSE(parser.next(f));
  EXPECT_EQ(parser.counters().incomplete, 1u);
  EXPECT_EQ(parser.counters().bytes_dropped, odom.size());
  EXPECT_EQ(parser.pending_bytes(), 0u);
}

TEST(Parser, SequenceGapsAreCountedPerSender) {
  Sender a(1, 1), b(2, 1);
  Bytes stream;
  for (int i = 0; i < 10; ++i) {
    const Bytes fa = bytes(a.encode(Heartbeat{}));
    if (i != 3 && i != 4) append(stream, fa);  // two of a's frames lost
    append(stream, bytes(b.encode(Heartbeat{})));
  }
  EXPECT_EQ(parse(stream).counters.frames_lost, 2u);
}

TEST(Parser, SequenceWrapAroundIsNotALoss) {
  Sender sender(1, 1);
  for (int i = 0; i < 250; ++i) sender.encode(Heartbeat{});
  std::vector<Bytes> frames;
  for (int i = 0; i < 12; ++i) frames.push_back(bytes(sender.encode(Heartbeat{})));  // 250 ... 255, 0 ... 5
  Bytes contiguous, gap;
  for (std::size_t i = 0; i < frames.size(); ++i) {
    append(contiguous, frames[i]);
    if (i < 5 || i > 7) append(gap, frames[i]);  // 255, 0 and 1 lost across the wrap
  }
  EXPECT_EQ(parse(contiguous).counters.frames_lost, 0u);
  EXPECT_EQ(parse(gap).counters.frames_lost, 3u);
}

TEST(Parser, DuplicateIsNotCountedAsLoss) {
  Sender sender(1, 1);
  const Bytes f0 = bytes(sender.encode(Heartbeat{})), f1 = bytes(sender.encode(Heartbeat{}));
  const Bytes f2 = bytes(sender.encode(Heartbeat{}));
  Bytes stream = f0;
  append(stream, f1);
  append(stream, f1);
  append(stream, f2);
  const Result r = parse(stream);
  EXPECT_EQ(r.frames.size(), 4u);
  EXPECT_EQ(r.counters.frames_lost, 0u);
}

}  // namespace
}  // namespace kestrel::mavlink
