#include "kestrel/recording/qos_metadata.hpp"

#include <yaml-cpp/yaml.h>

namespace kestrel::recording {

namespace {

// RMW_DURATION_INFINITE as rosbag2 writes it for "no deadline / lifespan / lease".
YAML::Node infinite_duration() {
  YAML::Node d;
  d["sec"] = 9223372036LL;
  d["nsec"] = 854775807LL;
  return d;
}

// rmw's enums: 0 system default, then (reliability) 1 reliable / 2 best effort, (durability)
// 1 transient local / 2 volatile, (history) 1 keep last / 2 keep all.
bool policy_is(const YAML::Node& n, const char* name, int value) {
  if (!n || !n.IsScalar()) return false;
  const std::string s = n.as<std::string>();
  return s == name || s == std::to_string(value);
}

}  // namespace

std::string offered_qos_profiles_yaml(const RecordedQos& qos) {
  YAML::Node p;
  p["history"] = "keep_last";
  p["depth"] = qos.depth;
  p["reliability"] = qos.reliable ? "reliable" : "best_effort";
  p["durability"] = qos.transient_local ? "transient_local" : "volatile";
  p["deadline"] = infinite_duration();
  p["lifespan"] = infinite_duration();
  p["liveliness"] = "automatic";
  p["liveliness_lease_duration"] = infinite_duration();
  p["avoid_ros_namespace_conventions"] = false;
  YAML::Node list(YAML::NodeType::Sequence);
  list.push_back(p);
  return YAML::Dump(list);
}

std::optional<RecordedQos> parse_offered_qos_profiles(const std::string& yaml, std::string* why) {
  try {
    const YAML::Node list = YAML::Load(yaml);
    if (!list.IsSequence() || list.size() == 0 || !list[0].IsMap()) {
      *why = "offered_qos_profiles is not a list of QoS profiles";
      return std::nullopt;
    }
    const YAML::Node p = list[0];
    RecordedQos q;
    q.reliable = policy_is(p["reliability"], "reliable", 1);
    q.transient_local = policy_is(p["durability"], "transient_local", 1);
    q.depth = p["depth"] && p["depth"].IsScalar() ? p["depth"].as<int>() : 0;
    if (q.depth <= 0) q.depth = 10;  // keep_all / unset: rosbag2 plays such topics with its default depth 10
    return q;
  } catch (const YAML::Exception& e) {
    *why = std::string("offered_qos_profiles is not valid YAML: ") + e.what();
    return std::nullopt;
  }
}

}  // namespace kestrel::recording
