// A dedicated thread that calls a function at a fixed rate with absolute deadlines
// (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME)): deadline k is start + k * period, so sleep
// and work times never accumulate into drift, and a late tick does not delay the next deadline.
// When a tick overruns a whole period, the missed deadlines are skipped (counted), never made up
// in a burst. Optionally SCHED_FIFO (needs CAP_SYS_NICE; refused priorities are reported).
// The setpoint stream runs on it: the node's general loop shares its thread with DDS callbacks.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <string>
#include <thread>

namespace kestrel::fc {

struct LoopTiming {
  std::int64_t deadline_ns = 0;  // CLOCK_MONOTONIC
  std::int64_t woke_ns = 0;      // CLOCK_MONOTONIC, when the thread woke for it
};

class PeriodicLoop {
 public:
  // realtime_priority 0: normal scheduling; 1..99: SCHED_FIFO. Throws std::invalid_argument on bad values.
  PeriodicLoop(double rate_hz, int realtime_priority, std::function<void(const LoopTiming&)> tick);
  ~PeriodicLoop();  // stops
  PeriodicLoop(const PeriodicLoop&) = delete;
  PeriodicLoop& operator=(const PeriodicLoop&) = delete;

  void start();
  void stop();  // returns after the current tick; at most one period

  std::uint64_t ticks() const { return ticks_.load(); }
  std::uint64_t skipped_deadlines() const { return skipped_.load(); }
  // Empty when the scheduling request was granted, else why not ("SCHED_FIFO 50: Operation not permitted").
  std::string scheduling_error() const;

 private:
  void run();
  std::int64_t period_ns_;
  int priority_;
  std::function<void(const LoopTiming&)> tick_;
  std::thread thread_;
  std::atomic<bool> running_{false};
  std::atomic<std::uint64_t> ticks_{0}, skipped_{0};
  std::string scheduling_error_;
  std::atomic<bool> scheduling_known_{false};
};

std::int64_t monotonic_ns();
double system_time_s();  // CLOCK_REALTIME, the clock of every Kestrel stamp

}  // namespace kestrel::fc
