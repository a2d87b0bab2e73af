#include "kestrel/common/stats.hpp"

#include <gtest/gtest.h>

TEST(Stats, NearestRankPercentiles) {
  std::vector<double> v;
  for (int i = 1; i <= 100; ++i) v.push_back(i);  // 1..100
  EXPECT_DOUBLE_EQ(kestrel::percentile(v, 0.5), 50.0);
  EXPECT_DOUBLE_EQ(kestrel::percentile(v, 0.99), 99.0);
  EXPECT_DOUBLE_EQ(kestrel::percentile(v, 1.0), 100.0);
  EXPECT_DOUBLE_EQ(kestrel::percentile(v, 0.0), 1.0);
  auto s = kestrel::summarize(v);
  EXPECT_DOUBLE_EQ(s.mean, 50.5);
  EXPECT_DOUBLE_EQ(s.max, 100.0);
  EXPECT_EQ(s.count, 100u);
}

TEST(Stats, EmptyGivesZeros) {
  auto s = kestrel::summarize({});
  EXPECT_EQ(s.count, 0u);
  EXPECT_EQ(s.p99, 0.0);
}

TEST(Stats, WindowKeepsTheMostRecent) {
  kestrel::SampleWindow w(3);
  for (double x : {100.0, 1.0, 2.0, 3.0}) w.add(x);
  auto s = w.summarize();
  EXPECT_EQ(s.count, 3u);
  EXPECT_DOUBLE_EQ(s.max, 3.0);
}
