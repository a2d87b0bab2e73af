// A node made with recorded_clock runs on the clock a replay publishes (kestrel play --clock).
#include <gtest/gtest.h>

#include <thread>

#include "kestrel/runtime/convert.hpp"
#include "kestrel/runtime/node.hpp"
#include "test_nodes.hpp"
#include "kestrel/runtime/pubsub.hpp"
#include "rosgraph_msgs/msg/Clock.h"

using namespace kestrel::runtime;

namespace {

NodeOptions options(const std::string& name, bool recorded) {
  NodeOptions o = test::node_options(name, 103, "clock");
  o.recorded_clock = recorded;
  return o;
}

}  // namespace

TEST(RecordedClock, NowFollowsTheClockTopicAndTheSystemClockAfterwards) {
  const int64_t before = system_now_ns();
  {
    Node player(options("player", false));
    Publisher<rosgraph_msgs::msg::Clock> pub(player, kestrel::topics::clock);
    Node follower(options("follower", true));
    EXPECT_EQ(now_ns(), 0);  // no clock yet
    rosgraph_msgs::msg::Clock c;
    c.clock(to_time_msg(int64_t{1234'500'000'000}));
    bool seen = false;
    for (int i = 0; i < 500 && !seen; ++i) {
      pub.publish(c);  // best effort: publish until it has arrived
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
      seen = now_ns() == 1234'500'000'000;
    }
    EXPECT_TRUE(seen) << now_ns();
    EXPECT_DOUBLE_EQ(now_s(), 1234.5);
    EXPECT_GE(system_now_ns(), before);
  }
  EXPECT_GE(now_ns(), before);  // the follower is gone: the system clock again
}
