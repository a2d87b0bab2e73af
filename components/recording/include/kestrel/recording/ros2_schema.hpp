// The schema text of a message type as rosbag2's MCAP storage writes it (rosbag2_cpp's
// LocalMessageDefinitionSource), so Foxglove and `ros2 bag` decode Kestrel's recordings:
//   - standard ROS 2 types (std_msgs, sensor_msgs, ...): encoding "ros2msg", ROS 2 Jazzy's own .msg
//     text (vendored in components/recording/ros2msg/, embedded at build time) followed by every
//     dependency, each after a line of 80 '=' and "MSG: <pkg>/<Name>", depth first, in sorted order;
//   - Kestrel's own types (kestrel_msgs): encoding "ros2idl", the embedded IDL files (idl/), each
//     after 80 '=' and "IDL: <pkg>/msg/<Name>", with the include guards taken out (Foxglove's IDL
//     parser reads #include lines but no other preprocessor directive).
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <string_view>

namespace kestrel::recording {

struct SchemaText {
  std::string name;      // "sensor_msgs/msg/Image"
  std::string encoding;  // "ros2msg" or "ros2idl"
  std::string data;
};

// Looks up a definition's text by resource name ("std_msgs/msg/Header"); nullopt if unknown.
using DefinitionLookup = std::function<std::optional<std::string>(const std::string& name)>;

// The rosbag2 concatenations, on any source of texts (the unit tests feed rosbag2's own fixtures).
// Throw std::runtime_error naming the definition that is missing.
std::string concatenate_ros2msg(const std::string& type, const DefinitionLookup& msg_files);
std::string concatenate_ros2idl(const std::string& type, const DefinitionLookup& idl_files);

// The schema Kestrel records for a ROS type name ("nav_msgs/msg/Odometry"): ros2msg when ROS 2's
// .msg text is vendored, else ros2idl from the embedded IDL. Throws std::runtime_error if neither.
SchemaText schema_for(const std::string& ros_type);

// IDL text without #ifndef / #define / #endif lines (include guards).
std::string strip_include_guards(std::string_view idl);

}  // namespace kestrel::recording
