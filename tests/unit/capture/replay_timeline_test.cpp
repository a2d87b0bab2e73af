#include <gtest/gtest.h>

#include <stdexcept>

#include "kestrel/capture/replay_timeline.hpp"

namespace kestrel::capture {
namespace {

constexpr int64_t kOrigin = 1305031102160407000LL;

// 30 Hz frames (33.333333 ms apart) played at 2x: due every 16.666667 ms from the start.
TEST(ReplayTimeline, RateFactorScalesTheRecordedOffsets) {
  const ReplayTimeline t(kOrigin, 100'000'000, 2.0);
  EXPECT_EQ(t.due_ns(kOrigin, 0), 0);
  EXPECT_EQ(t.due_ns(kOrigin + 33'333'333, 0), 16'666'667);  // 16666666.5 rounds up
  EXPECT_EQ(t.due_ns(kOrigin + 66'666'667, 0), 33'333'334);  // 33333333.5 rounds up
  // Half speed: twice as long.
  const ReplayTimeline slow(kOrigin, 100'000'000, 0.5);
  EXPECT_EQ(slow.due_ns(kOrigin + 33'333'333, 0), 66'666'666);
}

// Pass k adds k loop periods (then divides by the rate).
TEST(ReplayTimeline, LoopPassesFollowEachOther) {
  const ReplayTimeline t(kOrigin, 3'000'000'000LL, 1.0);
  EXPECT_EQ(t.due_ns(kOrigin, 1), 3'000'000'000LL);
  EXPECT_EQ(t.due_ns(kOrigin + 5, 2), 6'000'000'005LL);
  const ReplayTimeline fast(kOrigin, 3'000'000'000LL, 4.0);
  EXPECT_EQ(fast.due_ns(kOrigin + 1'000'000'000LL, 1), 1'000'000'000LL);  // (1 s + 3 s) / 4
}

TEST(ReplayTimeline, StampsRecordedOrShifted) {
  const ReplayTimeline t(kOrigin, 1'000'000'000, 2.0);
  const int64_t start = 1'700'000'000'000'000'000LL;
  // Recorded: the file's stamp, in every pass.
  EXPECT_EQ(t.stamp_ns(kOrigin + 40'000'000, 0, StampMode::kRecorded, start), kOrigin + 40'000'000);
  EXPECT_EQ(t.stamp_ns(kOrigin + 40'000'000, 3, StampMode::kRecorded, start), kOrigin + 40'000'000);
  // Shifted: when it is due on the wall clock: start + (40 ms + 3 * 1 s) / 2.
  EXPECT_EQ(t.stamp_ns(kOrigin + 40'000'000, 0, StampMode::kShifted, start), start + 20'000'000);
  EXPECT_EQ(t.stamp_ns(kOrigin + 40'000'000, 3, StampMode::kShifted, start), start + 1'520'000'000);
}

TEST(ReplayTimeline, NominalIntervalIsTheMedian) {
  // 30 Hz with one 100 ms gap (two frames lost): the median ignores it.
  EXPECT_EQ(nominal_interval_ns({0, 33'333'333, 66'666'666, 166'666'666, 199'999'999}), 33'333'333);
  EXPECT_EQ(nominal_interval_ns({0, 10}), 10);
  EXPECT_EQ(nominal_interval_ns({5}), 33'333'333);  // one frame: assume 30 Hz
}

TEST(ReplayTimeline, RejectsNonsense) {
  EXPECT_THROW(ReplayTimeline(0, 1, 0.0), std::invalid_argument);
  EXPECT_THROW(ReplayTimeline(0, 0, 1.0), std::invalid_argument);
}

}  // namespace
}  // namespace kestrel::capture
