// A Kestrel process's presence on DDS: one participant, an event loop, timers and health.
//
// Threads: Fast DDS delivers samples on its own threads; by default Subscriber hands them to
// this node's event loop, so a component's callbacks and timers all run on the one thread
// that calls spin(), one at a time, and need no locks. Health is published from a thread of
// its own, so a stuck loop still reports (its loop latency shows it).
#pragma once

#include <chrono>
#include <functional>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <string>
#include <vector>

#include "kestrel/runtime/health.hpp"
#include "kestrel/runtime/topics.hpp"

namespace kestrel::runtime {

namespace detail {
class Participant;
class Reader;
}  // namespace detail

struct NodeOptions {
  std::string component;         // "perception"; the binary is kestrel-<component>
  std::string instance;          // health key; defaults to component
  std::string vehicle = "uav1";  // topic namespace rt/<vehicle>/...
  int domain_id = 0;
  std::string dds_profile = "shm";  // "shm", "udp" or a path to a Fast DDS XML profile
  std::string config_dir;           // where config/dds/<profile>.xml is looked up
  bool publish_health = true;       // false for CLI tools
  bool exclusive = true;            // one instance per name: lock file + health check
  bool track_discovery = false;     // keep a table of discovered endpoints (CLI)
  // now_s()/now_ns() follow rt/<vehicle>/clock (a replay's time, `kestrel play --clock`) instead
  // of the system clock; 0 until the first clock sample. Timers keep running on the steady clock.
  bool recorded_clock = false;
  // Announced with the participants (discovery properties), e.g. a recorder's reader counts.
  std::vector<std::pair<std::string, std::string>> properties;
  // > 0: each participant, once created, waits up to this long until it knows every reader of
  // every recorder on the domain (`kestrel record` announces how many it has), so the writers made
  // afterwards reach the recorder from their first sample. Env KESTREL_WAIT_FOR_RECORDER.
  double wait_for_recorder_s = 0.0;
};

// Properties `kestrel record` announces, and what KESTREL_WAIT_FOR_RECORDER means
// ("true": 10 s, "false" / "" / "0": no wait, a number: seconds). Throws StartupError if neither.
inline constexpr const char* kRecorderProperty = "kestrel.recorder";                // its id
inline constexpr const char* kRecorderReadersProperty = "kestrel.recorder.readers.";  // + profile: count
double parse_wait_for_recorder(const std::string& value);
// True when the options' DDS profile defines the host-local participant ("kestrel_local"), which
// then carries host-local topics; else the main one does. Throws StartupError (unusable profile).
bool profile_has_local_participant(const NodeOptions& options);

// Thrown for start-up failures that are not configuration errors (a second instance,
// an unreadable DDS profile, a participant that cannot be created): one line.
class StartupError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class Node {
 public:
  explicit Node(NodeOptions options);
  ~Node();
  Node(const Node&) = delete;
  Node& operator=(const Node&) = delete;

  const NodeOptions& options() const { return options_; }
  const std::string& instance() const { return options_.instance; }
  Health& health() { return *health_; }

  // Runs fn on the loop thread, in order. Safe from any thread.
  void post(std::function<void()> fn);
  // Runs fn on the loop thread every period (fixed rate; a late tick is not made up twice).
  void every(std::chrono::nanoseconds period, std::function<void()> fn);
  template <class Rep, class Period>
  void every(std::chrono::duration<Rep, Period> period, std::function<void()> fn) {
    every(std::chrono::duration_cast<std::chrono::nanoseconds>(period), std::move(fn));
  }
  // Runs the event loop until request_stop() (SIGINT/SIGTERM in run_component); returns its code.
  int spin();
  // Safe from any thread and from the signal-handling thread.
  void request_stop(int exit_code = 0);
  bool stop_requested() const;

  // The participant that carries a topic: the host-local one for host-local topics when the
  // DDS profile defines one (created on first use), else the node's main participant.
  detail::Participant& participant_for(const TopicInfo& topic);
  detail::Participant& participant() { return *participant_; }
  // Every participant this node has created (the main one first).
  std::vector<detail::Participant*> participants();

 private:
  struct Loop;
  NodeOptions options_;
  std::unique_ptr<Health> health_;
  std::unique_ptr<Loop> loop_;
  std::unique_ptr<detail::Participant> participant_;
  std::mutex local_mutex_;
  std::unique_ptr<detail::Participant> local_participant_;
  int local_profile_ = -1;  // -1 not looked up yet, 0 none in the profile, 1 defined
  struct HealthPublisher;
  std::unique_ptr<HealthPublisher> health_publisher_;
  std::shared_ptr<detail::Reader> clock_reader_;
  int lock_fd_ = -1;
};

// Seconds since the Unix epoch, system clock (DESIGN.md §4: stamps come from it), or the replay's
// recorded clock in a process whose node was made with recorded_clock.
double now_s();
int64_t now_ns();
// The system clock always (process uptimes, wall-time measurements).
int64_t system_now_ns();

}  // namespace kestrel::runtime
