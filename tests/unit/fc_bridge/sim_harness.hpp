// Test fixture: the bridge library flying the simulator's PX4-like flight controller
// (kestrel_sim_vehicle: VehicleAutopilot + FcEndpoint) over in-memory MAVLink datagrams, with
// explicit time. The real partner, no stand-in: the bytes the bridge sends are the bytes the
// endpoint parses, and the reverse. The link can be cut (both directions), one direction's
// commands can be swallowed (an FC that never answers), and bytes to the bridge can be mangled.
//
// Time: the autopilot's clock (since its boot) + kEpoch is the system clock the bridge sees.
// The autopilot steps at 2 ms, the bridge ticks at its setpoint rate, the planner's health is
// reported at 1 Hz while planner_alive.
#pragma once

#include <deque>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "kestrel/fc/bridge.hpp"
#include "kestrel/sim/fc_endpoint.hpp"
#include "kestrel/sim/vehicle_autopilot.hpp"
#include "kestrel/sim/vehicle_params.hpp"

namespace kestrel::fc::test {

constexpr double kEpoch = 1.7e9;

// The bridge's defaults for the simulated PX4 link.
BridgeConfig sim_bridge_config();
sim::VehicleParams sim_vehicle_params();

class SimHarness {
 public:
  explicit SimHarness(BridgeConfig config = sim_bridge_config(), double setpoint_rate_hz = 50.0,
                      const Eigen::Vector3d& spawn_m = Eigen::Vector3d::Zero());

  double now() const { return kEpoch + autopilot.time_s(); }
  void run_for(double seconds);
  // Runs until pred() or timeout; returns pred().
  bool run_until(const std::function<bool()>& pred, double timeout_s);
  // Sends a command and runs until its reply (or timeout_s); the reply, if any.
  std::optional<CommandReply> command(CommandKind kind, float altitude_m = 0.0F, double timeout_s = 10.0);
  // Arm, take off to altitude_m, start following; asserts each step succeeded (returns false if not).
  bool arm_takeoff_follow(double altitude_m);

  Eigen::Vector3d true_position() const { return autopilot.quadrotor().state().position_m; }
  Eigen::Vector3d true_velocity() const { return autopilot.quadrotor().state().velocity_mps; }
  BridgeStatus status() const { return bridge->status(now()); }
  std::string log_text() const;  // every log line, for failure messages

  sim::VehicleParams params;
  sim::VehicleAutopilot autopilot;
  sim::FcEndpoint endpoint;
  std::unique_ptr<Bridge> bridge;

  bool link_up = true;              // false: every datagram either way is lost
  bool fc_answers_commands = true;  // false: COMMAND_LONGs to the FC are lost (it never answers)
  bool planner_alive = true;        // false: no planner health any more (the source was killed)
  bool ground_alive = false;        // true: the ground station's health ("ground") at 1 Hz
  // Corrupts (or, left empty, drops) each datagram on its way to the bridge.
  std::function<void(std::vector<std::uint8_t>&)> mangle_to_bridge;

  std::vector<Setpoint> setpoints;
  std::vector<CommandReply> replies;
  std::vector<BridgeStatus> statuses;
  std::vector<std::string> logs;
  std::optional<VehicleOdometry> odometry;
  std::size_t odometry_count = 0;
  // Called after every bridge tick (scenario checks sample the vehicle here).
  std::function<void()> after_tick;

 private:
  void step();
  double tick_period_s_;
  double next_tick_s_ = 0.0;
  double next_health_s_ = 0.0;
  std::uint32_t next_request_id_ = 1;
  std::deque<std::vector<std::uint8_t>> to_fc_;
};

}  // namespace kestrel::fc::test
