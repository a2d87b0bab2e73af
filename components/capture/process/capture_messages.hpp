// kestrel-capture's messages: a DepthFrame as sensor_msgs/Image (16UC1, mm) and CameraInfo, a
// replayed pose as nav_msgs/Odometry. Frame names as the simulator and fc_bridge use them.
#pragma once

#include <string>

#include "kestrel/capture/depth_frame.hpp"
#include "nav_msgs/msg/Odometry.h"
#include "sensor_msgs/msg/CameraInfo.h"
#include "sensor_msgs/msg/Image.h"

namespace kestrel::capture::process {

inline constexpr const char* kWorldFrame = "world";    // ENU
inline constexpr const char* kBodyFrame = "base_link";  // FLU

// 16UC1, little endian (as the x86-64 and aarch64 hosts), step = 2 * width. msg's buffers are reused.
void fill_image(const DepthFrame& frame, const std::string& frame_id, sensor_msgs::msg::Image* msg);
// K from the pinhole, D as given, R = I, P = [K | 0] (the depth stream is rectified).
sensor_msgs::msg::CameraInfo make_camera_info(const CameraModel& camera, int64_t stamp_ns, const std::string& frame_id);
nav_msgs::msg::Odometry make_odometry(const PoseSample& pose);

}  // namespace kestrel::capture::process
