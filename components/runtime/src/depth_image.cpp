#include "kestrel/runtime/depth_image.hpp"

#include <cstring>

#include "kestrel/runtime/convert.hpp"

namespace kestrel::runtime {

void fill_depth_image(const std::vector<std::uint16_t>& depth_mm, int width, int height, std::int64_t stamp_ns,
                      const std::string& frame_id, sensor_msgs::msg::Image* msg) {
  msg->header().stamp(to_time_msg(stamp_ns));
  msg->header().frame_id(frame_id);
  msg->height(static_cast<uint32_t>(height));
  msg->width(static_cast<uint32_t>(width));
  msg->encoding("16UC1");
  msg->is_bigendian(0);
  msg->step(static_cast<uint32_t>(width * 2));
  auto& data = msg->data();
  data.resize(depth_mm.size() * 2);
  std::memcpy(data.data(), depth_mm.data(), data.size());
}

sensor_msgs::msg::CameraInfo make_camera_info(const PinholeCamera& c, std::int64_t stamp_ns, const std::string& frame_id,
                                              const std::string& distortion_model, const std::vector<double>& distortion) {
  sensor_msgs::msg::CameraInfo info;
  info.header().stamp(to_time_msg(stamp_ns));
  info.header().frame_id(frame_id);
  info.height(static_cast<uint32_t>(c.height));
  info.width(static_cast<uint32_t>(c.width));
  info.distortion_model(distortion_model);
  info.d(distortion);
  info.k({c.fx, 0, c.cx, 0, c.fy, c.cy, 0, 0, 1});
  info.r({1, 0, 0, 0, 1, 0, 0, 0, 1});
  info.p({c.fx, 0, c.cx, 0, 0, c.fy, c.cy, 0, 0, 0, 1, 0});
  return info;
}

}  // namespace kestrel::runtime
