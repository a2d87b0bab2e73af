#include "kestrel/recording/playback.hpp"

#include <algorithm>
#include <set>

namespace kestrel::recording {

namespace {

const RegistryTopic* find(const std::vector<RegistryTopic>& registry, const std::string& name) {
  for (const auto& t : registry) {
    if (t.name == name) return &t;
  }
  return nullptr;
}

// "/uav1/vehicle/odometry" -> ("uav1", "vehicle/odometry"); false if not of that form.
bool split_topic(const std::string& topic, std::string* vehicle, std::string* name) {
  if (topic.size() < 4 || topic[0] != '/') return false;
  const auto slash = topic.find('/', 1);
  if (slash == std::string::npos || slash == 1 || slash + 1 >= topic.size()) return false;
  *vehicle = topic.substr(1, slash - 1);
  *name = topic.substr(slash + 1);
  return true;
}

bool listed(const std::vector<std::string>& names, const std::string& topic, const std::string& name) {
  return std::find(names.begin(), names.end(), name) != names.end() ||
         std::find(names.begin(), names.end(), topic) != names.end();
}

}  // namespace

PlayPlan plan_playback(const McapReader& file, const std::vector<RegistryTopic>& registry,
                       const std::vector<std::string>& topics, const std::vector<std::string>& exclude) {
  PlayPlan plan;
  std::set<std::string> vehicles;
  std::set<std::string> found;
  for (const auto& [id, c] : file.channels()) {
    std::string vehicle, name;
    const bool ours = split_topic(c.topic, &vehicle, &name);
    if (!topics.empty() && !listed(topics, c.topic, name)) continue;
    if (listed(exclude, c.topic, name)) continue;
    found.insert(c.topic);
    found.insert(name);
    auto problem = [&](const std::string& what) {
      plan.problems.push_back(file.path() + ": offset " + std::to_string(c.record_offset) + ": channel " +
                              std::to_string(id) + " (" + c.topic + "): " + what);
    };
    const RegistryTopic* reg = ours ? find(registry, name) : nullptr;
    if (reg == nullptr) {
      problem("not a topic of Kestrel's registry (expected /<vehicle>/<registry name>); leave it out with --exclude");
      continue;
    }
    if (c.message_encoding != "cdr") {
      problem("message encoding '" + c.message_encoding + "': only cdr can be published");
      continue;
    }
    const auto schema = file.schemas().find(c.schema_id);
    if (schema == file.schemas().end()) {
      problem("schema " + std::to_string(c.schema_id) + " is not in the file");
      continue;
    }
    const std::string& enc = schema->second.encoding;
    if (enc != "ros2msg" && enc != "ros2idl" && enc != "omgidl") {
      problem("unknown schema encoding '" + enc + "' (known: ros2msg, ros2idl, omgidl)");
      continue;
    }
    // omgidl names types "pkg::msg::Name"; ROS 2's encodings "pkg/msg/Name".
    std::string type = schema->second.name;
    for (std::size_t p; (p = type.find("::")) != std::string::npos;) type.replace(p, 2, "/");
    if (type != reg->ros_type) {
      problem("recorded as " + schema->second.name + ", but the registry's type of " + name + " is " + reg->ros_type);
      continue;
    }
    PlayChannel pc;
    pc.channel_id = id;
    pc.topic = c.topic;
    pc.name = name;
    pc.vehicle = vehicle;
    pc.qos = reg->qos;
    const auto meta = c.metadata.find(kQosMetadataKey);
    if (meta != c.metadata.end()) {
      std::string why;
      if (auto q = parse_offered_qos_profiles(meta->second, &why)) {
        pc.qos = *q;
        pc.qos_recorded = true;
      } else {
        problem(why);
        continue;
      }
    }
    vehicles.insert(vehicle);
    plan.channels.push_back(pc);
  }
  for (const auto& t : topics) {
    if (found.count(t) == 0) plan.problems.push_back(file.path() + ": no channel " + t + " in the recording");
  }
  if (vehicles.size() > 1) {
    std::string list;
    for (const auto& v : vehicles) list += (list.empty() ? "" : ", ") + v;
    plan.problems.push_back(file.path() + ": channels of several vehicles (" + list + "): play one with --topics");
  }
  if (!vehicles.empty()) plan.vehicle = *vehicles.begin();
  return plan;
}

}  // namespace kestrel::recording
