// kestrel-sim's process: runs a World and a simulated vehicle in real time.
//
// Threads (each with absolute deadlines on the steady clock):
//  - physics: every 1/physics_rate_hz steps the autopilot (quadrotor, controller, flight logic),
//    serves the PX4-like MAVLink endpoint on UDP, and judges collisions and clearance against the
//    true world at every step;
//  - camera: renders the D455 view from the vehicle's true pose at camera rate and publishes
//    camera/depth/image_rect_raw and camera/depth/camera_info, stamped at the pose's time;
//  - the node's loop: sim/truth at truth_rate_hz.
// Sim time is wall time since start: t_s = 0 at start-up; stamps are the system clock at t_s.
#pragma once

#include <atomic>
#include <cstdint>
#include <limits>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "kestrel/common/config.hpp"
#include "kestrel/mavlink/udp_link.hpp"
#include "kestrel/runtime/node.hpp"
#include "kestrel/runtime/pubsub.hpp"
#include "kestrel/sim/depth_camera.hpp"
#include "kestrel/sim/fc_endpoint.hpp"
#include "kestrel/sim/realtime_stamps.hpp"
#include "kestrel/sim/vehicle_autopilot.hpp"
#include "kestrel/sim/world.hpp"
#include "sim_messages.hpp"
#include "sim_parameters.hpp"

namespace kestrel::sim {

class SimProcess {
 public:
  SimProcess(runtime::Node& node, const Config& config, const std::string& scenario_flag, const std::string& seed_flag);
  ~SimProcess();

 private:
  // The physics thread's own state (no other thread touches it).
  struct PhysicsState {
    PhysicsState(int64_t start_monotonic_ns, int64_t start_realtime_ns)
        : stamps(start_realtime_ns, start_monotonic_ns), buffer(65536) {}
    RealtimeStamps stamps;  // sim time t -> the stack's clock
    std::vector<uint8_t> buffer;
    std::vector<mavlink::EncodedFrame> out;
    uint64_t steps = 0, late_steps = 0;
    double min_clearance = std::numeric_limits<double>::infinity();
    uint32_t collisions = 0;
    bool was_in_collision = false;
    std::optional<double> agents_origin_s;  // sim time at which the agents' clock started
  };

  void physics_loop();
  void physics_step(double dt, PhysicsState& ps);
  void judge_step(PhysicsState& ps);
  void publish_physics_counters(const PhysicsState& ps);
  void camera_loop();
  void publish_truth();
  TruthSample snapshot() const;

  runtime::Node& node_;
  SimProcessParams params_;
  World world_;
  DepthCamera camera_;
  VehicleParams vehicle_params_;
  VehicleAutopilot autopilot_;
  FcEndpoint endpoint_;
  mavlink::UdpLink link_;
  runtime::Publisher<sensor_msgs::msg::Image> depth_pub_;
  runtime::Publisher<sensor_msgs::msg::CameraInfo> info_pub_;
  runtime::Publisher<kestrel_msgs::msg::SimTruth> truth_pub_;
  runtime::Publisher<kestrel_msgs::msg::ObstacleArray> obstacles_pub_;  // sim/obstacles, per depth frame
  int64_t start_system_ns_;
  mutable std::mutex mutex_;  // guards truth_
  TruthSample truth_;
  std::atomic<bool> stop_{false};
  std::thread physics_thread_;
  std::thread camera_thread_;
};

}  // namespace kestrel::sim
