#include "capture_messages.hpp"


#include "kestrel/runtime/convert.hpp"
#include "kestrel/runtime/depth_image.hpp"

namespace kestrel::capture::process {

void fill_image(const DepthFrame& frame, const std::string& frame_id, sensor_msgs::msg::Image* msg) {
  const PinholeCamera& c = frame.camera.pinhole;
  runtime::fill_depth_image(frame.depth_mm, c.width, c.height, frame.stamp_ns, frame_id, msg);
}

sensor_msgs::msg::CameraInfo make_camera_info(const CameraModel& camera, int64_t stamp_ns, const std::string& frame_id) {
  return runtime::make_camera_info(camera.pinhole, stamp_ns, frame_id, camera.distortion_model,
                                   std::vector<double>(camera.distortion.begin(), camera.distortion.end()));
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
