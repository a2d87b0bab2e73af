// Maps the flight controller's timestamps (time since its boot) onto the companion computer's
// system clock, so vehicle/odometry carries the time the FC measured the state, in the clock every
// other stamp in Kestrel uses (DESIGN.md §4).
//
// One-way minimum-delay filter: each message gives offset_sample = t_received - t_fc, which is the
// true offset plus that message's transport delay (>= 0). The estimate follows the smallest sample:
// a lower sample replaces it at once; otherwise it rises by at most max_drift (s/s) times the time
// since the last update, so it tracks a clock that runs slow without following delay spikes. A
// sample more than reset_threshold_s above the estimate (or an FC clock that jumps back: a reboot)
// restarts the estimate. The mapped stamp is never later than the time of reception.
// Its error is the smallest transport delay seen (UDP loopback: tens of microseconds); for serial
// links the caller subtracts the frame's transmission time (bytes * 10 / baud) from t_received.
//
// Not thread safe (the bridge holds it under its lock).
#pragma once

#include <cstdint>

namespace kestrel::fc {

struct ClockMapperConfig {
  double max_drift = 1e-4;         // s/s the estimate may rise per second (crystal drift is ~1e-5)
  double reset_threshold_s = 0.5;  // a sample this far above the estimate restarts it
  void validate() const;           // throws std::invalid_argument naming the field
};

class ClockMapper {
 public:
  explicit ClockMapper(ClockMapperConfig config = {});

  // t_fc_s: the FC's timestamp (s since its boot); t_received_s: system clock at reception.
  // Returns the FC's timestamp on the system clock.
  double map(double t_fc_s, double t_received_s);

  bool initialised() const { return initialised_; }
  double offset_s() const { return offset_s_; }   // system = fc + offset
  std::uint64_t resets() const { return resets_; }  // restarts after the first sample

 private:
  ClockMapperConfig config_;
  bool initialised_ = false;
  double offset_s_ = 0.0;
  double last_update_s_ = 0.0;
  double last_fc_s_ = 0.0;
  std::uint64_t resets_ = 0;
};

}  // namespace kestrel::fc
