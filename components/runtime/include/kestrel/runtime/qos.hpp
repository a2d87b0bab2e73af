// QoS presets (DESIGN.md §3), independent of Fast DDS so the registry header stays light.
#pragma once

#include <cstdint>
#include <string>

namespace kestrel::runtime {

struct Qos {
  enum class Reliability : uint8_t { BestEffort, Reliable };
  enum class Durability : uint8_t { Volatile, TransientLocal };
  Reliability reliability = Reliability::BestEffort;
  Durability durability = Durability::Volatile;
  int depth = 1;  // KEEP_LAST depth (per instance for keyed topics)
  bool keyed = false;  // many instances (one per component) share the topic

  std::string describe() const;  // "best effort, keep last 5, volatile"
};

namespace qos {
// Sensor data: newest matters, an old sample is worth nothing: best effort, keep last 5, volatile.
inline Qos sensor() { return {Qos::Reliability::BestEffort, Qos::Durability::Volatile, 5}; }
inline Qos best_effort(int depth) { return {Qos::Reliability::BestEffort, Qos::Durability::Volatile, depth}; }
inline Qos reliable(int depth) { return {Qos::Reliability::Reliable, Qos::Durability::Volatile, depth}; }
// Late joiners get the last `depth` samples (goal, trajectory, status, octree).
inline Qos latched(int depth) { return {Qos::Reliability::Reliable, Qos::Durability::TransientLocal, depth}; }
// Keyed topics (system/health): the latest sample of each instance, for late joiners too.
inline Qos keyed_latest() { return {Qos::Reliability::Reliable, Qos::Durability::TransientLocal, 1, true}; }
}  // namespace qos

}  // namespace kestrel::runtime
