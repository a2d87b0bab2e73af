#include "capture_messages.hpp"

#include <cstring>

#include "kestrel/runtime/convert.hpp"

namespace kestrel::capture::process {

void fill_image(const DepthFrame& frame, const std::string& frame_id, sensor_msgs::msg::Image* msg) {
  const PinholeCamera& c = frame.camera.pinhole;
  msg->header().stamp(runtime::to_time_msg(frame.stamp_ns));
  msg->header().frame_id(frame_id);
  msg->height(static_cast<uint32_t>(c.height));
  msg->width(static_cast<uint32_t>(c.width));
  msg->encoding("16UC1");
  msg->is_bigendian(0);
  msg->step(static_cast<uint32_t>(c.width * 2));
  auto& data = msg->data();
  data.resize(frame.depth_mm.size() * 2);
  std::memcpy(data.data(), frame.depth_mm.data(), data.size());
}

sensor_msgs::msg::CameraInfo make_camera_info(const CameraModel& camera, int64_t stamp_ns, const std::string& frame_id) {
  const PinholeCamera& c = camera.pinhole;
  sensor_msgs::msg::CameraInfo info;
  info.header().stamp(runtime::to_time_msg(stamp_ns));
  info.header().frame_id(frame_id);
  info.height(static_cast<uint32_t>(c.height));
  info.width(static_cast<uint32_t>(c.width));
  info.distortion_model(camera.distortion_model);
  info.d(std::vector<double>(camera.distortion.begin(), camera.distortion.end()));
  info.k({c.fx, 0, c.cx, 0, c.fy, c.cy, 0, 0, 1});
  info.r({1, 0, 0, 0, 1, 0, 0, 0, 1});
  info.p({c.fx, 0, c.cx, 0, 0, c.fy, c.cy, 0, 0, 0, 1, 0});
  return info;
}

nav_msgs::msg::Odometry make_odometry(const PoseSample& p) {
  nav_msgs::msg::Odometry m;
  m.header().stamp(runtime::to_time_msg(p.stamp_ns));
  m.header().frame_id(kWorldFrame);
  m.child_frame_id(kBodyFrame);
  m.pose().pose().position(runtime::to_point(p.position_m));
  m.pose().pose().orientation(runtime::to_quaternion(p.q_world_body));
  m.twist().twist().linear(runtime::to_vector3(p.velocity_body_mps));
  m.twist().twist().angular(runtime::to_vector3(p.angular_velocity_body_radps));
  return m;
}

}  // namespace kestrel::capture::process
