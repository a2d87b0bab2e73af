// kestrel-fc-bridge: the DDS shell around kestrel::fc::Bridge.
//
// Threads: a receive thread (link -> Bridge::on_mavlink_bytes, reopens a dead serial device), the
// setpoint thread (PeriodicLoop at setpoints.rate_hz -> Bridge::tick), the node's loop (commands,
// health, status timer) and Fast DDS's own thread for trajectories (Delivery::Immediate: a new
// trajectory reaches the bridge without waiting for the loop). The Bridge locks internally.
#pragma once

#include <atomic>
#include <memory>
#include <mutex>
#include <thread>
#include <unordered_map>

#include "kestrel/common/config.hpp"
#include "kestrel/fc/bridge.hpp"
#include "kestrel/fc/parameters.hpp"
#include "kestrel/fc/periodic_loop.hpp"
#include "kestrel/runtime/node.hpp"
#include "kestrel/runtime/pubsub.hpp"
#include "kestrel_msgs/msg/BsplineTrajectory.h"
#include "kestrel_msgs/msg/Health.h"
#include "kestrel_msgs/msg/PositionSetpoint.h"
#include "kestrel_msgs/msg/VehicleCommand.h"
#include "kestrel_msgs/msg/VehicleCommandAck.h"
#include "kestrel_msgs/msg/VehicleStatus.h"
#include "nav_msgs/msg/Odometry.h"

namespace kestrel::fc::process {

class FcBridgeProcess {
 public:
  FcBridgeProcess(runtime::Node& node, const Config& config);
  ~FcBridgeProcess();

 private:
  BridgeOutputs outputs();
  void receive_loop();
  void on_setpoint_sent(const Setpoint& s);
  void publish_status();

  runtime::Node& node_;
  FcBridgeParameters params_;
  std::mutex link_mutex_;
  std::shared_ptr<mavlink::Link> link_;  // null while a serial device is being reopened

  runtime::Publisher<nav_msgs::msg::Odometry> odometry_pub_;
  runtime::Publisher<kestrel_msgs::msg::PositionSetpoint> setpoint_pub_;
  runtime::Publisher<kestrel_msgs::msg::VehicleStatus> status_pub_;
  runtime::Publisher<kestrel_msgs::msg::VehicleCommandAck> ack_pub_;
  std::unique_ptr<Bridge> bridge_;

  // Trajectory-to-first-setpoint latency: arrival (system clock, ns) of the newest trajectory.
  std::mutex latency_mutex_;
  std::uint32_t waiting_trajectory_id_ = 0;
  std::int64_t waiting_since_ns_ = 0;
  bool waiting_ = false;

  std::unique_ptr<runtime::Subscriber<kestrel_msgs::msg::BsplineTrajectory>> trajectory_sub_;
  std::unique_ptr<runtime::Subscriber<kestrel_msgs::msg::VehicleCommand>> command_sub_;
  std::unique_ptr<runtime::Subscriber<kestrel_msgs::msg::Health>> health_sub_;
  std::atomic<bool> running_{true};
  std::thread receive_thread_;
  std::unique_ptr<PeriodicLoop> loop_;
};

}  // namespace kestrel::fc::process
