// Waiting on a file descriptor with a timeout in seconds, shared by the UDP and serial links.
#pragma once

#include <chrono>

namespace kestrel::mavlink::io {

using Clock = std::chrono::steady_clock;

// Throws std::invalid_argument unless timeout_s >= 0 (NaN included): a programming error.
Clock::time_point deadline_after(double timeout_s, const char* what);

enum class WaitResult { kReady, kTimeout, kError };

// Waits until fd has `events` (POLLIN / POLLOUT) or the deadline passes; retries on EINTR.
// kError also when poll reports POLLERR / POLLHUP / POLLNVAL without the wanted event.
WaitResult wait_fd(int fd, short events, Clock::time_point deadline);

// Sleeps until the deadline (after an I/O error, so a caller's receive loop can't spin).
void sleep_until(Clock::time_point deadline);

}  // namespace kestrel::mavlink::io
