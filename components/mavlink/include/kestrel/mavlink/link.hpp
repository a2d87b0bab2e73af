// A byte link to a MAVLink peer (UDP or serial, plain POSIX), behind one small interface so the
// simulator's endpoint and fc_bridge don't care which. Links move bytes only; framing is the
// Parser's and the Sender's job.
//
// Run-time I/O problems (a peer gone, a full buffer, an unplugged adapter) are counted and
// survived, never thrown; only construction fails, with a one-line std::runtime_error naming
// the device or address. Thread safety: one thread may send() while another receive()s;
// counters() may be read from any thread.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

namespace kestrel::mavlink {

struct LinkCounters {
  std::uint64_t bytes_sent = 0;
  std::uint64_t bytes_received = 0;
  std::uint64_t packets_sent = 0;      // send() calls that succeeded (UDP: datagrams)
  std::uint64_t packets_received = 0;  // receive() calls that returned bytes (UDP: datagrams)
  std::uint64_t send_errors = 0;       // send() failed or timed out; the bytes were dropped
  std::uint64_t receive_errors = 0;    // read/recv failures (and serial hang-ups)
  std::uint64_t send_without_peer = 0;     // UDP without a remote, before any datagram arrived
  std::uint64_t truncated_datagrams = 0;   // UDP datagrams larger than the receive buffer
};

class Link {
 public:
  virtual ~Link() = default;
  // Sends all bytes as one unit (one UDP datagram). False when they could not be sent.
  virtual bool send(const std::uint8_t* data, std::size_t size) = 0;
  // Waits up to timeout_s (>= 0) for bytes and copies them into buffer: the number copied, 0
  // when nothing arrived in time. UDP returns one datagram per call. After an error it still
  // waits out the timeout, so a receive loop never spins on a dead device.
  virtual std::size_t receive(std::uint8_t* buffer, std::size_t capacity, double timeout_s) = 0;
  virtual LinkCounters counters() const = 0;
  // e.g. "udp 0.0.0.0:14540 -> 127.0.0.1:14580", "serial /dev/ttyTHS1 @ 921600".
  virtual std::string description() const = 0;
};

}  // namespace kestrel::mavlink
