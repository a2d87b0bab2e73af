// Publishers and subscribers between two nodes in one process, over real DDS (shared memory).
// Samples are sent one after the other has arrived (seen in the subscriber's callback or its
// node's topic counters), never after a sleep.
#include "kestrel/runtime/pubsub.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <set>
#include <thread>

#include "geometry_msgs/msg/PoseStamped.h"
#include "kestrel/runtime/component.hpp"
#include "kestrel_msgs/msg/Health.h"
#include "nav_msgs/msg/Odometry.h"
#include "test_nodes.hpp"

using namespace kestrel::runtime;

namespace {

NodeOptions options(const std::string& name) {
  NodeOptions o;
  o.component = name;
  o.domain_id = 101;
  o.vehicle = "test" + std::to_string(getpid());
  o.config_dir = KESTREL_SOURCE_DIR "/config";
  return o;
}

using kestrel::runtime::test::wait_for;

// Samples that have reached the node's subscription of `topic`, queued or dropped from its full
// queue (its health counters, cumulative).
uint64_t received(Node& node, const std::string& topic) {
  for (const auto& t : node.health().take_report(1.0).topics)
    if (t.topic == topic && !t.publish) return t.count + t.dropped;
  return 0;
}

}  // namespace

TEST(PubSub, LoopDeliveryRunsCallbacksOnTheSpinningThread) {
  Node a(options("pub_a")), b(options("sub_b"));
  Publisher<nav_msgs::msg::Odometry> pub(a, kestrel::topics::odometry);
  std::vector<double> xs;
  std::atomic<int> delivered{0};
  std::thread::id callback_thread;
  Subscriber<nav_msgs::msg::Odometry> sub(b, kestrel::topics::odometry, [&](const nav_msgs::msg::Odometry& m) {
    xs.push_back(m.pose().pose().position().x());
    callback_thread = std::this_thread::get_id();
    ++delivered;
    if (xs.size() == 3) b.request_stop(0);
  });
  ASSERT_TRUE(wait_for([&] { return pub.matched_subscribers() == 1 && sub.matched_publishers() == 1; }));
  std::thread sender([&] {
    for (int i = 1; i <= 3; ++i) {
      nav_msgs::msg::Odometry m;
      m.pose().pose().position().x(i);
      pub.publish(m);
      if (!wait_for([&] { return delivered >= i; })) return;  // the next once this one is delivered
    }
  });
  b.every(std::chrono::seconds(10), [&] { b.request_stop(1); });  // guard against a hang
  EXPECT_EQ(b.spin(), 0);
  sender.join();
  EXPECT_EQ(xs, (std::vector<double>{1, 2, 3}));
  EXPECT_EQ(callback_thread, std::this_thread::get_id());
}

TEST(PubSub, LatchedTopicReachesALateSubscriberAndLatestKeepsTheNewest) {
  Node a(options("goal_pub"));
  Publisher<geometry_msgs::msg::PoseStamped> pub(a, kestrel::topics::planner_goal);
  const int64_t before_ns = now_ns();
  geometry_msgs::msg::PoseStamped g;
  g.pose().position().x(5.0);
  pub.publish(g);
  g.pose().position().x(7.0);
  pub.publish(g);  // keep last 1: only this one is kept for late joiners
  Node b(options("goal_sub"));
  Latest<geometry_msgs::msg::PoseStamped> latest(b, kestrel::topics::planner_goal);
  ASSERT_TRUE(wait_for([&] { return latest.get() != nullptr; }));
  EXPECT_DOUBLE_EQ(latest.get()->pose().position().x(), 7.0);
  // Its age is the time since it arrived: not negative, and not more than since it was sent.
  const double age = latest.age_s(), since_sent = 1e-9 * static_cast<double>(now_ns() - before_ns);
  EXPECT_GE(age, 0.0);
  EXPECT_LE(age, since_sent);
}

TEST(PubSub, OverflowingTheLoopQueueDropsTheOldestAndCountsIt) {
  Node a(options("fast_pub")), b(options("slow_sub"));
  Publisher<nav_msgs::msg::Odometry> pub(a, kestrel::topics::odometry);
  std::vector<double> got;
  SubscriberOptions so;
  so.queue_depth = 2;
  Subscriber<nav_msgs::msg::Odometry> sub(
      b, kestrel::topics::odometry, [&](const nav_msgs::msg::Odometry& m) { got.push_back(m.pose().pose().position().x()); },
      so);
  ASSERT_TRUE(wait_for([&] { return pub.matched_subscribers() == 1 && sub.matched_publishers() == 1; }));
  for (int i = 1; i <= 5; ++i) {
    nav_msgs::msg::Odometry m;
    m.pose().pose().position().x(i);
    pub.publish(m);
    // Each arrives (in the loop queue: nobody spins yet) before the next is sent.
    ASSERT_TRUE(wait_for([&] { return received(b, "vehicle/odometry") == static_cast<uint64_t>(i); })) << i;
  }
  b.post([&] { b.request_stop(0); });
  b.spin();
  // The loop never ran while they arrived: only the newest two were waiting.
  EXPECT_EQ(got, (std::vector<double>{4, 5}));
  auto report = b.health().take_report(1.0);
  bool found = false;
  for (const auto& t : report.topics) {
    if (t.topic == "vehicle/odometry" && !t.publish) {
      found = true;
      EXPECT_EQ(t.dropped, 3u);
    }
  }
  EXPECT_TRUE(found);
}

TEST(PubSub, AKeyedTopicsLoopQueueKeepsEveryInstancesSample) {
  // Three components' health arrive while the loop is busy: all three are delivered (the QoS
  // keeps 1 per instance, and so must the loop queue, not 1 in all).
  NodeOptions wo = options("watcher2");
  wo.publish_health = false;
  wo.exclusive = false;
  Node w(wo);
  NodeOptions po = options("writer");
  po.publish_health = false;  // only the three samples below are on the topic
  Node pub_node(po);
  Publisher<kestrel_msgs::msg::Health> pub(pub_node, kestrel::topics::health);
  std::set<std::string> got;
  Subscriber<kestrel_msgs::msg::Health> sub(w, kestrel::topics::health,
                                            [&](const kestrel_msgs::msg::Health& h) { got.insert(h.component_name()); });
  ASSERT_TRUE(wait_for([&] { return pub.matched_subscribers() >= 1 && sub.matched_publishers() >= 1; }));
  for (const char* name : {"sim", "perception", "planner"}) {
    kestrel_msgs::msg::Health h;
    h.component_name(name);
    pub.publish(h);
  }
  // All three arrive (in the loop queue: nobody spins yet).
  ASSERT_TRUE(wait_for([&] { return received(w, "system/health") == 3; }));
  w.post([&] { w.request_stop(0); });
  w.spin();
  EXPECT_EQ(got.count("sim"), 1u);
  EXPECT_EQ(got.count("perception"), 1u);
  EXPECT_EQ(got.count("planner"), 1u);
}

TEST(PubSub, HealthIsPublishedKeyedByInstance) {
  Node a(options("healthy"));
  a.health().count("frames", 42);
  NodeOptions o = options("watcher");
  o.publish_health = false;
  o.exclusive = false;
  Node w(o);
  std::mutex m;
  std::map<std::string, uint64_t> frames;
  Subscriber<kestrel_msgs::msg::Health> sub(
      w, kestrel::topics::health,
      Subscriber<kestrel_msgs::msg::Health>::Callback([&](const kestrel_msgs::msg::Health& h, const SampleMeta&) {
        std::lock_guard<std::mutex> lock(m);
        for (const auto& c : h.counters())
          if (c.name() == "frames") frames[h.component_name()] = c.value();
      }),
      SubscriberOptions{Delivery::Immediate, 0});
  ASSERT_TRUE(wait_for([&] {
    std::lock_guard<std::mutex> lock(m);
    return frames.count("healthy") == 1;
  }));
  EXPECT_EQ(frames["healthy"], 42u);
}
