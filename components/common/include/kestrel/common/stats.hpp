// Distributions and rates for health reports and benchmarks.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace kestrel {

struct Percentiles {
  double p50 = 0.0;
  double p99 = 0.0;
  double max = 0.0;
  double mean = 0.0;
  std::size_t count = 0;
};

// Nearest-rank percentiles of a set of samples (q in [0, 1]); an empty set gives zeros.
double percentile(std::vector<double> samples, double q);
Percentiles summarize(const std::vector<double>& samples);

// The most recent `capacity` samples; summarize() reads them. Not thread safe.
class SampleWindow {
 public:
  explicit SampleWindow(std::size_t capacity = 4096);
  void add(double value);
  Percentiles summarize() const;
  std::size_t size() const { return samples_.size(); }
  void clear();

 private:
  std::vector<double> samples_;
  std::size_t capacity_;
  std::size_t next_ = 0;
};

}  // namespace kestrel
