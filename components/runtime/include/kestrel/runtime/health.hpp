// What a process reports about itself on system/health at 1 Hz: state, counters, timings,
// per-topic rates, loop latency, CPU and memory. Thread safe: any thread may count or time.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "kestrel/common/stats.hpp"

namespace kestrel::runtime {

enum class HealthState : uint8_t { Starting = 0, Running = 1, Degraded = 2, Error = 3, Stopping = 4 };
const char* to_string(HealthState s);

// Counts of one topic endpoint, updated by Publisher/Subscriber.
struct TopicCounters {
  std::string topic;
  bool publish = true;
  uint64_t count = 0;    // since start
  uint64_t dropped = 0;  // since start (queue overflow, failed writes, ...)
};

class Health {
 public:
  Health();

  void set_state(HealthState state);
  HealthState state() const;
  // Sets last_error and (unless already worse) the state Degraded; logs the message once per change.
  void report_error(const std::string& message);
  void clear_error();
  // A data problem the process survives (a corrupt frame, a NaN pose, a stale input): counted
  // under `counter` (if not empty) and under "errors" every time, but reported as last_error
  // (state Degraded, logged) at most once per report_period_s of now_s, so a 30 Hz stream of bad
  // frames is counted in full and logged once a second. Returns whether this one was reported.
  bool data_error(const std::string& counter, const std::string& message, double now_s,
                  double report_period_s = 1.0);
  // Bad input is a data problem, not a broken process: once no data_error has come for
  // clear_after_s, a Degraded state goes back to Running and last_error is cleared.
  void clear_data_error_if_quiet(double now_s, double clear_after_s = 10.0);

  // A named event count, cumulative ("frames_dropped_no_pose").
  void count(const std::string& name, uint64_t n = 1);
  // Sets a cumulative count kept elsewhere (a library's own counters).
  void set_counter(const std::string& name, uint64_t value);
  uint64_t counter(const std::string& name) const;
  // A duration sample in milliseconds ("cluster"); the report gives p50/p99/max of the last period.
  void record_ms(const std::string& name, double ms);
  // Loop callback latency, recorded by the node's event loop.
  void record_loop_ms(double ms);

  // Topic endpoints register once and then count through the returned pointer.
  std::shared_ptr<TopicCounters> add_topic(const std::string& topic, bool publish);
  void topic_event(TopicCounters& t, bool dropped);

  struct TopicRate {
    std::string topic;
    bool publish;
    double rate_hz;
    uint64_t count;
    uint64_t dropped;
  };
  struct TimingReport {
    std::string name;
    Percentiles ms;
  };
  struct Report {
    HealthState state;
    std::string last_error;
    Percentiles loop_ms;
    std::vector<TopicRate> topics;
    std::vector<std::pair<std::string, uint64_t>> counters;
    std::vector<TimingReport> timings;
  };
  // Summarises the period since the previous call (rates, timings) and starts a new one.
  Report take_report(double period_s);

 private:
  mutable std::mutex mutex_;
  HealthState state_ = HealthState::Starting;
  std::string last_error_;
  double last_data_error_s_ = -1e300;   // now_s of the latest data_error
  double last_data_report_s_ = -1e300;  // ... and of the latest one reported
  std::map<std::string, uint64_t> counters_;
  std::map<std::string, std::vector<double>> timings_;
  std::vector<double> loop_ms_;
  std::vector<std::shared_ptr<TopicCounters>> topics_;
  std::map<const TopicCounters*, uint64_t> count_at_last_report_;
};

}  // namespace kestrel::runtime
