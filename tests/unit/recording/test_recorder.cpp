// The recorder without DDS: messages pushed from several threads, written in order per channel,
// stamped from their header, chunked by time so a running recording is already on disk, split by
// size, and a full queue counted instead of blocking.
#include "kestrel/recording/recorder.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <thread>

#include "kestrel/recording/mcap_reader.hpp"
#include "test_files.hpp"

namespace kestrel::recording {
namespace {

// A CDR message whose first field is a std_msgs/Header: encapsulation, sec, nanosec, then `extra`.
std::vector<uint8_t> stamped(int32_t sec, uint32_t nanosec, uint32_t extra, bool little = true) {
  test::Bytes b;
  b.u8(0).u8(little ? 1 : 0).u16(0);
  auto put32 = [&](uint32_t v) {
    if (little) {
      b.u32(v);
    } else {
      for (int i = 3; i >= 0; --i) b.u8(static_cast<uint8_t>(v >> (8 * i)));
    }
  };
  put32(static_cast<uint32_t>(sec));
  put32(nanosec);
  put32(extra);
  return b.b;
}

RecorderChannel channel(const std::string& topic, bool stamp_in_header = true) {
  return {topic, {"a/msg/B", "ros2msg", "int32 x\n"}, {{"offered_qos_profiles", "- depth: 1\n"}}, stamp_in_header};
}

std::map<std::string, std::vector<McapMessageView>> by_topic(const McapReader& r, std::vector<std::vector<uint8_t>>* keep) {
  std::map<std::string, std::vector<McapMessageView>> out;
  keep->clear();
  keep->reserve(100000);
  r.read_messages({}, [&](const McapMessageView& m) {
    keep->emplace_back(m.data, m.data + m.size);
    McapMessageView v = m;
    v.data = keep->back().data();
    out[r.channels().at(m.channel_id).topic].push_back(v);
    return true;
  });
  return out;
}

TEST(Recorder, EveryPushedMessageIsWrittenInOrderWithHeaderStampAsPublishTime) {
  const std::string path = test::fresh_dir("rec_order") + "/r.mcap";
  RecorderOptions o;
  o.path = path;
  o.writer.chunk_size = 8 * 1024;
  Recorder rec(o);
  const int a = rec.add_channel(channel("/uav1/a"));
  const int b = rec.add_channel(channel("/uav1/b", false));
  const int unused = rec.add_channel(channel("/uav1/unused"));
  auto publisher = [&](int ch, uint32_t n, bool little) {
    for (uint32_t i = 0; i < n; ++i) {
      rec.push(ch, stamped(100 + static_cast<int32_t>(i), 7, i, little), 5'000'000'000 + i, 3'000'000'000 + i);
    }
  };
  std::thread t1(publisher, a, 3000, true), t2(publisher, b, 2000, false);
  t1.join();
  t2.join();
  const RecorderStats s = rec.stop();
  ASSERT_TRUE(s.failure.empty()) << s.failure;
  EXPECT_EQ(s.channels[a].received, 3000u);
  EXPECT_EQ(s.channels[a].written, 3000u);
  EXPECT_EQ(s.channels[b].written, 2000u);
  EXPECT_EQ(s.channels[unused].written, 0u);
  EXPECT_EQ(s.channels[a].bytes, 3000u * 16);

  McapReader r(path);
  ASSERT_TRUE(r.indexed()) << r.summary_problem();
  EXPECT_EQ(r.header().profile, "ros2");
  EXPECT_EQ(r.channels().size(), 2u);  // a channel joins the file with its first message
  std::vector<std::vector<uint8_t>> keep;
  const auto topics = by_topic(r, &keep);
  ASSERT_EQ(topics.at("/uav1/a").size(), 3000u);
  ASSERT_EQ(topics.at("/uav1/b").size(), 2000u);
  for (uint32_t i = 0; i < 3000; ++i) {
    const McapMessageView& m = topics.at("/uav1/a")[i];
    EXPECT_EQ(m.sequence, i);
    EXPECT_EQ(m.log_time, 5'000'000'000ull + i);
    EXPECT_EQ(m.publish_time, (100ull + i) * 1'000'000'000ull + 7);  // the header stamp
    EXPECT_EQ(std::vector<uint8_t>(m.data, m.data + m.size), stamped(100 + static_cast<int32_t>(i), 7, i));
  }
  for (uint32_t i = 0; i < 2000; ++i) {
    EXPECT_EQ(topics.at("/uav1/b")[i].publish_time, 3'000'000'000ull + i);  // no header: the source time
  }
  EXPECT_EQ(r.channels().begin()->second.metadata.at("offered_qos_profiles"), "- depth: 1\n");
}

TEST(Recorder, BigEndianHeaderStampIsReadInItsByteOrder) {
  const std::string path = test::fresh_dir("rec_be") + "/r.mcap";
  RecorderOptions o;
  o.path = path;
  Recorder rec(o);
  const int a = rec.add_channel(channel("/a"));
  rec.push(a, stamped(12, 34, 0, false), 99, 98);
  rec.push(a, stamped(-1, 0, 0), 100, 97);  // a negative stamp is no stamp: the source time
  rec.stop();
  McapReader r(path);
  std::vector<uint64_t> publish;
  r.read_messages({}, [&](const McapMessageView& m) {
    publish.push_back(m.publish_time);
    return true;
  });
  EXPECT_EQ(publish, (std::vector<uint64_t>{12'000'000'034ull, 97ull}));
}

TEST(Recorder, AChunkIsOnDiskOnceItsFirstMessageIsChunkDurationOld) {
  const std::string path = test::fresh_dir("rec_time") + "/r.mcap";
  RecorderOptions o;
  o.path = path;
  o.chunk_duration_s = 0.05;
  Recorder rec(o);
  const int a = rec.add_channel(channel("/a"));
  rec.push(a, stamped(1, 2, 3), 10, 10);
  // Wait for the condition (the chunk written while recording goes on), not for a time.
  std::size_t messages = 0;
  for (int i = 0; i < 3000 && messages == 0; ++i) {  // up to 30 s: the writer thread runs niced
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
    McapReader r(path);  // no summary yet: scanned
    EXPECT_FALSE(r.indexed());
    messages = r.statistics().message_count;
  }
  EXPECT_EQ(messages, 1u);
  EXPECT_EQ(rec.stats().channels[a].written, 1u);
  rec.stop();
  EXPECT_TRUE(McapReader(path).indexed());
}

TEST(Recorder, SplitsBySizeIntoCompleteFiles) {
  const std::string dir = test::fresh_dir("rec_split");
  RecorderOptions o;
  o.path = dir + "/flight.mcap";
  o.writer.compression = Compression::None;  // the split size is on disk, after compression
  o.writer.chunk_size = 16 * 1024;
  o.split_size_bytes = 64 * 1024;
  Recorder rec(o);
  const int a = rec.add_channel(channel("/a"));
  std::vector<uint8_t> big = stamped(1, 0, 0);
  big.resize(1000, 0x11);
  for (int i = 0; i < 400; ++i) rec.push(a, std::vector<uint8_t>(big), 1000 + i, 1000 + i);
  const RecorderStats s = rec.stop();
  ASSERT_GE(s.files.size(), 5u) << s.failure;
  EXPECT_EQ(s.files[0], dir + "/flight_0.mcap");
  EXPECT_TRUE(s.failure.empty()) << s.failure;
  uint64_t total = 0;
  uint64_t previous_end = 0;
  for (const auto& f : s.files) {
    McapReader r(f);
    ASSERT_TRUE(r.indexed()) << f << ": " << r.summary_problem();
    EXPECT_EQ(r.channels().size(), 1u) << f;
    EXPECT_LE(r.file_size(), 64u * 1024 + 20 * 1024) << f;
    EXPECT_GT(r.statistics().message_start_time, previous_end) << f;
    previous_end = r.statistics().message_end_time;
    total += r.statistics().message_count;
  }
  EXPECT_EQ(total, 400u);
  EXPECT_EQ(s.channels[a].written, 400u);
}

TEST(Recorder, SplitsByDurationOfLogTime) {
  const std::string dir = test::fresh_dir("rec_split_time");
  RecorderOptions o;
  o.path = dir + "/flight.mcap";
  o.split_duration_s = 1.0;
  Recorder rec(o);
  const int a = rec.add_channel(channel("/a"));
  // 35 messages 100 ms apart: log times 0 .. 3.4 s -> files [0, 1), [1, 2), [2, 3), [3, 3.4].
  for (int i = 0; i < 35; ++i) rec.push(a, stamped(1, 0, 0), 5'000'000'000 + i * 100'000'000LL, 1);
  const RecorderStats s = rec.stop();
  ASSERT_EQ(s.files.size(), 4u);
  std::vector<uint64_t> counts;
  for (const auto& f : s.files) {
    McapReader r(f);
    ASSERT_TRUE(r.indexed()) << f;
    counts.push_back(r.statistics().message_count);
    EXPECT_LT(r.statistics().message_end_time - r.statistics().message_start_time, 1'000'000'000u) << f;
  }
  EXPECT_EQ(counts, (std::vector<uint64_t>{10, 10, 10, 5}));
}

TEST(Recorder, AFullQueueDropsAndCountsInsteadOfWaiting) {
  const std::string path = test::fresh_dir("rec_queue") + "/r.mcap";
  RecorderOptions o;
  o.path = path;
  o.max_queue_bytes = 10;  // smaller than any message: every push is refused
  Recorder rec(o);
  const int a = rec.add_channel(channel("/a"));
  for (int i = 0; i < 50; ++i) EXPECT_FALSE(rec.push(a, stamped(1, 0, 0), i, i));
  const RecorderStats s = rec.stop();
  EXPECT_EQ(s.channels[a].received, 50u);
  EXPECT_EQ(s.channels[a].dropped_queue, 50u);
  EXPECT_EQ(s.channels[a].written, 0u);
  EXPECT_FALSE(rec.push(a, stamped(1, 0, 0), 1, 1));  // after stop
  EXPECT_EQ(rec.stats().channels[a].dropped_stopped, 1u);
}

}  // namespace
}  // namespace kestrel::recording
