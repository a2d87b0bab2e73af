// What a capture backend hands on: one depth image with its intrinsics and stamp, and (replay
// only) the vehicle poses of a recorded sequence. DESIGN.md §3-4: 16-bit millimetres, row-major,
// 0 = invalid, optical frame (z forward, x right, y down), stamps from the system clock.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "kestrel/common/camera.hpp"

namespace kestrel::capture {

// Intrinsics as sensor_msgs/CameraInfo carries them. The D455's depth stream is rectified, so
// its distortion is "plumb_bob" with zero coefficients.
struct CameraModel {
  PinholeCamera pinhole;                    // width, height (px), fx, fy, cx, cy (px)
  std::string distortion_model = "plumb_bob";
  std::array<double, 5> distortion{};       // plumb_bob: k1, k2, t1, t2, k3

  bool operator==(const CameraModel& o) const;
  bool operator!=(const CameraModel& o) const { return !(*this == o); }
};

struct DepthFrame {
  uint64_t sequence = 0;     // frames handed on by this backend since it started, from 0
  int64_t stamp_ns = 0;      // middle of the exposure, ns since the Unix epoch (system clock)
  int64_t captured_ns = 0;   // system clock when the backend had the frame (latency is measured from stamp_ns)
  int64_t late_ns = 0;       // replay: how long after its due time it was handed on; live: 0
  CameraModel camera;
  std::vector<uint16_t> depth_mm;  // camera.pinhole.width * height, row-major, 0 = invalid
  std::string origin;        // where it came from, for messages: a file name or a device serial
};

// A vehicle pose to publish as vehicle/odometry: body (FLU) in world (ENU), twist in the body
// frame. Position and quaternion are kept as published, so a recording of them reads back exactly.
struct PoseSample {
  int64_t stamp_ns = 0;
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();                   // body origin in the world
  Eigen::Quaterniond q_world_body = Eigen::Quaterniond::Identity();       // unit

  Eigen::Vector3d velocity_body_mps = Eigen::Vector3d::Zero();
  Eigen::Vector3d angular_velocity_body_radps = Eigen::Vector3d::Zero();

  Eigen::Isometry3d T_world_body() const;
};

}  // namespace kestrel::capture
