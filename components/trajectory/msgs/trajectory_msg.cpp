#include "kestrel/trajectory/trajectory_msg.hpp"

#include <utility>
#include <vector>

#include "kestrel/runtime/convert.hpp"

namespace kestrel::trajectory {

Trajectory from_msg(const kestrel_msgs::msg::BsplineTrajectory& msg) {
  Trajectory t;
  t.trajectory_id = msg.trajectory_id();
  t.start_time_s = runtime::to_seconds(msg.start_time());
  t.degree = msg.degree();
  t.knot_span_s = msg.knot_span_s();
  t.control_points.reserve(msg.control_points().size());
  for (const auto& p : msg.control_points()) t.control_points.push_back(runtime::from_msg(p));
  t.yaw_control_points = msg.yaw_control_points();
  return t;
}

void to_msg(const Trajectory& trajectory, kestrel_msgs::msg::BsplineTrajectory* msg) {
  msg->trajectory_id(trajectory.trajectory_id);
  msg->start_time(runtime::to_time_msg(trajectory.start_time_s));
  msg->degree(static_cast<uint8_t>(trajectory.degree));
  msg->knot_span_s(trajectory.knot_span_s);
  std::vector<geometry_msgs::msg::Point> points;
  points.reserve(trajectory.control_points.size());
  for (const Eigen::Vector3d& p : trajectory.control_points) points.push_back(runtime::to_point(p));
  msg->control_points(std::move(points));
  msg->yaw_control_points(trajectory.yaw_control_points);
}

}  // namespace kestrel::trajectory
