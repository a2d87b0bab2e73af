#include "kestrel/fc/periodic_loop.hpp"

#include <pthread.h>
#include <sched.h>
#include <time.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <stdexcept>

namespace kestrel::fc {

std::int64_t monotonic_ns() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1000000000LL + ts.tv_nsec;
}

double system_time_s() {
  timespec ts{};
  clock_gettime(CLOCK_REALTIME, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

PeriodicLoop::PeriodicLoop(double rate_hz, int realtime_priority, std::function<void(const LoopTiming&)> tick)
    : priority_(realtime_priority), tick_(std::move(tick)) {
  if (!(rate_hz > 0.0 && rate_hz <= 10000.0)) throw std::invalid_argument("periodic loop: rate must be in (0, 10000] Hz");
  if (realtime_priority < 0 || realtime_priority > 99)
    throw std::invalid_argument("periodic loop: realtime priority must be 0 (normal) or 1..99");
  period_ns_ = static_cast<std::int64_t>(std::llround(1e9 / rate_hz));
}

PeriodicLoop::~PeriodicLoop() { stop(); }

void PeriodicLoop::start() {
  if (running_.exchange(true)) return;
  thread_ = std::thread([this] { run(); });
}

void PeriodicLoop::stop() {
  running_ = false;
  if (thread_.joinable()) thread_.join();
}

std::string PeriodicLoop::scheduling_error() const {
  return scheduling_known_.load() ? scheduling_error_ : std::string();
}

void PeriodicLoop::run() {
  if (priority_ > 0) {
    sched_param param{};
    param.sched_priority = priority_;
    const int rc = pthread_setschedparam(pthread_self(), SCHED_FIFO, &param);
    if (rc != 0) scheduling_error_ = "SCHED_FIFO " + std::to_string(priority_) + ": " + std::strerror(rc);
  }
  scheduling_known_ = true;
  std::int64_t deadline = monotonic_ns() + period_ns_;
  while (running_.load()) {
    timespec ts{};
    ts.tv_sec = static_cast<time_t>(deadline / 1000000000LL);
    ts.tv_nsec = static_cast<long>(deadline % 1000000000LL);
    while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr) == EINTR) {
    }
    if (!running_.load()) break;
    LoopTiming timing{deadline, monotonic_ns()};
    tick_(timing);
    ++ticks_;
    deadline += period_ns_;
    const std::int64_t now = monotonic_ns();
    if (now > deadline) {  // overran whole periods: skip them, keep the phase
      const std::int64_t missed = (now - deadline) / period_ns_ + 1;
      deadline += missed * period_ns_;
      skipped_ += static_cast<std::uint64_t>(missed);
    }
  }
}

}  // namespace kestrel::fc
