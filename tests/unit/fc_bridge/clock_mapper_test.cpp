// The FC-clock -> system-clock map: the minimum-delay estimate, its bounded rise, resets.
#include <gtest/gtest.h>

#include <random>

#include "kestrel/fc/clock_mapper.hpp"

namespace kestrel::fc {
namespace {

constexpr double kOffset = 1.7e9;  // system clock = FC boot clock + this

TEST(ClockMapper, FollowsTheSmallestDelay) {
  ClockMapper m;
  // Delays 5 ms, 2 ms, 8 ms: the estimate settles on 2 ms above the true offset.
  EXPECT_NEAR(m.map(10.0, 10.0 + kOffset + 0.005), 10.005 + kOffset, 1e-6);
  EXPECT_NEAR(m.map(10.01, 10.01 + kOffset + 0.002), 10.012 + kOffset, 1e-6);
  // A later, slower message is mapped with the 2 ms estimate (plus drift allowance 1e-4 * 10 ms).
  EXPECT_NEAR(m.map(10.02, 10.02 + kOffset + 0.008), 10.022 + kOffset, 1e-5);
  EXPECT_NEAR(m.offset_s(), kOffset + 0.002, 1e-5);
}

TEST(ClockMapper, MappedStampNeverAfterReception) {
  ClockMapper m;
  std::mt19937 rng(7);
  std::exponential_distribution<double> delay(1.0 / 0.003);
  double worst_error = 0.0;
  for (int i = 0; i < 2000; ++i) {
    const double t_fc = 100.0 + 0.01 * i;
    const double received = t_fc + kOffset + 0.0005 + delay(rng);
    const double mapped = m.map(t_fc, received);
    EXPECT_LE(mapped, received + 1e-6);  // up to rounding at 1.7e9 s
    if (i > 200) worst_error = std::max(worst_error, std::abs(mapped - (t_fc + kOffset)));
  }
  // After warm-up the error is the smallest delay (0.5 ms) plus what the delay tail adds: < 1 ms.
  EXPECT_LT(worst_error, 1e-3);
  EXPECT_GE(worst_error, 0.0005 - 1e-9);
}

TEST(ClockMapper, RiseIsBoundedByDrift) {
  ClockMapperConfig c;
  c.max_drift = 1e-3;
  ClockMapper m(c);
  m.map(0.0, kOffset);
  // Every later sample has 100 ms more delay: the estimate may rise 1e-3 s per second of
  // system time (1.1 s, then 1 s, between receptions) only.
  EXPECT_NEAR(m.map(1.0, 1.0 + kOffset + 0.1) - (1.0 + kOffset), 1.1e-3, 1e-6);
  EXPECT_NEAR(m.map(2.0, 2.0 + kOffset + 0.1) - (2.0 + kOffset), 2.1e-3, 1e-6);
}

TEST(ClockMapper, FollowsASlowFcClock) {
  ClockMapper m;
  // The FC clock runs 50 ppm slow: the offset grows 50 us per s, within the 100 ppm allowance.
  double worst_error = 0.0;
  for (int i = 0; i <= 600; ++i) {
    const double t_sys = kOffset + i;
    const double t_fc = i * (1.0 - 5e-5);
    const double mapped = m.map(t_fc, t_sys + 0.001);  // 1 ms transport delay
    worst_error = std::max(worst_error, std::abs(mapped - t_sys));
  }
  // After 600 s the offset has grown by 30 ms; the map stays within the 1 ms delay.
  EXPECT_LT(worst_error, 0.0011);
}

TEST(ClockMapper, RebootAndLargeJumpReset) {
  ClockMapper m;
  m.map(500.0, 500.0 + kOffset);
  EXPECT_EQ(m.resets(), 0u);
  // FC rebooted: its clock starts again near zero.
  EXPECT_NEAR(m.map(0.5, 501.0 + kOffset), 501.0 + kOffset, 1e-6);
  EXPECT_EQ(m.resets(), 1u);
  // The system clock stepped forward by 10 s (NTP): beyond reset_threshold_s, restart.
  EXPECT_NEAR(m.map(0.6, 511.1 + kOffset), 511.1 + kOffset, 1e-6);
  EXPECT_EQ(m.resets(), 2u);
}

TEST(ClockMapper, ConfigValidation) {
  ClockMapperConfig c;
  c.max_drift = -1;
  EXPECT_THROW(ClockMapper{c}, std::invalid_argument);
  c = {};
  c.reset_threshold_s = 0;
  EXPECT_THROW(ClockMapper{c}, std::invalid_argument);
}

}  // namespace
}  // namespace kestrel::fc
