#include "kestrel/runtime/convert.hpp"

#include <cmath>

namespace kestrel::runtime {

builtin_interfaces::msg::Time to_time_msg(int64_t ns) {
  builtin_interfaces::msg::Time t;
  int64_t sec = ns / 1000000000LL;
  int64_t rem = ns % 1000000000LL;
  if (rem < 0) {
    rem += 1000000000LL;
    sec -= 1;
  }
  t.sec(static_cast<int32_t>(sec));
  t.nanosec(static_cast<uint32_t>(rem));
  return t;
}

builtin_interfaces::msg::Time to_time_msg(double s) { return to_time_msg(static_cast<int64_t>(std::llround(s * 1e9))); }

int64_t to_ns(const builtin_interfaces::msg::Time& t) {
  return static_cast<int64_t>(t.sec()) * 1000000000LL + static_cast<int64_t>(t.nanosec());
}

double to_seconds(const builtin_interfaces::msg::Time& t) { return static_cast<double>(t.sec()) + 1e-9 * t.nanosec(); }

geometry_msgs::msg::Point to_point(const Eigen::Vector3d& p) {
  geometry_msgs::msg::Point m;
  m.x(p.x());
  m.y(p.y());
  m.z(p.z());
  return m;
}

geometry_msgs::msg::Vector3 to_vector3(const Eigen::Vector3d& v) {
  geometry_msgs::msg::Vector3 m;
  m.x(v.x());
  m.y(v.y());
  m.z(v.z());
  return m;
}

geometry_msgs::msg::Quaternion to_quaternion(const Eigen::Quaterniond& q) {
  geometry_msgs::msg::Quaternion m;
  m.x(q.x());
  m.y(q.y());
  m.z(q.z());
  m.w(q.w());
  return m;
}

geometry_msgs::msg::Pose to_pose(const Eigen::Isometry3d& T) {
  geometry_msgs::msg::Pose m;
  m.position(to_point(T.translation()));
  m.orientation(to_quaternion(Eigen::Quaterniond(T.linear())));
  return m;
}

Eigen::Vector3d from_msg(const geometry_msgs::msg::Point& p) { return {p.x(), p.y(), p.z()}; }
Eigen::Vector3d from_msg(const geometry_msgs::msg::Vector3& v) { return {v.x(), v.y(), v.z()}; }
Eigen::Quaterniond from_msg(const geometry_msgs::msg::Quaternion& q) { return {q.w(), q.x(), q.y(), q.z()}; }

Eigen::Isometry3d from_msg(const geometry_msgs::msg::Pose& pose) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = from_msg(pose.orientation()).normalized().toRotationMatrix();
  T.translation() = from_msg(pose.position());
  return T;
}

bool is_finite(const geometry_msgs::msg::Point& p) {
  return std::isfinite(p.x()) && std::isfinite(p.y()) && std::isfinite(p.z());
}

bool is_finite(const geometry_msgs::msg::Quaternion& q) {
  return std::isfinite(q.x()) && std::isfinite(q.y()) && std::isfinite(q.z()) && std::isfinite(q.w());
}

}  // namespace kestrel::runtime
