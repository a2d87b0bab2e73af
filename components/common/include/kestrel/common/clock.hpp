// The clocks the health reports and benchmarks time with: seconds on the steady clock (for ages,
// timeouts and rate limits; never a stamp, which is CLOCK_REALTIME, DESIGN.md §4), milliseconds
// between steady-clock points, and this thread's CPU time (on a shared machine the wall clock
// also counts the time a thread spent waiting for a core).
#pragma once

#include <chrono>
#include <ctime>

namespace kestrel {

using SteadyClock = std::chrono::steady_clock;

// Seconds on the steady clock, from an arbitrary origin.
inline double steady_s() { return std::chrono::duration<double>(SteadyClock::now().time_since_epoch()).count(); }

inline double ms_between(SteadyClock::time_point from, SteadyClock::time_point to) {
  return std::chrono::duration<double, std::milli>(to - from).count();
}

inline double ms_since(SteadyClock::time_point from) { return ms_between(from, SteadyClock::now()); }

// This thread's CPU time, ms, from an arbitrary origin.
inline double thread_cpu_ms() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return 1e3 * static_cast<double>(ts.tv_sec) + 1e-6 * static_cast<double>(ts.tv_nsec);
}

}  // namespace kestrel
