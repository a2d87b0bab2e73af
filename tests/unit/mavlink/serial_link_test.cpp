// SerialLink over a pseudo-terminal pair (posix_openpt): the link opens the slave side as it
// would /dev/ttyTHS1; the test plays the flight controller on the master side.
#include "kestrel/mavlink/serial_link.hpp"

#include <fcntl.h>
#include <poll.h>
#include <stdlib.h>
#include <termios.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <vector>

#include "kestrel/mavlink/messages.hpp"
#include "kestrel/mavlink/parser.hpp"
#include "sample_messages.hpp"

namespace kestrel::mavlink {
namespace {

constexpr double kWait_s = 2.0;  // only reached if bytes go missing; never asserted

class Pty {
 public:
  Pty() {
    master_ = ::posix_openpt(O_RDWR | O_NOCTTY);
    if (master_ < 0 || ::grantpt(master_) != 0 || ::unlockpt(master_) != 0) throw std::runtime_error("no pty");
    slave_path_ = ::ptsname(master_);
  }
  ~Pty() { close(); }
  void close() {
    if (master_ >= 0) ::close(master_);
    master_ = -1;
  }
  int master() const { return master_; }
  const std::string& slave_path() const { return slave_path_; }

  // Reads from the master until n bytes arrived or nothing comes for kWait_s.
  std::vector<std::uint8_t> read(std::size_t n) {
    std::vector<std::uint8_t> out;
    while (out.size() < n) {
      pollfd p{master_, POLLIN, 0};
      if (::poll(&p, 1, static_cast<int>(kWait_s * 1000)) <= 0) break;
      std::uint8_t buf[4096];
      const ssize_t k = ::read(master_, buf, sizeof buf);
      if (k <= 0) break;
      out.insert(out.end(), buf, buf + k);
    }
    return out;
  }
  void write(const std::vector<std::uint8_t>& bytes) {
    std::size_t done = 0;
    while (done < bytes.size()) {
      const ssize_t k = ::write(master_, bytes.data() + done, bytes.size() - done);
      ASSERT_GT(k, 0);
      done += static_cast<std::size_t>(k);
    }
  }

 private:
  int master_ = -1;
  std::string slave_path_;
};

SerialLinkConfig config_for(const Pty& pty, int baud = 921600) {
  SerialLinkConfig c;
  c.device = pty.slave_path();
  c.baud = baud;
  return c;
}

TEST(SerialLink, RawModeAndBaudAreApplied) {
  for (int baud : {921600, 57600}) {
    Pty pty;
    SerialLink link(config_for(pty, baud));
    termios t{};
    ASSERT_EQ(::tcgetattr(pty.master(), &t), 0);  // a pty master reports its slave's settings
    EXPECT_EQ(::cfgetospeed(&t), baud == 921600 ? B921600 : B57600);
    EXPECT_EQ(::cfgetispeed(&t), baud == 921600 ? B921600 : B57600);
    EXPECT_EQ(t.c_cflag & CSIZE, static_cast<tcflag_t>(CS8));
    EXPECT_EQ(t.c_cflag & (PARENB | CSTOPB | CRTSCTS), 0u);
    EXPECT_NE(t.c_cflag & CLOCAL, 0u);
    EXPECT_EQ(t.c_lflag & (ICANON | ECHO | ISIG | IEXTEN), 0u);
    EXPECT_EQ(t.c_iflag & (IXON | IXOFF | ICRNL | INLCR | ISTRIP), 0u);
    EXPECT_EQ(t.c_oflag & OPOST, 0u);
    EXPECT_EQ(link.description(), "serial " + pty.slave_path() + " @ " + std::to_string(baud));
  }
}

TEST(SerialLink, EveryByteValuePassesUnchanged) {
  // Raw mode: no CR/LF translation, no XON/XOFF, no ^C, no erase characters.
  Pty pty;
  SerialLink link(config_for(pty));
  std::vector<std::uint8_t> all;
  for (int rep = 0; rep < 4; ++rep)
    for (int b = 0; b < 256; ++b) all.push_back(static_cast<std::uint8_t>(b));
  ASSERT_TRUE(link.send(all.data(), all.size()));
  EXPECT_EQ(pty.read(all.size()), all);

  pty.write(all);
  std::vector<std::uint8_t> got(all.size() + 16);
  std::size_t n = 0;
  while (n < all.size()) {
    const std::size_t k = link.receive(got.data() + n, got.size() - n, kWait_s);
    if (k == 0) break;
    n += k;
  }
  got.resize(n);
  EXPECT_EQ(got, all);
  EXPECT_EQ(link.counters().bytes_received, all.size());
  EXPECT_EQ(link.counters().bytes_sent, all.size());
}

TEST(SerialLink, FramesBothWaysThroughTheParser) {
  Pty pty;
  SerialLink link(config_for(pty));
  Sender bridge(255, 191), autopilot(1, 1);

  // Bridge -> autopilot: every message type.
  std::vector<std::uint8_t> expected;
  int count = 0;
  testing::for_each_message_type([&](auto m0) {
    using M = decltype(m0);
    const auto f = bridge.encode(testing::filled<M>(M::kMessageId));
    ASSERT_TRUE(link.send(f.data(), f.size));
    expected.insert(expected.end(), f.data(), f.data() + f.size);
    ++count;
  });
  const auto wire = pty.read(expected.size());
  EXPECT_EQ(wire, expected);

  // Autopilot -> bridge: 40 frames arriving in whatever pieces the tty hands out.
  std::vector<std::uint8_t> stream;
  for (int i = 0; i < 40; ++i) {
    const auto f = autopilot.encode(testing::filled<Odometry>(i));
    stream.insert(stream.end(), f.data(), f.data() + f.size);
  }
  pty.write(stream);
  Parser parser;
  std::vector<std::uint8_t> buffer(512);
  int frames = 0;
  while (frames < 40) {
    const std::size_t n = link.receive(buffer.data(), buffer.size(), kWait_s);
    if (n == 0) break;
    parser.push(buffer.data(), n);
    Frame f;
    while (parser.next(f)) {
      ASSERT_EQ(testing::fields_text(*decode<Odometry>(f)), testing::fields_text(testing::filled<Odometry>(frames)));
      ++frames;
    }
  }
  EXPECT_EQ(frames, 40);
  EXPECT_EQ(parser.counters().bytes_dropped, 0u);
  EXPECT_EQ(link.counters().packets_sent, static_cast<std::uint64_t>(count));
}

TEST(SerialLink, HangUpIsCountedNotThrown) {
  Pty pty;
  SerialLink link(config_for(pty));
  pty.close();  // the adapter is gone
  std::uint8_t buffer[64];
  EXPECT_EQ(link.receive(buffer, sizeof buffer, 0.01), 0u);
  EXPECT_GE(link.counters().receive_errors, 1u);
  const std::uint8_t byte = 0x42;
  EXPECT_FALSE(link.send(&byte, 1));
  EXPECT_EQ(link.counters().send_errors, 1u);
}

TEST(SerialLink, OpenErrorsNameTheDevice) {
  SerialLinkConfig missing;
  missing.device = "/dev/ttyKESTREL_NO_SUCH_DEVICE";
  try {
    SerialLink link(missing);
    FAIL() << "opened a missing device";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/dev/ttyKESTREL_NO_SUCH_DEVICE"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("No such file"), std::string::npos) << e.what();
  }
  SerialLinkConfig not_a_tty;
  not_a_tty.device = "/dev/null";
  try {
    SerialLink link(not_a_tty);
    FAIL() << "opened /dev/null as a serial port";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/dev/null is not a serial device"), std::string::npos) << e.what();
  }
}

TEST(SerialLink, UnsupportedBaudListsTheSupportedOnes) {
  SerialLinkConfig c;
  c.baud = 12345;
  try {
    c.validate();
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("baud 12345"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("921600"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("57600"), std::string::npos);
  }
  c.baud = 57600;
  c.write_timeout_s = 0;
  EXPECT_THROW(c.validate(), std::invalid_argument);
}

}  // namespace
}  // namespace kestrel::mavlink
