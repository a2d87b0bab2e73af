// The depth camera's two messages as every Kestrel source of depth publishes them (kestrel-sim,
// kestrel-capture): sensor_msgs/Image 16UC1 in millimetres (0 = no return), little endian as the
// x86-64 and aarch64 hosts are, step = 2 * width; and the pinhole's sensor_msgs/CameraInfo with
// K from the intrinsics, R = I and P = [K | 0] (the depth stream is rectified).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "kestrel/common/camera.hpp"
#include "sensor_msgs/msg/CameraInfo.h"
#include "sensor_msgs/msg/Image.h"

namespace kestrel::runtime {

// depth_mm: width * height pixels, row-major. msg's buffers are reused.
void fill_depth_image(const std::vector<std::uint16_t>& depth_mm, int width, int height, std::int64_t stamp_ns,
                      const std::string& frame_id, sensor_msgs::msg::Image* msg);

sensor_msgs::msg::CameraInfo make_camera_info(const PinholeCamera& c, std::int64_t stamp_ns, const std::string& frame_id,
                                              const std::string& distortion_model, const std::vector<double>& distortion);

}  // namespace kestrel::runtime
