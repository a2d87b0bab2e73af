#include "kestrel/capture/replay_timeline.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace kestrel::capture {

ReplayTimeline::ReplayTimeline(int64_t origin_ns, int64_t loop_period_ns, double rate_factor)
    : origin_ns_(origin_ns), loop_period_ns_(loop_period_ns), rate_factor_(rate_factor) {
  if (!(rate_factor > 0.0) || !std::isfinite(rate_factor)) throw std::invalid_argument("rate_factor must be > 0");
  if (loop_period_ns <= 0) throw std::invalid_argument("loop period must be > 0");
}

int64_t ReplayTimeline::due_ns(int64_t recorded_ns, int pass) const {
  // Recorded offsets fit a double exactly (< 2^53 ns = 104 days), so the only rounding is the division's.
  const double offset = static_cast<double>(recorded_ns - origin_ns_) + static_cast<double>(pass) * loop_period_ns_;
  return std::llround(offset / rate_factor_);
}

int64_t ReplayTimeline::stamp_ns(int64_t recorded_ns, int pass, StampMode mode, int64_t start_system_ns) const {
  return mode == StampMode::kRecorded ? recorded_ns : start_system_ns + due_ns(recorded_ns, pass);
}

int64_t nominal_interval_ns(const std::vector<int64_t>& s) {
  if (s.size() < 2) return 33'333'333;
  std::vector<int64_t> d(s.size() - 1);
  for (std::size_t i = 1; i < s.size(); ++i) d[i - 1] = s[i] - s[i - 1];
  std::nth_element(d.begin(), d.begin() + d.size() / 2, d.end());
  return std::max<int64_t>(1, d[d.size() / 2]);
}

}  // namespace kestrel::capture
