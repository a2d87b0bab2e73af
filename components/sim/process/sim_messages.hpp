// Message building for kestrel-sim: depth frames, camera intrinsics and ground truth.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "kestrel/sim/depth_camera.hpp"
#include "kestrel/sim/world.hpp"
#include "kestrel_msgs/msg/ObstacleArray.h"
#include "kestrel_msgs/msg/SimTruth.h"
#include "sensor_msgs/msg/CameraInfo.h"
#include "sensor_msgs/msg/Image.h"

namespace kestrel::sim {

inline constexpr const char* kWorldFrame = "world";
inline constexpr const char* kCameraFrame = "camera_depth_optical_frame";

// 16UC1, little endian, millimetres, 0 = invalid (as the D455 and ROS encode depth).
void fill_depth_image(const DepthFrame& frame, int64_t stamp_ns, sensor_msgs::msg::Image* msg);
// Pinhole intrinsics without distortion; K, R = I, P = [K | 0].
sensor_msgs::msg::CameraInfo make_camera_info(const PinholeCamera& camera, int64_t stamp_ns);

// What the simulator knows is true at one instant.
struct TruthSample {
  double t_s = 0.0;
  // The agents' own clock: they stand still at their t = 0 places (velocity 0) until it runs.
  double agents_t_s = 0.0;
  bool agents_moving = false;
  int64_t stamp_ns = 0;
  Eigen::Vector3d position_m, velocity_mps, acceleration_mps2;
  Eigen::Quaterniond q_world_body;
  bool armed = false;
  double clearance_m = 0.0;
  double min_clearance_m = 0.0;
  bool in_collision = false;
  uint32_t collisions = 0;
  bool goal_reached = false;
};
void fill_truth(const World& world, const TruthSample& s, double vehicle_radius_m, const std::string& scenario,
                kestrel_msgs::msg::SimTruth* msg);
// Every agent as a final, dynamic, never-lost obstacle at the agents' time of s, stamped like the
// depth frame of the same instant: what a perfect perception would publish.
void fill_true_obstacles(const World& world, const TruthSample& s, uint32_t frame_index,
                         kestrel_msgs::msg::ObstacleArray* msg);

}  // namespace kestrel::sim
