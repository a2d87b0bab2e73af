#include "kestrel/capture/stream_health.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace kestrel::capture {

Backoff::Backoff(double initial_s, double max_s) : initial_s_(initial_s), max_s_(max_s) {
  if (!(initial_s > 0.0) || !(max_s >= initial_s) || !std::isfinite(max_s)) {
    throw std::invalid_argument("back-off: need 0 < initial_s <= max_s");
  }
}

double Backoff::next_s() {
  const double d = std::min(max_s_, initial_s_ * std::ldexp(1.0, std::min(attempts_, 60)));
  ++attempts_;
  return d;
}

uint64_t FrameGapCounter::observe(uint64_t n) {
  uint64_t gap = 0;
  if (last_ && n > *last_ + 1) gap = n - *last_ - 1;
  last_ = n;
  lost_ += gap;
  return gap;
}

}  // namespace kestrel::capture
