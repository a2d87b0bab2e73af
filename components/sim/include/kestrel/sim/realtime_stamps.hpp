// Stamps for the simulator's messages on the clock every Kestrel stamp uses (CLOCK_REALTIME,
// DESIGN.md §4), for a sim time that runs on CLOCK_MONOTONIC.
//
// Sim time is monotonic time since the physics loop started: it never jumps, so the vehicle and
// the agents move smoothly whatever the system clock does. Stamping sim time t as
// "realtime at start + t" is right only while the two clocks keep their offset. When the realtime
// clock is stepped - chrony or NTP correcting a companion computer that booted without a
// real-time clock, or a virtual machine resumed after a pause - every later stamp is off by the
// step, while kestrel-fc-bridge (its ClockMapper follows steps) stamps odometry on the stepped
// clock. Seen once in the system benchmark (accelerating seed 12): a 5 s step at start-up, every
// depth frame 5 s older than the newest odometry, perception dropping all of them as
// pose_too_old, and the planner waiting for obstacles for the whole flight.
//
// So the offset realtime - monotonic is measured again at every physics batch and the stamps
// follow it. A change beyond step_threshold_ns is counted as a step (reported in health); a
// smaller one (NTP slewing, at most 0.5 ms/s) is followed silently. A measurement whose two
// monotonic reads bracketing the realtime read lie further apart than max_read_gap_ns (the thread
// was preempted between them) is ignored.
#pragma once

#include <cstdint>

namespace kestrel::sim {

class RealtimeStamps {
 public:
  // The clocks read together when sim time 0 began.
  RealtimeStamps(int64_t realtime_ns, int64_t monotonic_ns, int64_t step_threshold_ns = 20'000'000,
                 int64_t max_read_gap_ns = 1'000'000);

  // A measurement: monotonic before, realtime, monotonic after. Returns the step (ns) when the
  // offset moved by more than step_threshold_ns since the last accepted measurement, else 0.
  int64_t measure(int64_t monotonic_before_ns, int64_t realtime_ns, int64_t monotonic_after_ns);

  // The realtime stamp of sim time t_s (seconds since sim time 0).
  int64_t stamp_ns(double t_s) const;

  uint64_t steps() const { return steps_; }
  int64_t offset_ns() const { return offset_ns_; }  // realtime - monotonic, as last measured

 private:
  int64_t start_monotonic_ns_;
  int64_t offset_ns_;
  int64_t step_threshold_ns_;
  int64_t max_read_gap_ns_;
  uint64_t steps_ = 0;
};

}  // namespace kestrel::sim
