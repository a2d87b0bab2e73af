#include <gtest/gtest.h>

#include <stdexcept>

#include "kestrel/capture/stream_health.hpp"

namespace kestrel::capture {
namespace {

TEST(Backoff, DoublesUpToTheCapAndResets) {
  Backoff b(0.5, 8.0);
  EXPECT_EQ(b.next_s(), 0.5);
  EXPECT_EQ(b.next_s(), 1.0);
  EXPECT_EQ(b.next_s(), 2.0);
  EXPECT_EQ(b.next_s(), 4.0);
  EXPECT_EQ(b.next_s(), 8.0);
  EXPECT_EQ(b.next_s(), 8.0);
  EXPECT_EQ(b.attempts(), 6);
  b.reset();
  EXPECT_EQ(b.next_s(), 0.5);
  for (int i = 0; i < 200; ++i) b.next_s();  // no overflow after many attempts
  EXPECT_EQ(b.next_s(), 8.0);
  EXPECT_THROW(Backoff(0.0, 1.0), std::invalid_argument);
  EXPECT_THROW(Backoff(2.0, 1.0), std::invalid_argument);
}

TEST(FrameGapCounter, CountsMissingNumbers) {
  FrameGapCounter g;
  EXPECT_EQ(g.observe(100), 0u);  // first frame: nothing known before it
  EXPECT_EQ(g.observe(101), 0u);
  EXPECT_EQ(g.observe(104), 2u);  // 102, 103 lost
  EXPECT_EQ(g.observe(104), 0u);  // a repeat is not a loss
  EXPECT_EQ(g.observe(3), 0u);    // counter restarted (reconnect)
  EXPECT_EQ(g.observe(10), 6u);
  EXPECT_EQ(g.lost(), 8u);
  g.restart();
  EXPECT_EQ(g.observe(50), 0u);
}

}  // namespace
}  // namespace kestrel::capture
