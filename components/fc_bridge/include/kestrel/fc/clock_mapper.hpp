// Maps the flight controller's timestamps (time since its boot) onto the companion computer's
// system clock, so vehicle/odometry carries the time the FC measured the state, in the clock every
// other stamp in Kestrel uses (DESIGN.md §4).
//
// One-way minimum-delay filter: each message gives offset_sample = t_received - t_fc, which is the
// true offset plus that message's transport delay (>= 0). The estimate is the smallest sample of
// the last window_s of receptions: a lower sample takes over at once, delay spikes shorter than the
// window are ignored, and a drifting or shifted offset is followed within one window. A sample more
// than reset_threshold_s above the estimate, or an FC clock that goes back by more than a second
// (a reboot), restarts the estimate at once. The mapped stamp is never later than the reception.
// Its error is the smallest transport delay in the window (UDP loopback: tens of microseconds);
// for serial links the caller subtracts the frame's transmission time (bytes * 10 / baud).
//
// Not thread safe (the bridge holds it under its lock).
#pragma once

#include <cstdint>
#include <deque>
#include <utility>

namespace kestrel::fc {

struct ClockMapperConfig {
  double window_s = 2.0;           // the minimum is taken over this much reception time
  double reset_threshold_s = 0.5;  // a sample this far above the estimate restarts it
  void validate() const;           // throws std::invalid_argument naming the field
};

class ClockMapper {
 public:
  explicit ClockMapper(ClockMapperConfig config = {});

  // t_fc_s: the FC's timestamp (s since its boot); t_received_s: system clock at reception.
  // Returns the FC's timestamp on the system clock.
  double map(double t_fc_s, double t_received_s);

  bool initialised() const { return !window_.empty(); }
  double offset_s() const { return window_.empty() ? 0.0 : window_.front().second; }  // system = fc + offset
  std::uint64_t resets() const { return resets_; }  // restarts after the first sample

 private:
  ClockMapperConfig config_;
  // (reception time, offset sample), offsets strictly increasing: front is the window's minimum.
  std::deque<std::pair<double, double>> window_;
  double last_fc_s_ = 0.0;
  std::uint64_t resets_ = 0;
};

}  // namespace kestrel::fc
