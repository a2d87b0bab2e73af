// kestrel-fc-bridge: between the library's plain types and the topics' message types.
#pragma once

#include "kestrel/fc/bridge.hpp"
#include "kestrel_msgs/msg/PositionSetpoint.h"
#include "kestrel_msgs/msg/VehicleCommand.h"
#include "kestrel_msgs/msg/VehicleCommandAck.h"
#include "kestrel_msgs/msg/VehicleStatus.h"
#include "nav_msgs/msg/Odometry.h"

namespace kestrel::fc::process {

constexpr const char* kWorldFrame = "world";    // ENU
constexpr const char* kBodyFrame = "base_link"; // FLU

CommandRequest from_msg(const kestrel_msgs::msg::VehicleCommand& m);

nav_msgs::msg::Odometry to_msg(const VehicleOdometry& o);
kestrel_msgs::msg::PositionSetpoint to_msg(const Setpoint& s);
kestrel_msgs::msg::VehicleStatus to_msg(const BridgeStatus& s, double now_s);
kestrel_msgs::msg::VehicleCommandAck to_msg(const CommandReply& r, double now_s);

}  // namespace kestrel::fc::process
