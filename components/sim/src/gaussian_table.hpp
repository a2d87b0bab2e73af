// Internal: standard normal deviates from 16 random bits by table look-up: entry k is the
// quantile Phi^-1((k + 0.5) / 65536), so a uniform index gives a normal deviate discretised
// into equal-probability cells (tails truncated at +-4.32 sigma; variance 0.99998). One look-up
// per pixel instead of a Box-Muller transform keeps noise at ~1 ns per pixel.
#pragma once

#include <cstdint>

namespace kestrel::sim {

constexpr int kGaussianTableBits = 16;

// The table (built once, thread-safe static initialisation).
const float* gaussian_table();
// Phi^-1(p) for 0 < p < 1 to double precision (Acklam's approximation refined by Halley steps).
double normal_quantile(double p);

}  // namespace kestrel::sim
