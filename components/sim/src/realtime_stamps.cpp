#include "kestrel/sim/realtime_stamps.hpp"

#include <cmath>
#include <cstdlib>
#include <stdexcept>

namespace kestrel::sim {

RealtimeStamps::RealtimeStamps(int64_t realtime_ns, int64_t monotonic_ns, int64_t step_threshold_ns,
                               int64_t max_read_gap_ns)
    : start_monotonic_ns_(monotonic_ns),
      offset_ns_(realtime_ns - monotonic_ns),
      step_threshold_ns_(step_threshold_ns),
      max_read_gap_ns_(max_read_gap_ns) {
  if (step_threshold_ns <= 0) throw std::invalid_argument("RealtimeStamps: step_threshold_ns must be > 0");
  if (max_read_gap_ns <= 0) throw std::invalid_argument("RealtimeStamps: max_read_gap_ns must be > 0");
}

int64_t RealtimeStamps::measure(int64_t monotonic_before_ns, int64_t realtime_ns, int64_t monotonic_after_ns) {
  const int64_t gap = monotonic_after_ns - monotonic_before_ns;
  if (gap < 0 || gap > max_read_gap_ns_) return 0;
  const int64_t offset = realtime_ns - (monotonic_before_ns + gap / 2);
  const int64_t change = offset - offset_ns_;
  offset_ns_ = offset;
  if (std::llabs(change) <= step_threshold_ns_) return 0;
  ++steps_;
  return change;
}

int64_t RealtimeStamps::stamp_ns(double t_s) const {
  return start_monotonic_ns_ + offset_ns_ + static_cast<int64_t>(std::llround(t_s * 1e9));
}

}  // namespace kestrel::sim
