// UdpLink on loopback: fixed remote, reply-to-last-sender, datagram boundaries with the parser,
// truncation, configuration errors. Ports are chosen by the OS so parallel tests never collide.
#include "kestrel/mavlink/udp_link.hpp"

#include <gtest/gtest.h>

#include <stdexcept>
#include <vector>

#include "kestrel/mavlink/messages.hpp"
#include "kestrel/mavlink/parser.hpp"

namespace kestrel::mavlink {
namespace {

constexpr double kWait_s = 2.0;  // generous: only reached if a datagram is lost, never asserted

UdpLinkConfig loopback(std::optional<std::uint16_t> remote_port = std::nullopt) {
  UdpLinkConfig c;
  c.bind_address = "127.0.0.1";
  c.bind_port = 0;
  if (remote_port) c.remote = UdpEndpoint{"127.0.0.1", *remote_port};
  return c;
}

std::vector<std::uint8_t> receive_one(Link& link) {
  std::vector<std::uint8_t> buffer(65536);
  buffer.resize(link.receive(buffer.data(), buffer.size(), kWait_s));
  return buffer;
}

TEST(UdpLink, FixedRemoteAndReplyToLastSender) {
  UdpLink autopilot(loopback());  // like PX4's onboard link: no remote, answers whoever spoke
  UdpLink bridge(loopback(autopilot.local_port()));
  EXPECT_NE(autopilot.local_port(), 0);
  EXPECT_FALSE(autopilot.peer().has_value());

  // Before anyone spoke the autopilot has nobody to answer.
  const std::uint8_t hello[] = {1, 2, 3};
  EXPECT_FALSE(autopilot.send(hello, sizeof hello));
  EXPECT_EQ(autopilot.counters().send_without_peer, 1u);

  Sender sender(255, 191);
  const auto frame = sender.encode(Heartbeat{});
  ASSERT_TRUE(bridge.send(frame.data(), frame.size));
  const auto got = receive_one(autopilot);
  ASSERT_EQ(got, std::vector<std::uint8_t>(frame.data(), frame.data() + frame.size));
  ASSERT_TRUE(autopilot.peer().has_value());
  EXPECT_EQ(autopilot.peer()->host, "127.0.0.1");
  EXPECT_EQ(autopilot.peer()->port, bridge.local_port());

  ASSERT_TRUE(autopilot.send(hello, sizeof hello));
  EXPECT_EQ(receive_one(bridge), std::vector<std::uint8_t>(hello, hello + 3));

  // A third party speaks: replies now go to it.
  UdpLink ground(loopback(autopilot.local_port()));
  ASSERT_TRUE(ground.send(hello, 2));
  EXPECT_EQ(receive_one(autopilot).size(), 2u);
  ASSERT_TRUE(autopilot.send(hello, 1));
  EXPECT_EQ(receive_one(ground).size(), 1u);

  const auto c = autopilot.counters();
  EXPECT_EQ(c.packets_received, 2u);
  EXPECT_EQ(c.bytes_received, frame.size + 2);
  EXPECT_EQ(c.packets_sent, 2u);
  EXPECT_EQ(c.bytes_sent, 4u);
  EXPECT_EQ(c.send_errors, 0u);
}

TEST(UdpLink, ReceiveTimesOutWithNothing) {
  UdpLink link(loopback());
  std::uint8_t buffer[16];
  EXPECT_EQ(link.receive(buffer, sizeof buffer, 0.01), 0u);
  EXPECT_EQ(link.receive(buffer, sizeof buffer, 0.0), 0u);
  EXPECT_EQ(link.counters().receive_errors, 0u);
  EXPECT_THROW(link.receive(buffer, sizeof buffer, -1.0), std::invalid_argument);
}

TEST(UdpLink, FramesThroughDatagramsAndTheParser) {
  UdpLink rx(loopback());
  UdpLink tx(loopback(rx.local_port()));
  Sender sender(1, 1);
  // Three frames in one datagram (as PX4 packs them), then a truncated frame, then one more.
  std::vector<std::uint8_t> packed;
  for (int i = 0; i < 3; ++i) {
    const auto f = sender.encode(LocalPositionNed{});
    packed.insert(packed.end(), f.data(), f.data() + f.size);
  }
  ASSERT_TRUE(tx.send(packed.data(), packed.size()));
  Odometry odom;
  odom.time_usec = 123;
  const auto cut = sender.encode(odom);
  ASSERT_TRUE(tx.send(cut.data(), 12));
  const auto last = sender.encode(Heartbeat{});
  ASSERT_TRUE(tx.send(last.data(), last.size));

  Parser parser;
  std::vector<std::uint32_t> ids;
  std::vector<std::uint8_t> buffer(65536);
  for (int datagram = 0; datagram < 3; ++datagram) {
    const std::size_t n = rx.receive(buffer.data(), buffer.size(), kWait_s);
    ASSERT_GT(n, 0u);
    parser.push(buffer.data(), n);
    parser.end_of_datagram();
    Frame f;
    while (parser.next(f)) ids.push_back(f.message_id);
  }
  EXPECT_EQ(ids, (std::vector<std::uint32_t>{32, 32, 32, 0}));
  EXPECT_EQ(parser.counters().incomplete, 1u);
  EXPECT_EQ(parser.counters().frames_lost, 1u);  // the cut ODOMETRY's sequence number
}

TEST(UdpLink, OversizedDatagramIsCutAndCounted) {
  UdpLink rx(loopback());
  UdpLink tx(loopback(rx.local_port()));
  std::vector<std::uint8_t> big(1000, 0x55);
  ASSERT_TRUE(tx.send(big.data(), big.size()));
  std::vector<std::uint8_t> small(100);
  EXPECT_EQ(rx.receive(small.data(), small.size(), kWait_s), 100u);
  EXPECT_EQ(rx.counters().truncated_datagrams, 1u);
}

TEST(UdpLink, ConfigurationErrorsNameTheProblem) {
  UdpLinkConfig c = loopback();
  c.remote = UdpEndpoint{"127.0.0.1", 0};
  EXPECT_THROW(c.validate(), std::invalid_argument);
  UdpLink first(loopback());
  UdpLinkConfig taken = loopback();
  taken.bind_port = first.local_port();
  try {
    UdpLink second(taken);
    FAIL() << "bound a port twice";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("127.0.0.1:" + std::to_string(first.local_port())), std::string::npos)
        << e.what();
  }
  UdpLinkConfig bad_host = loopback();
  bad_host.remote = UdpEndpoint{"no-such-host.invalid", 14580};
  EXPECT_THROW(UdpLink{bad_host}, std::runtime_error);
}

TEST(UdpLink, Description) {
  UdpLink a(loopback());
  EXPECT_EQ(a.description(), "udp 127.0.0.1:" + std::to_string(a.local_port()) + " -> last sender");
  UdpLink b(loopback(14580));
  EXPECT_EQ(b.description(), "udp 127.0.0.1:" + std::to_string(b.local_port()) + " -> 127.0.0.1:14580");
}

}  // namespace
}  // namespace kestrel::mavlink
