// The topic registry: every topic Kestrel uses, with its type and QoS, written once
// (topics.def). Processes name topics only through these constants:
//   kestrel::runtime::Publisher<sensor_msgs::msg::Image> pub(node, kestrel::topics::depth_image);
// The CLI looks them up by name with find_topic(). On the wire a topic is
// "rt/<vehicle>/<name>", as ROS 2 names it.
//
// This header forward-declares the message classes; include the generated header of a type
// (e.g. "sensor_msgs/msg/Image.h") where you use it. No Fast DDS header is included here.
#pragma once

#include <string>
#include <vector>

#include "kestrel/runtime/qos.hpp"

#define KESTREL_TYPE(pkg, Name) \
  namespace pkg::msg {          \
  class Name;                   \
  }
#include "kestrel/runtime/types.def"
#undef KESTREL_TYPE

namespace kestrel::runtime {

// The DDS type name of a message class: "<package>::msg::dds_::<Name>_".
template <class T>
struct TypeName;

#define KESTREL_TYPE(pkg, Name)                                                        \
  template <>                                                                          \
  struct TypeName<pkg::msg::Name> {                                                    \
    static constexpr const char* dds = #pkg "::msg::dds_::" #Name "_";                 \
    static constexpr const char* ros = #pkg "/msg/" #Name;                             \
  };
#include "kestrel/runtime/types.def"
#undef KESTREL_TYPE

struct TopicInfo {
  std::string name;           // below rt/<vehicle>/, e.g. "camera/depth/image_rect_raw"
  std::string dds_type_name;  // e.g. "sensor_msgs::msg::dds_::Image_"
  std::string ros_type_name;  // e.g. "sensor_msgs/msg/Image"
  Qos qos;
  // Host-local topics (large samples such as depth images) are carried by a participant of
  // their own where the DDS profile defines one ("kestrel_local"), and never leave the host.
  bool host_local = false;
};

inline constexpr bool kScope_network = false;
inline constexpr bool kScope_host = true;

template <class T>
struct Topic {
  TopicInfo info;
};

// All registered topics, in registry order.
const std::vector<TopicInfo>& all_topics();
// By registry name ("vehicle/odometry") or wire name ("rt/uav1/vehicle/odometry"); nullptr if unknown.
const TopicInfo* find_topic(const std::string& name);
// "rt/<vehicle>/<name>".
std::string wire_name(const std::string& vehicle, const std::string& topic);

}  // namespace kestrel::runtime

namespace kestrel::topics {
#define KESTREL_TOPIC(id, name, pkg, Type, preset, scope)                                           \
  inline const runtime::Topic<pkg::msg::Type> id{{name, runtime::TypeName<pkg::msg::Type>::dds,     \
                                                  runtime::TypeName<pkg::msg::Type>::ros,          \
                                                  runtime::qos::preset, runtime::kScope_##scope}};
#include "kestrel/runtime/topics.def"
#undef KESTREL_TOPIC
}  // namespace kestrel::topics
