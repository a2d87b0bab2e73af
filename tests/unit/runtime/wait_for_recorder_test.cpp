// A node made with wait_for_recorder_s waits, when it is created, until it knows every reader a
// recorder announced, so the first sample of a writer made afterwards reaches the recorder.
#include <gtest/gtest.h>

#include <atomic>
#include <mutex>
#include <thread>

#include "kestrel/runtime/node.hpp"
#include "test_nodes.hpp"
#include "kestrel/runtime/pubsub.hpp"
#include "kestrel/runtime/raw_endpoint.hpp"
#include "nav_msgs/msg/Odometry.h"

using namespace kestrel::runtime;

namespace {

using test::wait_for;

NodeOptions options(const std::string& name) {
  NodeOptions o = test::node_options(name, 104, "wait");
  o.dds_profile = "udp";  // one participant per node: the recorder's readers all on the main one
  return o;
}

}  // namespace

TEST(WaitForRecorder, NodeIsReadyOnlyOnceItKnowsTheRecordersReaders) {
  NodeOptions ro = options("record");
  ro.properties = {{kRecorderProperty, "test"}, {std::string(kRecorderReadersProperty) + "kestrel", "2"}};
  Node recorder(ro);
  std::mutex mutex;
  std::vector<std::string> got;
  std::atomic<bool> readers_made{false};
  std::atomic<bool> ready_before_readers{false};
  std::vector<std::shared_ptr<RawReader>> readers;

  std::thread publisher([&] {
    NodeOptions o = options("pub");
    o.wait_for_recorder_s = 20.0;
    Node node(o);
    if (!readers_made) ready_before_readers = true;
    Publisher<nav_msgs::msg::Odometry> pub(node, kestrel::topics::odometry);
    nav_msgs::msg::Odometry m;
    m.child_frame_id("first");
    pub.publish(m);  // the very first sample, with no wait for matching here
    // Keep the writer alive until it arrived (or give up after 10 s: the test then fails below).
    for (int i = 0; i < 1000; ++i) {
      {
        std::lock_guard<std::mutex> lock(mutex);
        if (!got.empty()) break;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
  });
  std::this_thread::sleep_for(std::chrono::milliseconds(800));  // let it wait (were it not waiting, it would be ready now)
  auto add_reader = [&](const TopicInfo& t) {
    readers.push_back(make_raw_reader(recorder, t, [&](std::vector<uint8_t>&& cdr, const SampleMeta&) {
      std::lock_guard<std::mutex> lock(mutex);
      got.emplace_back(cdr.begin(), cdr.end());
    }));
  };
  add_reader(kestrel::topics::odometry.info);
  std::this_thread::sleep_for(std::chrono::milliseconds(300));  // one reader known is not enough
  readers_made = true;  // set before the second exists: the node cannot know it any earlier
  add_reader(kestrel::topics::planner_goal.info);
  publisher.join();
  EXPECT_FALSE(ready_before_readers);
  std::lock_guard<std::mutex> lock(mutex);
  ASSERT_EQ(got.size(), 1u);  // the first sample arrived
  EXPECT_NE(got[0].find("first"), std::string::npos);
}

TEST(WaitForRecorder, WithoutARecorderTheNodeGoesOnAfterTheTimeout) {
  NodeOptions o = options("alone");
  o.vehicle += "_alone";
  o.domain_id = 105;
  o.wait_for_recorder_s = 0.3;
  const auto t0 = std::chrono::steady_clock::now();
  Node node(o);
  EXPECT_GE(std::chrono::steady_clock::now() - t0, std::chrono::milliseconds(300));
  EXPECT_EQ(parse_wait_for_recorder("true"), 10.0);
  EXPECT_EQ(parse_wait_for_recorder("false"), 0.0);
  EXPECT_EQ(parse_wait_for_recorder(""), 0.0);
  EXPECT_EQ(parse_wait_for_recorder("2.5"), 2.5);
  EXPECT_THROW(parse_wait_for_recorder("soon"), StartupError);
}
