#include "kestrel/runtime/node.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <chrono>

using namespace kestrel::runtime;
using ::testing::HasSubstr;

namespace {
NodeOptions options(const std::string& name) {
  NodeOptions o;
  o.component = name;
  o.domain_id = 101;
  o.vehicle = "node" + std::to_string(getpid());
  o.config_dir = KESTREL_SOURCE_DIR "/config";
  o.publish_health = false;
  return o;
}
}  // namespace

TEST(Node, TimersAndPostedWorkRunInOrderOnTheLoop) {
  Node n(options("loop"));
  std::vector<int> order;
  int ticks = 0;
  n.post([&] { order.push_back(1); });
  n.post([&] { order.push_back(2); });
  n.every(std::chrono::milliseconds(10), [&] {
    if (++ticks == 5) n.request_stop(4);
  });
  EXPECT_EQ(n.spin(), 4);
  EXPECT_EQ(order, (std::vector<int>{1, 2}));
  EXPECT_EQ(ticks, 5);
  EXPECT_EQ(n.health().state(), HealthState::Stopping);
}

TEST(Node, ASecondInstanceUnderTheSameNameIsRefused) {
  Node first(options("solo"));
  try {
    Node second(options("solo"));
    FAIL() << "second instance started";
  } catch (const StartupError& e) {
    EXPECT_THAT(e.what(), HasSubstr("another 'solo' is already running on this host"));
    EXPECT_THAT(e.what(), HasSubstr("pid " + std::to_string(getpid())));
  }
  NodeOptions other = options("solo");
  other.instance = "solo2";
  EXPECT_NO_THROW(Node third(other));
}

TEST(Node, UnknownDdsProfileIsAOneLineStartupError) {
  NodeOptions o = options("profiled");
  o.dds_profile = "carrier-pigeon";
  try {
    Node n(o);
    FAIL();
  } catch (const StartupError& e) {
    EXPECT_THAT(e.what(), HasSubstr("DDS profile 'carrier-pigeon': "));
    EXPECT_THAT(e.what(), HasSubstr("carrier-pigeon.xml does not exist"));
  }
}

TEST(Node, AThrowingCallbackIsReportedAndTheLoopGoesOn) {
  Node n(options("thrower"));
  n.post([] { throw std::runtime_error("bad frame"); });
  n.post([&] { n.request_stop(0); });
  EXPECT_EQ(n.spin(), 0);
  EXPECT_EQ(n.health().take_report(1).last_error, "loop callback threw: bad frame");
}
