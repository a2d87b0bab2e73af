// A channel's QoS as rosbag2 records it: the channel metadata key "offered_qos_profiles", a YAML
// list of the publishers' profiles (rosbag2_storage's format, version 9 and later: policy names as
// strings, durations as {sec, nsec}). Kestrel writes one profile per topic, the registry's.
#pragma once

#include <optional>
#include <string>

namespace kestrel::recording {

struct RecordedQos {
  bool reliable = false;
  bool transient_local = false;
  int depth = 1;  // keep last
};

inline constexpr const char* kQosMetadataKey = "offered_qos_profiles";

std::string offered_qos_profiles_yaml(const RecordedQos& qos);
// The first profile of the list (rosbag2 also wrote integers for the policies before version 9:
// both are read). nullopt when the text is not such a list; the message says why.
std::optional<RecordedQos> parse_offered_qos_profiles(const std::string& yaml, std::string* why);

}  // namespace kestrel::recording
