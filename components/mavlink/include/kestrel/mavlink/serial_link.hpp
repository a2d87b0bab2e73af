// MAVLink over a serial port (a flight controller's TELEM port on e.g. /dev/ttyTHS1 at 921600,
// or a 57600 radio): termios raw mode, 8N1, no flow control, no modem control lines, exclusive.
//
// receive() returns whatever bytes have arrived (frames may span calls: never call
// Parser::end_of_datagram() for a serial link). send() writes all bytes or gives up after
// write_timeout_s, counting the error (a partly written frame is garbage the peer's parser
// skips); send() calls from several threads are serialised, so frames never interleave. An
// unplugged adapter shows as receive errors; the link does not reopen by itself.
#pragma once

#include <atomic>
#include <cstdint>
#include <mutex>
#include <string>
#include <vector>

#include "kestrel/mavlink/link.hpp"

namespace kestrel::mavlink {

struct SerialLinkConfig {
  std::string device = "/dev/ttyTHS1";
  int baud = 921600;             // one of supported_serial_bauds()
  double write_timeout_s = 0.05;  // > 0
  // Throws std::invalid_argument naming the bad field (an unsupported baud lists the supported).
  void validate() const;
};

const std::vector<int>& supported_serial_bauds();

class SerialLink final : public Link {
 public:
  // Opens and configures the device; throws std::runtime_error naming it when it can't
  // ("serial link: cannot open /dev/ttyTHS1: No such file or directory").
  explicit SerialLink(const SerialLinkConfig& config);
  ~SerialLink() override;
  SerialLink(const SerialLink&) = delete;
  SerialLink& operator=(const SerialLink&) = delete;

  bool send(const std::uint8_t* data, std::size_t size) override;
  std::size_t receive(std::uint8_t* buffer, std::size_t capacity, double timeout_s) override;
  LinkCounters counters() const override;
  std::string description() const override;

 private:
  int fd_ = -1;
  SerialLinkConfig config_;
  std::mutex send_mutex_;
  std::atomic<std::uint64_t> bytes_sent_{0}, bytes_received_{0}, packets_sent_{0}, packets_received_{0};
  std::atomic<std::uint64_t> send_errors_{0}, receive_errors_{0};
};

}  // namespace kestrel::mavlink
