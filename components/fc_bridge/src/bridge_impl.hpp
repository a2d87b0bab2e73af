// The bridge's state, shared by bridge.cpp (MAVLink in, tick, failsafes) and bridge_commands.cpp
// (vehicle commands). Private to the library.
#pragma once

#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "kestrel/fc/bridge.hpp"
#include "kestrel/fc/pi_mutex.hpp"
#include "kestrel/mavlink/frame.hpp"

namespace kestrel::fc {

struct Bridge::Impl {
  Impl(BridgeConfig c, BridgeOutputs o, double now_s);

  // bridge.cpp
  void handle_frame(const mavlink::Frame& frame, double now_s);
  void tick(double now_s);
  void on_trajectory(const trajectory::Trajectory& t, double now_s);
  void on_link_change(double now_s);
  void update_phase(double now_s);
  FailsafeConditions evaluate_conditions(double now_s);
  void apply(const FailsafeTransition& t, double now_s);
  void emit_setpoint(const SetpointGenerator::Tick& tick, double now_s);
  void produce_setpoint(double now_s);
  void publish_status_if_changed(double now_s);
  BridgeStatus make_status(double now_s) const;
  bool streaming() const;
  bool odometry_fresh(double now_s) const;
  bool planner_alive(double now_s) const;
  const VehicleOdometry* odometry() const { return odometry_ ? &*odometry_ : nullptr; }
  void set_phase(FlightPhase p, const std::string& why);
  void event(LogLevel level, const std::string& message, bool status_event = false);
  void count(const char* name, std::uint64_t n = 1) {
    if (out.count) out.count(name, n);
  }
  template <class M>
  void send(const M& message) {
    const mavlink::EncodedFrame f = sender.encode(message);
    if (!out.send || !out.send(f.data(), f.size)) count("mavlink_send_failures");
  }
  std::uint32_t time_boot_ms(double now_s) const;

  // bridge_commands.cpp
  void on_command(const CommandRequest& c, double now_s);
  void poll_commands(double now_s);
  void reply(const CommandReply& r);
  void reply(const CommandRequest& c, CommandResult r, const std::string& message);
  void command_finished(const CommandReply& r, double now_s);
  void step_accepted(std::size_t step, double now_s);
  void start_land(const CommandRequest& request, bool internal, double now_s);
  void start_internal_control_mode(double now_s);
  // on_command's checks passed: one handler per command kind.
  void command_arm(const CommandRequest& c, double now_s);
  void command_disarm(const CommandRequest& c, double now_s);
  void command_takeoff(const CommandRequest& c, double now_s);
  void command_land(const CommandRequest& c, double now_s);
  void command_hold(const CommandRequest& c, double now_s);
  void command_start_following(const CommandRequest& c, double now_s);
  void command_stop_following(const CommandRequest& c, double now_s);
  void cancel_running(const char* by);
  void start_control_mode(const CommandRequest& c, double now_s);
  CommandTarget fc_target() const { return {config.fc.system_id, config.fc.component_id}; }

  BridgeConfig config;
  BridgeOutputs out;
  mutable PiMutex mutex;  // priority inheritance: the setpoint thread may be SCHED_FIFO
  double start_s;

  mavlink::Parser parser;
  mavlink::Sender sender;
  FcLinkMonitor monitor;
  OdometryConverter converter;
  std::optional<VehicleOdometry> odometry_;
  double odometry_received_s = 0.0;
  SetpointGenerator generator;
  FailsafeMachine failsafe;
  CommandRunner runner;

  FlightPhase phase = FlightPhase::Ground;
  bool following = false;  // START_FOLLOWING in force
  bool internal_command = false;   // the runner's sequence is the bridge's own (no reply published)
  double next_heartbeat_s = 0.0;
  bool streams_requested = false;
  bool reanchor_after_link = false;  // hold where the vehicle is once odometry is back
  double link_lost_at_s = 0.0;
  bool was_in_control_before_loss = false;
  std::uint64_t heartbeats_at_link_up = 0;
  bool mode_check_after_link_up = false;  // judge the FC's mode at the first heartbeat after a loss
  bool land_pending = false;
  std::optional<double> streaming_since_s;  // setpoints have gone out over a live link since then
  // PX4 accepts OFFBOARD only with setpoints streaming: the earliest time to ask for it.
  double control_mode_earliest(double now_s) const;       // a ground-link "land" failsafe waiting for the link
  Eigen::Vector3d takeoff_from = Eigen::Vector3d::Zero();
  double takeoff_target_z = 0.0;
  bool px4_takeoff_climbing = false;

  bool planner_seen = false;
  double planner_last_s = 0.0;
  std::uint8_t planner_state = 0;
  bool ground_seen = false;
  double ground_last_s = 0.0;

  std::uint32_t last_trajectory_id = 0;
  bool have_last_trajectory_id = false;
  std::string last_event;
  std::optional<BridgeStatus> published_status;
  bool last_in_control = false;
  bool last_armed = false;
};

}  // namespace kestrel::fc
