// The micro-benchmarks' timing loop: `work` once to warm up, then `blocks` timed runs of it; each
// block's wall time divided by the units of work it did (frames parsed, steps simulated) gives
// the nanoseconds per unit whose percentiles are returned.
#pragma once

#include <chrono>
#include <vector>

#include "kestrel/common/stats.hpp"

namespace kestrel::bench {

template <class F>
Percentiles time_blocks(int blocks, double units_per_block, F&& work) {
  using Clock = std::chrono::steady_clock;
  std::vector<double> ns_per_unit;
  work();  // warm-up
  for (int b = 0; b < blocks; ++b) {
    const auto t0 = Clock::now();
    work();
    ns_per_unit.push_back(std::chrono::duration<double, std::nano>(Clock::now() - t0).count() / units_per_block);
  }
  return summarize(ns_per_unit);
}

}  // namespace kestrel::bench
