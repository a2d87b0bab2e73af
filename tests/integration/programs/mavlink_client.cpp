// kestrel-test-mavlink-client: a ground-control-style MAVLink client for the simulator's
// integration test, speaking to kestrel-sim over UDP as a companion computer would to PX4:
// arm -> NAV_TAKEOFF to --altitude -> stream SET_POSITION_TARGET_LOCAL_NED at 20 Hz ->
// OFFBOARD -> wait until ODOMETRY converges to the setpoint -> land. Prints each step and the
// final error; exits 0 only if every command was accepted and the vehicle converged in time.
#include <CLI/CLI.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <optional>

#include "kestrel/mavlink/autopilot_modes.hpp"
#include "kestrel/mavlink/enums.hpp"
#include "kestrel/mavlink/messages.hpp"
#include "kestrel/mavlink/parser.hpp"
#include "kestrel/mavlink/udp_link.hpp"

using namespace kestrel::mavlink;
using Clock = std::chrono::steady_clock;

namespace {

struct Client {
  UdpLink link;
  Parser parser;
  Sender sender{255, 190};  // a GCS-like system id, MAV_COMP_ID_MISSIONPLANNER
  std::optional<Odometry> odom;
  std::optional<Heartbeat> heartbeat;
  std::optional<CommandAck> ack;
  Clock::time_point last_setpoint{};
  std::optional<SetPositionTargetLocalNed> setpoint;
  int setpoints_sent = 0;

  explicit Client(const UdpLinkConfig& c) : link(c) {}

  template <class M>
  void send(const M& m) {
    auto f = sender.encode(m);
    link.send(f.data(), f.size);
  }

  // Receives for up to `seconds`, streaming the setpoint at 20 Hz meanwhile.
  void spin(double seconds) {
    auto end = Clock::now() + std::chrono::duration<double>(seconds);
    uint8_t buf[2048];
    while (Clock::now() < end) {
      if (setpoint && Clock::now() - last_setpoint > std::chrono::milliseconds(50)) {
        send(*setpoint);
        last_setpoint = Clock::now();
        ++setpoints_sent;
      }
      std::size_t n = link.receive(buf, sizeof(buf), 0.01);
      if (n == 0) continue;
      parser.push(buf, n);
      parser.end_of_datagram();
      Frame f;
      while (parser.next(f)) {
        if (auto m = decode<Odometry>(f)) odom = m;
        if (auto m = decode<Heartbeat>(f)) heartbeat = m;
        if (auto m = decode<CommandAck>(f)) ack = m;
      }
    }
  }

  bool wait_for(const std::function<bool()>& done, double timeout_s) {
    auto end = Clock::now() + std::chrono::duration<double>(timeout_s);
    while (Clock::now() < end) {
      spin(0.02);
      if (done()) return true;
    }
    return false;
  }

  bool command(uint16_t cmd, float p1, float p2, float p7, const char* what) {
    CommandLong c;
    c.command = cmd;
    c.param1 = p1;
    c.param2 = p2;
    c.param7 = p7;
    c.target_system = 1;
    c.target_component = 1;
    ack.reset();
    send(c);
    bool got = wait_for([&] { return ack && ack->command == cmd; }, 3.0);
    int result = got ? ack->result : -1;
    std::printf("%-28s %s (MAV_RESULT %d)\n", what, result == mav_result::kAccepted ? "accepted" : "NOT accepted", result);
    return result == mav_result::kAccepted;
  }
};

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"MAVLink test client for kestrel-sim", "kestrel-test-mavlink-client"};
  int fc_port = 14580, listen_port = 14540;
  double altitude = 1.5, dx = 1.0, tolerance = 0.1, timeout = 30.0;
  app.add_option("--fc-port", fc_port, "the simulator's MAVLink port");
  app.add_option("--listen-port", listen_port, "our port (the simulator sends here)");
  app.add_option("--altitude", altitude, "takeoff altitude, m");
  app.add_option("--dx", dx, "setpoint offset north-east from the takeoff point, m (along x in ENU)");
  app.add_option("--tolerance", tolerance, "convergence tolerance, m");
  app.add_option("--timeout", timeout, "seconds for each phase");
  CLI11_PARSE(app, argc, argv);

  UdpLinkConfig c;
  c.bind_address = "127.0.0.1";
  c.bind_port = static_cast<uint16_t>(listen_port);
  c.remote = UdpEndpoint{"127.0.0.1", static_cast<uint16_t>(fc_port)};
  Client client(c);

  if (!client.wait_for([&] { return client.heartbeat && client.odom; }, timeout)) {
    std::printf("no HEARTBEAT and ODOMETRY from the simulator within %.0f s\n", timeout);
    return 1;
  }
  std::printf("flight controller: autopilot %d, type %d\n", client.heartbeat->autopilot, client.heartbeat->type);
  if (!client.command(mav_cmd::kComponentArmDisarm, 1, 0, 0, "arm")) return 1;
  if (!client.command(mav_cmd::kNavTakeoff, 0, 0, static_cast<float>(altitude), "takeoff")) return 1;
  // ODOMETRY is in local NED: up is -z.
  if (!client.wait_for([&] { return -client.odom->z > altitude - 0.1; }, timeout)) {
    std::printf("did not reach %.2f m (at %.2f m)\n", altitude, -client.odom->z);
    return 1;
  }
  std::printf("%-28s %.2f m\n", "reached altitude", -client.odom->z);

  // Hold the takeoff point a moment, then move dx along ENU x = NED y (east).
  SetPositionTargetLocalNed sp;
  sp.target_system = 1;
  sp.target_component = 1;
  sp.coordinate_frame = mav_frame::kLocalNed;
  sp.type_mask = 0x0DF8;  // position only + yaw: ignore velocity (0x38), acceleration (0x1C0), yaw rate (0x800)
  sp.x = client.odom->x;
  sp.y = client.odom->y + static_cast<float>(dx);
  sp.z = static_cast<float>(-altitude);
  sp.yaw = static_cast<float>(M_PI / 2);  // facing east
  client.setpoint = sp;
  // The stream must run before the switch: twice the setpoints the simulator wants first
  // (autopilot.offboard_min_setpoints, 5 in config/sim.yaml); a refusal fails the command below.
  const int streamed = client.setpoints_sent + 10;
  if (!client.wait_for([&] { return client.setpoints_sent >= streamed; }, timeout)) {
    std::printf("could not stream 10 setpoints\n");
    return 1;
  }
  if (!client.command(mav_cmd::kDoSetMode, mav_mode_flag::kCustomModeEnabled, px4_main_mode::kOffboard, 0,
                      "OFFBOARD")) {
    return 1;
  }
  auto error = [&] {
    return std::sqrt(std::pow(client.odom->x - sp.x, 2) + std::pow(client.odom->y - sp.y, 2) +
                     std::pow(client.odom->z - sp.z, 2));
  };
  // Converged: within tolerance and staying there for a whole second of the simulator's ODOMETRY
  // (its time_usec: an overshoot passing through the tolerance does not count, and odometry that
  // stopped coming cannot make it).
  auto t0 = Clock::now();
  std::optional<uint64_t> inside_since_us;
  bool converged = client.wait_for(
      [&] {
        if (error() >= tolerance) {
          inside_since_us.reset();
          return false;
        }
        if (!inside_since_us) inside_since_us = client.odom->time_usec;
        return client.odom->time_usec >= *inside_since_us + 1000000;
      },
      timeout);
  double secs = std::chrono::duration<double>(Clock::now() - t0).count();
  std::printf("%-28s %s: error %.3f m, within %.2f m for 1 s after %.1f s\n", "converged to the setpoint",
              converged ? "yes" : "NO", error(), tolerance, secs);
  if (!converged) return 1;
  client.setpoint.reset();
  if (!client.command(mav_cmd::kNavLand, 0, 0, 0, "land")) return 1;
  return 0;
}
