#include "kestrel/runtime/health.hpp"

#include <gtest/gtest.h>

using namespace kestrel::runtime;

TEST(Health, ReportSummarisesThePeriodAndStartsANewOne) {
  Health h;
  auto pub = h.add_topic("camera/depth/image_rect_raw", true);
  for (int i = 0; i < 60; ++i) h.topic_event(*pub, false);
  h.topic_event(*pub, true);
  for (int i = 1; i <= 100; ++i) h.record_ms("cluster", i);
  h.count("frames_dropped_no_pose", 2);
  h.count("frames_dropped_no_pose");
  auto r = h.take_report(2.0);
  ASSERT_EQ(r.topics.size(), 1u);
  EXPECT_DOUBLE_EQ(r.topics[0].rate_hz, 30.0);  // 60 samples over 2 s
  EXPECT_EQ(r.topics[0].dropped, 1u);
  ASSERT_EQ(r.timings.size(), 1u);
  EXPECT_DOUBLE_EQ(r.timings[0].ms.p50, 50.0);
  EXPECT_DOUBLE_EQ(r.timings[0].ms.p99, 99.0);
  EXPECT_EQ(h.counter("frames_dropped_no_pose"), 3u);
  // Next period: no new samples -> rate 0, timings empty, counters cumulative.
  auto r2 = h.take_report(1.0);
  EXPECT_DOUBLE_EQ(r2.topics[0].rate_hz, 0.0);
  EXPECT_EQ(r2.timings[0].ms.count, 0u);
  EXPECT_EQ(r2.counters[0].second, 3u);
}

TEST(Health, ErrorsDegradeAndClear) {
  Health h;
  h.set_state(HealthState::Running);
  h.report_error("odometry stale for 0.4 s");
  EXPECT_EQ(h.state(), HealthState::Degraded);
  EXPECT_EQ(h.take_report(1).last_error, "odometry stale for 0.4 s");
  h.clear_error();
  EXPECT_EQ(h.state(), HealthState::Running);
}

TEST(Health, DataErrorsAreCountedInFullReportedOnceASecondAndClearAfterQuiet) {
  Health h;
  h.set_state(HealthState::Running);
  // A 30 Hz stream of bad frames for 2 s: 60 counted, reported at t = 0 and t = 1 only.
  int reported = 0;
  for (int k = 0; k < 60; ++k) reported += h.data_error("frames_dropped_bad_size", "bad frame " + std::to_string(k), k / 30.0);
  EXPECT_EQ(reported, 2);
  EXPECT_EQ(h.counter("frames_dropped_bad_size"), 60u);
  EXPECT_EQ(h.counter("errors"), 60u);
  EXPECT_EQ(h.state(), HealthState::Degraded);
  EXPECT_EQ(h.take_report(1).last_error, "bad frame 30");  // the one reported at t = 1 s
  // The last one came at 59/30 s: still degraded 10 s after it, running again just past that.
  h.clear_data_error_if_quiet(59.0 / 30.0 + 10.0);
  EXPECT_EQ(h.state(), HealthState::Degraded);
  h.clear_data_error_if_quiet(59.0 / 30.0 + 10.01);
  EXPECT_EQ(h.state(), HealthState::Running);
  EXPECT_EQ(h.take_report(1).last_error, "");
  // An error state is not a data problem: it stays.
  h.set_state(HealthState::Error);
  h.clear_data_error_if_quiet(100.0);
  EXPECT_EQ(h.state(), HealthState::Error);
}
