// The flight-controller bridge (DESIGN.md §1 fc_bridge), without DDS: MAVLink bytes and the
// planner's trajectories, commands and health in; odometry, setpoints, command replies, status and
// MAVLink bytes out. The process (main.cpp) maps topics onto these calls; tests drive it with
// explicit times against the simulator's FcEndpoint.
//
// tick(now) is the setpoint loop (50-100 Hz): link and command timeouts, the 1 Hz heartbeat, the
// flight phase from the FC's state, the failsafe machine (failsafe.hpp), and one setpoint from
// the generator (setpoint_generator.hpp) when the bridge is streaming. Streaming: PX4 from the
// take-off request (OFFBOARD needs the stream first) until landing; ArduPilot once airborne.
// Commands (command_runner.hpp, autopilot.hpp) are checked first: no link -> NO_LINK; disarmed,
// on the ground, busy, stale odometry, planner gone -> REFUSED / TEMPORARILY_REJECTED with a
// reason; else the FC's answer. LAND and HOLD preempt a running command.
//
// Thread safety: every method takes one internal lock, so the receive thread, the setpoint thread
// and the DDS loop may call concurrently. Outputs are called on the calling thread with the lock
// held: they must not call back into the Bridge. Times are system-clock seconds.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>

#include "kestrel/fc/bridge_config.hpp"
#include "kestrel/fc/bridge_status.hpp"
#include "kestrel/mavlink/parser.hpp"
#include "kestrel/trajectory/trajectory.hpp"

namespace kestrel::fc {

enum class LogLevel { Debug, Info, Warning, Error };

struct BridgeOutputs {
  std::function<bool(const std::uint8_t* data, std::size_t size)> send;  // MAVLink bytes to the FC
  std::function<void(const VehicleOdometry&)> odometry;
  std::function<void(const Setpoint&)> setpoint;
  std::function<void(const CommandReply&)> command_reply;
  std::function<void(const BridgeStatus&)> status_changed;
  std::function<void(LogLevel, const std::string&)> log;
  std::function<void(const char* counter, std::uint64_t n)> count;  // health counters
};

class Bridge {
 public:
  // Throws std::invalid_argument for a bad config.
  Bridge(BridgeConfig config, BridgeOutputs outputs, double now_s);
  ~Bridge();
  Bridge(const Bridge&) = delete;
  Bridge& operator=(const Bridge&) = delete;

  // Bytes from the link; datagram: they are one whole UDP datagram (Parser::end_of_datagram).
  void on_mavlink_bytes(const std::uint8_t* data, std::size_t size, bool datagram, double now_s);
  void on_trajectory(const trajectory::Trajectory& trajectory, double now_s);
  void on_command(const CommandRequest& command, double now_s);
  // A system/health sample of any component (state: kestrel_msgs/Health STATE_*).
  void on_health(const std::string& instance, std::uint8_t state, double now_s);
  void tick(double now_s);

  BridgeStatus status(double now_s) const;
  mavlink::ParserCounters parser_counters() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace kestrel::fc
