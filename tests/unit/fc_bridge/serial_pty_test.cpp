// The serial transport end to end over a pseudo-terminal pair: the bridge opens the pty's slave
// side through open_link() (termios raw, 921600 baud) exactly as it would /dev/ttyTHS1; the
// simulated flight controller reads and writes the master side as a byte stream (frames split
// anywhere, no datagram boundaries). Lockstep: after each write the other side reads until every
// byte has arrived, so the outcome does not depend on how fast the kernel moves pty bytes.
#include <fcntl.h>
#include <poll.h>
#include <stdlib.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <random>
#include <stdexcept>

#include "kestrel/fc/bridge.hpp"
#include "kestrel/fc/parameters.hpp"
#include "kestrel/sim/fc_endpoint.hpp"
#include "sim_harness.hpp"
#include "straight_line.hpp"

namespace kestrel::fc::test {
namespace {

constexpr double kWaitS = 2.0;  // real time, only reached if bytes go missing

class PtySim {
 public:
  PtySim()
      : params(sim_vehicle_params()), autopilot(params, Eigen::Vector3d::Zero(), 0.0), endpoint(autopilot, params.endpoint) {
    master_ = ::posix_openpt(O_RDWR | O_NOCTTY);
    if (master_ < 0 || ::grantpt(master_) != 0 || ::unlockpt(master_) != 0) throw std::runtime_error("no pty");
    LinkParameters lp;
    lp.kind = LinkKind::Serial;
    lp.serial.device = ::ptsname(master_);
    lp.serial.baud = 921600;
    link = open_link(lp);
    BridgeConfig c = sim_bridge_config();
    c.byte_time_s = 10.0 / lp.serial.baud;
    BridgeOutputs o;
    o.send = [this](const std::uint8_t* d, std::size_t n) {
      const bool ok = link->send(d, n);
      if (ok) to_fc_pending += n;
      return ok;
    };
    o.command_reply = [this](const CommandReply& r) { replies.push_back(r); };
    o.odometry = [this](const VehicleOdometry&) { ++odometry; };
    o.log = [this](LogLevel, const std::string& m) { logs += m + "\n"; };
    bridge = std::make_unique<Bridge>(c, o, now());
  }
  ~PtySim() {
    bridge.reset();
    link.reset();
    if (master_ >= 0) ::close(master_);
  }

  double now() const { return kEpoch + autopilot.time_s(); }

  void step() {
    autopilot.step(0.002);
    std::vector<mavlink::EncodedFrame> out;
    endpoint.poll(out);
    std::vector<std::uint8_t> bytes;
    for (const auto& f : out) bytes.insert(bytes.end(), f.data(), f.data() + f.size);
    if (inject_garbage > 0) {
      std::uniform_int_distribution<int> b(0, 255);
      for (int i = 0; i < inject_garbage; ++i) bytes.push_back(static_cast<std::uint8_t>(b(rng)));
      inject_garbage = 0;
    }
    if (!bytes.empty()) to_bridge(bytes);
    if (now() + 1e-9 >= next_tick_) {
      if (now() >= next_health_) {
        bridge->on_health("planner", 1, now());
        next_health_ += 1.0;
      }
      bridge->tick(now());
      next_tick_ += 0.02;
    }
    if (to_fc_pending > 0) to_fc();
  }
  void run_for(double s) {
    const double end = now() + s;
    while (now() < end) step();
  }
  bool run_until(const std::function<bool()>& pred, double timeout_s) {
    const double end = now() + timeout_s;
    while (!pred() && now() < end) step();
    return pred();
  }
  std::optional<CommandReply> command(CommandKind k, float alt = 0.0F) {
    const std::size_t before = replies.size();
    bridge->on_command(CommandRequest{static_cast<std::uint32_t>(before + 1), static_cast<std::uint8_t>(k), alt}, now());
    if (to_fc_pending > 0) to_fc();
    run_until([&] { return replies.size() > before; }, 10.0);
    if (replies.size() > before) return replies.back();
    return std::nullopt;
  }

  sim::VehicleParams params;
  sim::VehicleAutopilot autopilot;
  sim::FcEndpoint endpoint;
  std::unique_ptr<mavlink::Link> link;
  std::unique_ptr<Bridge> bridge;
  std::vector<CommandReply> replies;
  std::size_t odometry = 0;
  std::string logs;
  std::size_t to_fc_pending = 0;
  std::size_t bytes_to_fc = 0, bytes_to_bridge = 0;
  int inject_garbage = 0;
  std::mt19937 rng{99};

 private:
  void to_bridge(const std::vector<std::uint8_t>& bytes) {
    std::size_t done = 0;
    while (done < bytes.size()) {
      const ssize_t k = ::write(master_, bytes.data() + done, bytes.size() - done);
      ASSERT_GT(k, 0);
      done += static_cast<std::size_t>(k);
    }
    std::size_t got = 0;
    std::uint8_t buf[65536];
    while (got < bytes.size()) {
      const std::size_t n = link->receive(buf, sizeof buf, kWaitS);
      ASSERT_GT(n, 0u) << "bytes lost on the way to the bridge";
      got += n;
      bridge->on_mavlink_bytes(buf, n, false, now());  // a byte stream: never end_of_datagram
    }
    bytes_to_bridge += got;
  }
  void to_fc() {
    std::uint8_t buf[65536];
    std::vector<mavlink::EncodedFrame> replies_out;
    while (to_fc_pending > 0) {
      pollfd p{master_, POLLIN, 0};
      ASSERT_GT(::poll(&p, 1, static_cast<int>(kWaitS * 1000)), 0) << "bytes lost on the way to the FC";
      const ssize_t k = ::read(master_, buf, std::min(sizeof buf, to_fc_pending));
      ASSERT_GT(k, 0);
      to_fc_pending -= static_cast<std::size_t>(k);
      bytes_to_fc += static_cast<std::size_t>(k);
      endpoint.handle_bytes(buf, static_cast<std::size_t>(k), replies_out);
    }
    std::vector<std::uint8_t> bytes;
    for (const auto& f : replies_out) bytes.insert(bytes.end(), f.data(), f.data() + f.size);
    if (!bytes.empty()) to_bridge(bytes);
  }

  int master_ = -1;
  double next_tick_ = kEpoch;
  double next_health_ = kEpoch;
};

TEST(SerialPty, FlightOverAPseudoTerminal) {
  PtySim s;
  EXPECT_NE(s.link->description().find("921600"), std::string::npos) << s.link->description();
  ASSERT_TRUE(s.run_until([&] { return s.bridge->status(s.now()).link_up && s.odometry > 0; }, 3.0)) << s.logs;
  ASSERT_EQ(s.command(CommandKind::Arm)->result, CommandResult::Accepted) << s.logs;
  ASSERT_EQ(s.command(CommandKind::Takeoff, 1.2F)->result, CommandResult::Accepted) << s.logs;
  ASSERT_TRUE(s.run_until([&] { return s.bridge->status(s.now()).phase == FlightPhase::Airborne; }, 10.0)) << s.logs;
  EXPECT_NEAR(s.autopilot.quadrotor().state().position_m.z(), 1.2, 0.2);
  ASSERT_EQ(s.command(CommandKind::StartFollowing)->result, CommandResult::Accepted) << s.logs;
  StraightLine line;
  line.from = Eigen::Vector3d(0, 0, 1.2);
  line.distance_m = 1.0;
  s.bridge->on_trajectory(line.trajectory(1, s.now() + 0.1), s.now());
  s.inject_garbage = 500;  // line noise in the middle of the stream
  s.run_for(line.duration_s() + 1.0);
  EXPECT_NEAR(s.autopilot.quadrotor().state().position_m.x(), 1.0, 0.1);
  EXPECT_EQ(s.bridge->status(s.now()).failsafe, Failsafe::TrajectoryFinished);
  ASSERT_EQ(s.command(CommandKind::Land)->result, CommandResult::Accepted);
  EXPECT_TRUE(s.run_until([&] { return !s.autopilot.armed(); }, 20.0)) << s.logs;
  const auto c = s.bridge->parser_counters();
  std::printf("[ serial pty ] %.1f s flown; %zu bytes to the FC, %zu to the bridge, %lu frames parsed\n",
              s.autopilot.time_s(), s.bytes_to_fc, s.bytes_to_bridge, static_cast<unsigned long>(c.frames_ok));
  EXPECT_GT(c.frames_ok, 1000u);
  EXPECT_GT(c.bytes_dropped, 0u);  // the garbage
  EXPECT_EQ(c.incomplete, 0u);     // no datagram ends on a serial stream
  EXPECT_EQ(s.endpoint.counters().parser.bad_crc, 0u);
  EXPECT_GT(s.endpoint.counters().setpoints_accepted, 100u);
  EXPECT_EQ(s.bridge->status(s.now()).link_drops, 0u);
}

TEST(SerialPty, MissingDeviceIsAOneLineError) {
  LinkParameters lp;
  lp.kind = LinkKind::Serial;
  lp.serial.device = "/dev/kestrel-no-such-tty";
  try {
    open_link(lp);
    FAIL() << "opened a missing device";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/dev/kestrel-no-such-tty"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace kestrel::fc::test
