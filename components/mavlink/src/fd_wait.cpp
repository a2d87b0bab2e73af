#include "fd_wait.hpp"

#include <poll.h>

#include <cerrno>
#include <cmath>
#include <ctime>
#include <stdexcept>
#include <string>
#include <thread>

namespace kestrel::mavlink::io {

Clock::time_point deadline_after(double timeout_s, const char* what) {
  if (!(timeout_s >= 0.0) || !std::isfinite(timeout_s)) {
    throw std::invalid_argument(std::string(what) + ": timeout must be a finite number of seconds >= 0, got " +
                                std::to_string(timeout_s));
  }
  return Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(timeout_s));
}

WaitResult wait_fd(int fd, short events, Clock::time_point deadline) {
  for (;;) {
    const auto remaining = std::chrono::duration_cast<std::chrono::nanoseconds>(deadline - Clock::now());
    const long long ns = remaining.count() > 0 ? remaining.count() : 0;
    timespec ts{};
    ts.tv_sec = static_cast<time_t>(ns / 1000000000LL);
    ts.tv_nsec = static_cast<long>(ns % 1000000000LL);
    pollfd p{};
    p.fd = fd;
    p.events = events;
    const int r = ::ppoll(&p, 1, &ts, nullptr);
    if (r < 0) {
      if (errno == EINTR) continue;
      return WaitResult::kError;
    }
    if (r == 0) return WaitResult::kTimeout;
    if ((p.revents & events) != 0) return WaitResult::kReady;
    return WaitResult::kError;  // POLLERR, POLLHUP or POLLNVAL alone
  }
}

void sleep_until(Clock::time_point deadline) { std::this_thread::sleep_until(deadline); }

}  // namespace kestrel::mavlink::io
