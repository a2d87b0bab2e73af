// The mission sequencer's plain types <-> the topics an operator's tool reads and writes:
// vehicle/status, vehicle/odometry, vehicle/command(_ack), planner/goal, system/health.
// Includes generated message headers (Fast CDR only, no Fast DDS). Stateless, thread safe.
#pragma once

#include "geometry_msgs/msg/PoseStamped.h"
#include "kestrel/mission/component_watch.hpp"
#include "kestrel/mission/vehicle_types.hpp"
#include "kestrel_msgs/msg/VehicleCommand.h"
#include "kestrel_msgs/msg/VehicleCommandAck.h"
#include "kestrel_msgs/msg/VehicleStatus.h"
#include "nav_msgs/msg/Odometry.h"

namespace kestrel::mission {

VehicleState from_msg(const kestrel_msgs::msg::VehicleStatus& m);
// Position from the pose; velocity rotated from the body frame (the twist's) into the world.
VehicleOdometry from_msg(const nav_msgs::msg::Odometry& m);
CommandAck from_msg(const kestrel_msgs::msg::VehicleCommandAck& m);
ComponentState component_state(uint8_t health_state);

kestrel_msgs::msg::VehicleCommand to_msg(const CommandRequest& c, double now_s);
// A goal in the world frame (identity orientation), stamped now.
geometry_msgs::msg::PoseStamped goal_msg(const Eigen::Vector3d& goal_m, double now_s);

}  // namespace kestrel::mission
