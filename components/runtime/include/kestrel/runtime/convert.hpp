// Conversions between message types and the plain C++ / Eigen types libraries use.
// Includes generated message headers (Fast CDR only, no Fast DDS).
#pragma once

#include <Eigen/Geometry>
#include <cstdint>

#include "builtin_interfaces/msg/Time.h"
#include "geometry_msgs/msg/Point.h"
#include "geometry_msgs/msg/Pose.h"
#include "geometry_msgs/msg/Quaternion.h"
#include "geometry_msgs/msg/Vector3.h"

namespace kestrel::runtime {

builtin_interfaces::msg::Time to_time_msg(int64_t ns_since_epoch);
builtin_interfaces::msg::Time to_time_msg(double seconds_since_epoch);
int64_t to_ns(const builtin_interfaces::msg::Time& t);
double to_seconds(const builtin_interfaces::msg::Time& t);

geometry_msgs::msg::Point to_point(const Eigen::Vector3d& p);
geometry_msgs::msg::Vector3 to_vector3(const Eigen::Vector3d& v);
geometry_msgs::msg::Quaternion to_quaternion(const Eigen::Quaterniond& q);
geometry_msgs::msg::Pose to_pose(const Eigen::Isometry3d& T);

Eigen::Vector3d from_msg(const geometry_msgs::msg::Point& p);
Eigen::Vector3d from_msg(const geometry_msgs::msg::Vector3& v);
Eigen::Quaterniond from_msg(const geometry_msgs::msg::Quaternion& q);
Eigen::Isometry3d from_msg(const geometry_msgs::msg::Pose& pose);

// True if every component is finite (rejects NaN poses before they reach a library).
bool is_finite(const geometry_msgs::msg::Point& p);
bool is_finite(const geometry_msgs::msg::Quaternion& q);

}  // namespace kestrel::runtime
