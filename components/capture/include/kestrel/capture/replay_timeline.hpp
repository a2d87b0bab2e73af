// When a replayed item is due and which stamp it carries (capture issue: "at recorded speed,
// faster, or stepped; loop optional"). Pure arithmetic on integer nanoseconds, no clock.
//
// Playback starts at wall offset 0 with the earliest recorded item (origin). An item recorded at
// r in pass k (k = 0, 1, ... when looping) is due at
//     due(r, k) = round((r - origin + k * loop_period) / rate_factor)   ns after the start,
// and is stamped either with r itself (stamps: recorded; a loop repeats them) or with
// start_system_ns + due(r, k) (stamps: shifted; time runs on across loops, faster with the rate).
// loop_period = last - origin + one nominal frame interval (the median of the frame intervals),
// so the first frame of the next pass follows the last frame as any frame follows another.
#pragma once

#include <cstdint>
#include <vector>

namespace kestrel::capture {

enum class StampMode { kRecorded, kShifted };

class ReplayTimeline {
 public:
  // rate_factor > 0 (2 = twice the recorded speed); loop_period_ns > 0.
  ReplayTimeline(int64_t origin_ns, int64_t loop_period_ns, double rate_factor);

  int64_t due_ns(int64_t recorded_ns, int pass) const;
  int64_t stamp_ns(int64_t recorded_ns, int pass, StampMode mode, int64_t start_system_ns) const;
  int64_t loop_period_ns() const { return loop_period_ns_; }

 private:
  int64_t origin_ns_;
  int64_t loop_period_ns_;
  double rate_factor_;
};

// The median interval between consecutive stamps (sorted, at least two); 1/30 s for fewer.
int64_t nominal_interval_ns(const std::vector<int64_t>& sorted_stamps_ns);

}  // namespace kestrel::capture
