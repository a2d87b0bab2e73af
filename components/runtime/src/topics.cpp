#include "kestrel/runtime/topics.hpp"

namespace kestrel::runtime {

const std::vector<TopicInfo>& all_topics() {
  static const std::vector<TopicInfo> topics = {
#define KESTREL_TOPIC(id, name, pkg, Type, preset, scope) kestrel::topics::id.info,
#include "kestrel/runtime/topics.def"
#undef KESTREL_TOPIC
  };
  return topics;
}

const TopicInfo* find_topic(const std::string& name) {
  for (const auto& t : all_topics()) {
    if (t.name == name) return &t;
    // A wire name: rt/<vehicle>/<name>.
    if (name.size() > t.name.size() + 4 && name.compare(0, 3, "rt/") == 0 &&
        name.compare(name.size() - t.name.size(), t.name.size(), t.name) == 0 &&
        name[name.size() - t.name.size() - 1] == '/') {
      std::string vehicle = name.substr(3, name.size() - t.name.size() - 4);
      if (!vehicle.empty() && vehicle.find('/') == std::string::npos) return &t;
    }
  }
  return nullptr;
}

std::string wire_name(const std::string& vehicle, const std::string& topic) { return "rt/" + vehicle + "/" + topic; }

}  // namespace kestrel::runtime
