// PeriodicLoop: deadlines on an exact grid (absolute, no drift), overruns skip whole periods
// instead of bursting, bad arguments refused. No durations are asserted: only the deadline grid
// and lower bounds that a sleep guarantees.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <mutex>
#include <thread>
#include <vector>

#include "kestrel/fc/periodic_loop.hpp"
#include "kestrel/fc/pi_mutex.hpp"

namespace kestrel::fc {
namespace {

// Until the loop has ticked n times (polled; 10 s only bound a broken loop).
bool ticked(const PeriodicLoop& loop, std::uint64_t n) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  while (loop.ticks() < n) {
    if (std::chrono::steady_clock::now() > end) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return true;
}

TEST(PeriodicLoop, DeadlinesLieOnAnExactGrid) {
  std::mutex m;
  std::vector<LoopTiming> ticks;
  PeriodicLoop loop(200.0, 0, [&](const LoopTiming& t) {
    std::lock_guard<std::mutex> l(m);
    ticks.push_back(t);
  });
  loop.start();
  const bool ran = ticked(loop, 20);
  loop.stop();
  ASSERT_TRUE(ran);
  ASSERT_GE(ticks.size(), 20u);
  for (std::size_t i = 1; i < ticks.size(); ++i) {
    const std::int64_t step = ticks[i].deadline_ns - ticks[i - 1].deadline_ns;
    EXPECT_EQ(step % 5000000, 0) << i;  // whole periods of 5 ms, never a drifted one
    EXPECT_GE(step, 5000000);
    EXPECT_GE(ticks[i].woke_ns, ticks[i].deadline_ns);  // never early
  }
}

TEST(PeriodicLoop, OverrunSkipsWholePeriods) {
  std::atomic<int> n{0};
  std::vector<std::int64_t> deadlines;
  PeriodicLoop loop(100.0, 0, [&](const LoopTiming& t) {
    deadlines.push_back(t.deadline_ns);
    if (n++ == 2) std::this_thread::sleep_for(std::chrono::milliseconds(35));  // 3.5 periods
  });
  loop.start();
  const bool ran = ticked(loop, 6);
  loop.stop();
  ASSERT_TRUE(ran);
  EXPECT_GE(loop.skipped_deadlines(), 3u);
  // After the overrun the next deadline is still on the 10 ms grid, at least 4 periods later.
  ASSERT_GE(deadlines.size(), 4u);
  EXPECT_EQ((deadlines[3] - deadlines[2]) % 10000000, 0);
  EXPECT_GE(deadlines[3] - deadlines[2], 40000000);
}

TEST(PeriodicLoop, BadArguments) {
  EXPECT_THROW(PeriodicLoop(0.0, 0, [](const LoopTiming&) {}), std::invalid_argument);
  EXPECT_THROW(PeriodicLoop(50.0, 100, [](const LoopTiming&) {}), std::invalid_argument);
  EXPECT_THROW(PeriodicLoop(50.0, -1, [](const LoopTiming&) {}), std::invalid_argument);
}

TEST(PiMutex, ExcludesLikeAMutex) {
  PiMutex m;
  long counter = 0;
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t)
    threads.emplace_back([&] {
      for (int i = 0; i < 10000; ++i) {
        std::lock_guard<PiMutex> l(m);
        ++counter;
      }
    });
  for (auto& t : threads) t.join();
  EXPECT_EQ(counter, 40000);
  ASSERT_TRUE(m.try_lock());
  bool other_got_it = true;
  std::thread other([&] { other_got_it = m.try_lock(); });
  other.join();
  EXPECT_FALSE(other_got_it);
  m.unlock();
}

}  // namespace
}  // namespace kestrel::fc
