// RealtimeStamps: sim time on the monotonic clock, stamped on the realtime clock, following a
// step of the realtime clock. Every expected stamp is worked out by hand from the clock readings.
#include "kestrel/sim/realtime_stamps.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

namespace kestrel::sim {
namespace {

constexpr int64_t kS = 1'000'000'000;  // ns per s

TEST(RealtimeStamps, StampIsRealtimeAtStartPlusSimTime) {
  // Realtime 1797289630.000 s when monotonic read 5000 s.
  RealtimeStamps stamps(1797289630 * kS, 5000 * kS);
  EXPECT_EQ(stamps.stamp_ns(0.0), 1797289630 * kS);
  EXPECT_EQ(stamps.stamp_ns(2.5), 1797289632 * kS + kS / 2);
  EXPECT_EQ(stamps.steps(), 0u);
}

TEST(RealtimeStamps, FollowsAStepOfTheRealtimeClock) {
  RealtimeStamps stamps(1797289630 * kS, 5000 * kS);
  // 3 s of monotonic time later the realtime clock reads 5 s more than that: a +5 s step.
  // The measurement's monotonic reads are 3.000000 and 3.000002 s in; their middle is 3.000001.
  const int64_t before = 5003 * kS, after = 5003 * kS + 2000;
  const int64_t realtime = 1797289638 * kS + 1000;  // 630 + 3 + 5 s, at the middle read
  EXPECT_EQ(stamps.measure(before, realtime, after), 5 * kS);
  EXPECT_EQ(stamps.steps(), 1u);
  // Sim time 3.2 s is now 630 + 3.2 + 5 = 638.2 s on the stepped clock (the one the bridge's
  // odometry is stamped on); without the step it would have been 633.2 s.
  EXPECT_EQ(stamps.stamp_ns(3.2), 1797289638 * kS + kS / 5);
}

TEST(RealtimeStamps, FollowsSlewingSilentlyAndCountsOnlySteps) {
  RealtimeStamps stamps(1000 * kS, 0);
  // NTP slewing: 0.5 ms/s for 10 s gives 5 ms, under the 20 ms threshold.
  EXPECT_EQ(stamps.measure(10 * kS, 1010 * kS + 5'000'000, 10 * kS), 0);
  EXPECT_EQ(stamps.steps(), 0u);
  EXPECT_EQ(stamps.stamp_ns(10.0), 1010 * kS + 5'000'000);
  // A step back by 2 s is a step too.
  EXPECT_EQ(stamps.measure(20 * kS, 1018 * kS + 5'000'000, 20 * kS), -2 * kS);
  EXPECT_EQ(stamps.steps(), 1u);
  EXPECT_EQ(stamps.stamp_ns(21.0), 1019 * kS + 5'000'000);
}

TEST(RealtimeStamps, IgnoresAMeasurementTheThreadWasPreemptedIn) {
  RealtimeStamps stamps(1000 * kS, 0);
  // 30 ms between the two monotonic reads: the realtime read could be anywhere in them.
  EXPECT_EQ(stamps.measure(10 * kS, 1010 * kS + 30'000'000, 10 * kS + 30'000'000), 0);
  EXPECT_EQ(stamps.steps(), 0u);
  EXPECT_EQ(stamps.offset_ns(), 1000 * kS);
  // Monotonic going backwards between reads is not a measurement either.
  EXPECT_EQ(stamps.measure(10 * kS, 1015 * kS, 10 * kS - 1), 0);
  EXPECT_EQ(stamps.offset_ns(), 1000 * kS);
}

TEST(RealtimeStamps, RefusesANonPositiveThreshold) {
  EXPECT_THROW(RealtimeStamps(0, 0, 0), std::invalid_argument);
  EXPECT_THROW(RealtimeStamps(0, 0, 1, 0), std::invalid_argument);
}

}  // namespace
}  // namespace kestrel::sim
