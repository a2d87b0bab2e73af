#include "kestrel/common/stats.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace kestrel {

double percentile(std::vector<double> samples, double q) {
  if (samples.empty()) return 0.0;
  q = std::clamp(q, 0.0, 1.0);
  // Nearest rank: the smallest value with at least q of the samples at or below it.
  std::size_t rank = static_cast<std::size_t>(std::ceil(q * static_cast<double>(samples.size())));
  rank = std::clamp<std::size_t>(rank, 1, samples.size());
  std::nth_element(samples.begin(), samples.begin() + static_cast<long>(rank - 1), samples.end());
  return samples[rank - 1];
}

Percentiles summarize(const std::vector<double>& samples) {
  Percentiles p;
  p.count = samples.size();
  if (samples.empty()) return p;
  p.p50 = percentile(samples, 0.5);
  p.p99 = percentile(samples, 0.99);
  p.max = *std::max_element(samples.begin(), samples.end());
  p.mean = std::accumulate(samples.begin(), samples.end(), 0.0) / static_cast<double>(samples.size());
  return p;
}

SampleWindow::SampleWindow(std::size_t capacity) : capacity_(capacity == 0 ? 1 : capacity) {
  samples_.reserve(capacity_);
}

void SampleWindow::add(double value) {
  if (samples_.size() < capacity_) {
    samples_.push_back(value);
  } else {
    samples_[next_] = value;
    next_ = (next_ + 1) % capacity_;
  }
}

Percentiles SampleWindow::summarize() const { return kestrel::summarize(samples_); }

void SampleWindow::clear() {
  samples_.clear();
  next_ = 0;
}

}  // namespace kestrel
