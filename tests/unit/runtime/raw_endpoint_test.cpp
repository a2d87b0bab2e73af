// Raw (CDR bytes) endpoints against typed ones over real DDS: the bytes a typed publisher sends
// arrive unchanged, raw bytes arrive as the typed sample, keys of a keyed topic survive.
#include "kestrel/runtime/raw_endpoint.hpp"

#include <gtest/gtest.h>

#include <mutex>
#include <thread>

#include "kestrel/runtime/node.hpp"
#include "test_nodes.hpp"
#include "kestrel/runtime/pubsub.hpp"
#include "kestrel_msgs/msg/Health.h"
#include "nav_msgs/msg/Odometry.h"

using namespace kestrel::runtime;

namespace {

using test::wait_for;

NodeOptions options(const std::string& name) { return test::node_options(name, 102, "raw"); }

nav_msgs::msg::Odometry odometry(double x) {
  nav_msgs::msg::Odometry m;
  m.header().frame_id("world");
  m.header().stamp().sec(12);
  m.pose().pose().position().x(x);
  return m;
}

std::vector<uint8_t> odometry_cdr(double x) {
  const nav_msgs::msg::Odometry m = odometry(x);
  return detail::serialize(kestrel::topics::odometry.info, &m);
}

}  // namespace

TEST(RawEndpoint, RawReaderGetsExactlyTheBytesATypedPublisherSent) {
  Node a(options("typed_pub")), b(options("raw_sub"));
  Publisher<nav_msgs::msg::Odometry> pub(a, kestrel::topics::odometry);
  std::mutex mutex;
  std::vector<std::vector<uint8_t>> got;
  auto reader = make_raw_reader(b, kestrel::topics::odometry.info, [&](std::vector<uint8_t>&& cdr, const SampleMeta&) {
    std::lock_guard<std::mutex> lock(mutex);
    got.push_back(std::move(cdr));
  });
  ASSERT_TRUE(wait_for([&] { return pub.matched_subscribers() == 1 && matched_writers(*reader) == 1; }));
  pub.publish(odometry(1.5));
  ASSERT_TRUE(wait_for([&] {
    std::lock_guard<std::mutex> lock(mutex);
    return !got.empty();
  }));
  const auto want = odometry_cdr(1.5);
  std::lock_guard<std::mutex> lock(mutex);
  EXPECT_EQ(got.front(), want);
  EXPECT_TRUE(decodes(kestrel::topics::odometry.info, got.front().data(), got.front().size()));
}

TEST(RawEndpoint, TypedSubscriberDecodesWhatARawWriterSent) {
  Node a(options("raw_pub")), b(options("typed_sub"));
  auto writer = make_raw_writer(a, kestrel::topics::odometry.info, kestrel::topics::odometry.info.qos);
  Latest<nav_msgs::msg::Odometry> latest(b, kestrel::topics::odometry);
  ASSERT_TRUE(wait_for([&] { return matched_readers(*writer) == 1; }));
  const auto cdr = odometry_cdr(2.5);
  ASSERT_TRUE(wait_for([&] {
    write_raw(*writer, cdr.data(), cdr.size());
    return latest.get() != nullptr;
  }));
  EXPECT_DOUBLE_EQ(latest.get()->pose().pose().position().x(), 2.5);
  EXPECT_EQ(latest.get()->header().frame_id(), "world");
}

TEST(RawEndpoint, KeyedTopicKeepsOneLatchedSamplePerKey) {
  Node a(options("raw_health"));
  Qos q = kestrel::topics::health.info.qos;  // reliable, transient local, keep last 1 per key
  auto writer = make_raw_writer(a, kestrel::topics::health.info, {q.reliability, q.durability, q.depth});
  for (const char* name : {"sim", "perception", "sim"}) {
    kestrel_msgs::msg::Health h;
    h.component_name(name);
    h.host(std::string(name) + "-host");
    const auto cdr = detail::serialize(kestrel::topics::health.info, &h);
    ASSERT_TRUE(write_raw(*writer, cdr.data(), cdr.size()));
  }
  // A late joiner gets the newest sample of each key: two, not three (one per instance).
  Node b(options("health_sub"));
  std::mutex mutex;
  std::vector<std::string> names;
  Subscriber<kestrel_msgs::msg::Health> sub(
      b, kestrel::topics::health,
      [&](const kestrel_msgs::msg::Health& h) {
        std::lock_guard<std::mutex> lock(mutex);
        names.push_back(h.component_name());
      },
      SubscriberOptions{Delivery::Immediate, 0});
  ASSERT_TRUE(wait_for([&] {
    std::lock_guard<std::mutex> lock(mutex);
    return names.size() >= 2;
  }));
  ASSERT_TRUE(wait_for_acknowledgments(*writer, 5.0));
  std::lock_guard<std::mutex> lock(mutex);
  std::sort(names.begin(), names.end());
  EXPECT_EQ(names, (std::vector<std::string>{"perception", "sim"}));
}

TEST(RawEndpoint, DecodesRefusesBytesThatAreNotTheType) {
  const auto cdr = odometry_cdr(3.0);
  EXPECT_TRUE(decodes(kestrel::topics::odometry.info, cdr.data(), cdr.size()));
  EXPECT_FALSE(decodes(kestrel::topics::odometry.info, cdr.data(), 20));  // cut short
  EXPECT_FALSE(decodes(kestrel::topics::odometry.info, cdr.data(), 2));
  std::vector<uint8_t> bad = cdr;
  bad[4 + 8] = 0xff;  // the frame id's length (after the stamp) now runs far past the end
  bad[4 + 9] = 0xff;
  EXPECT_FALSE(decodes(kestrel::topics::odometry.info, bad.data(), bad.size()));
}

TEST(RawEndpoint, ANodeCarriesATypeEitherTypedOrRaw) {
  Node a(options("both"));
  Publisher<nav_msgs::msg::Odometry> pub(a, kestrel::topics::odometry);
  EXPECT_THROW(make_raw_reader(a, kestrel::topics::odometry.info, [](std::vector<uint8_t>&&, const SampleMeta&) {}),
               std::runtime_error);
}
