// The FC-clock -> system-clock map: the windowed minimum-delay estimate, spikes ignored, shifts
// and drift followed within a window, resets on reboot and large jumps.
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
  // A later, slower message is mapped with the 2 ms estimate, not its own 8 ms.
  EXPECT_NEAR(m.map(10.02, 10.02 + kOffset + 0.008), 10.022 + kOffset, 1e-6);
  EXPECT_NEAR(m.offset_s(), kOffset + 0.002, 1e-6);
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
  // The error is the smallest delay in a 2 s window of 200 samples: 0.5 ms plus at most a few
  // tenths of a millisecond, against 3.5 ms for the mean delay (mapping by reception time).
  EXPECT_LT(worst_error, 0.0008);
  EXPECT_GE(worst_error, 0.0005 - 1e-6);
}

TEST(ClockMapper, DelaySpikesAreIgnoredAShiftIsFollowedWithinTheWindow) {
  ClockMapperConfig c;
  c.window_s = 1.0;
  ClockMapper m(c);
  for (int i = 0; i <= 100; ++i) m.map(0.01 * i, kOffset + 0.01 * i + 0.001);  // 1 s at 1 ms delay
  // From now on every message is 200 ms later (below the 0.5 s reset threshold): for the rest of
  // the window the old minimum holds, then the estimate moves to the new offset.
  double at_half = 0, after = 0;
  for (int i = 101; i <= 300; ++i) {
    const double t_fc = 0.01 * i;
    const double mapped = m.map(t_fc, kOffset + t_fc + 0.201);
    if (i == 150) at_half = mapped - (kOffset + t_fc);
    if (i == 300) after = mapped - (kOffset + t_fc);
  }
  EXPECT_NEAR(at_half, 0.001, 1e-6);
  EXPECT_NEAR(after, 0.201, 1e-6);
  EXPECT_EQ(m.resets(), 0u);
}

TEST(ClockMapper, FollowsASlowFcClock) {
  ClockMapper m;
  // The FC clock runs 50 ppm slow: the offset grows 50 us per s.
  double worst_error = 0.0;
  for (int i = 0; i <= 6000; ++i) {
    const double t_sys = kOffset + 0.1 * i;
    const double t_fc = 0.1 * i * (1.0 - 5e-5);
    const double mapped = m.map(t_fc, t_sys + 0.001);  // 1 ms transport delay
    worst_error = std::max(worst_error, std::abs(mapped - t_sys));
  }
  // After 600 s the offset has grown by 30 ms; the map stays within the delay plus one window's drift.
  EXPECT_LT(worst_error, 0.001 + 2.0 * 5e-5 + 1e-6);
}

TEST(ClockMapper, RebootAndLargeJumpReset) {
  ClockMapper m;
  m.map(500.0, 500.0 + kOffset);
  EXPECT_EQ(m.resets(), 0u);
  // FC rebooted: its clock starts again near zero.
  EXPECT_NEAR(m.map(0.5, 501.0 + kOffset), 501.0 + kOffset, 1e-6);
  EXPECT_EQ(m.resets(), 1u);
  // The system clock stepped forward by 10 s (NTP), or the FC paused: beyond reset_threshold_s, restart.
  EXPECT_NEAR(m.map(0.6, 511.1 + kOffset), 511.1 + kOffset, 1e-6);
  EXPECT_EQ(m.resets(), 2u);
}

TEST(ClockMapper, ConfigValidation) {
  ClockMapperConfig c;
  c.window_s = 0;
  EXPECT_THROW(ClockMapper{c}, std::invalid_argument);
  c = {};
  c.reset_threshold_s = 0;
  EXPECT_THROW(ClockMapper{c}, std::invalid_argument);
}

}  // namespace
}  // namespace kestrel::fc
