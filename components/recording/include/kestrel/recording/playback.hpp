// What `kestrel play` plays from a recording, checked before anything is published, and when
// each message is due. No DDS: the registry comes in as plain entries.
//
// A channel is playable when its topic is "/<vehicle>/<registry name>", its message encoding is
// cdr, its schema is ros2msg / ros2idl / omgidl named as the registry's type for that topic. Its
// QoS is the recorded offered_qos_profiles (else the registry's). Every channel that is selected
// and not playable is a problem naming the file and the channel record's offset.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "kestrel/recording/mcap_reader.hpp"
#include "kestrel/recording/qos_metadata.hpp"

namespace kestrel::recording {

struct RegistryTopic {
  std::string name;      // "vehicle/odometry"
  std::string ros_type;  // "nav_msgs/msg/Odometry"
  RecordedQos qos;
};

struct PlayChannel {
  uint16_t channel_id = 0;
  std::string topic;    // as recorded, "/uav1/vehicle/odometry"
  std::string name;     // the registry's, "vehicle/odometry"
  std::string vehicle;  // as recorded, "uav1"
  RecordedQos qos;
  bool qos_recorded = false;  // false: the recording had none, the registry's is used
};

struct PlayPlan {
  std::vector<PlayChannel> channels;
  std::vector<std::string> problems;  // empty: everything selected can be played
  std::string vehicle;                // the recording's (one per file)
};

// topics: registry or recorded names to play (empty: every channel); exclude: names to leave out.
PlayPlan plan_playback(const McapReader& file, const std::vector<RegistryTopic>& registry,
                       const std::vector<std::string>& topics, const std::vector<std::string>& exclude);

// Recorded log time <-> time since playback started, at a rate (2: twice as fast).
struct PlaybackTimeline {
  uint64_t origin_ns = 0;  // the log time that plays at 0
  double rate = 1.0;
  double due_s(uint64_t log_time) const {
    return log_time <= origin_ns ? 0.0 : 1e-9 * static_cast<double>(log_time - origin_ns) / rate;
  }
  uint64_t recorded_ns(double elapsed_s) const {
    return origin_ns + static_cast<uint64_t>(elapsed_s * rate * 1e9 + 0.5);
  }
};

}  // namespace kestrel::recording
