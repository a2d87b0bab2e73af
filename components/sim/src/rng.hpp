// Internal: a small, fully specified random generator (SplitMix64) and uniform draws written out
// here, so a seed gives the same world on every compiler and standard library (the std::
// distributions are implementation-defined).
#pragma once

#include <cstdint>

namespace kestrel::sim {

inline uint64_t mix64(uint64_t z) {
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

// A seed for one purpose (static obstacles, agent k, ...) derived from the world seed.
inline uint64_t derive_seed(uint64_t seed, uint64_t stream) { return mix64(seed * 0x9E3779B97F4A7C15ULL + stream); }

class Rng {
 public:
  explicit Rng(uint64_t seed) : state_(seed) {}
  uint64_t next() {
    state_ += 0x9E3779B97F4A7C15ULL;
    return mix64(state_);
  }
  // Uniform in [0, 1).
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  // Uniform integer in [0, n).
  uint64_t below(uint64_t n) { return static_cast<uint64_t>(uniform() * static_cast<double>(n)); }

 private:
  uint64_t state_;
};

}  // namespace kestrel::sim
