// MAVLink over UDP/IPv4, as PX4 SITL and companion links use it (DESIGN.md §8: PX4's offboard
// link listens on 14580 and sends to 14540).
//
// Binds a local address and port. With a remote configured, every send() goes there; without
// one it replies, like PX4's onboard link, to whoever sent the last datagram (send() before
// any datagram arrived fails and counts send_without_peer). Datagrams from any sender are
// accepted. A datagram that does not fit the receive() buffer is cut and counted: give it
// 65536 bytes. Sends never block (a full socket buffer drops the datagram and counts it).
#pragma once

#include <atomic>
#include <cstdint>
#include <mutex>
#include <optional>
#include <string>

#include "kestrel/mavlink/link.hpp"

namespace kestrel::mavlink {

struct UdpEndpoint {
  std::string host;  // IPv4 address or host name
  std::uint16_t port = 0;
};

struct UdpLinkConfig {
  std::string bind_address = "0.0.0.0";
  std::uint16_t bind_port = 14540;     // 0: any free port (see UdpLink::local_port)
  std::optional<UdpEndpoint> remote;   // unset: reply to the last sender
  // Throws std::invalid_argument naming the bad field.
  void validate() const;
};

class UdpLink final : public Link {
 public:
  // Binds and resolves; throws std::runtime_error naming the address on failure.
  explicit UdpLink(const UdpLinkConfig& config);
  ~UdpLink() override;
  UdpLink(const UdpLink&) = delete;
  UdpLink& operator=(const UdpLink&) = delete;

  bool send(const std::uint8_t* data, std::size_t size) override;
  std::size_t receive(std::uint8_t* buffer, std::size_t capacity, double timeout_s) override;
  LinkCounters counters() const override;
  std::string description() const override;

  std::uint16_t local_port() const { return local_port_; }
  // Where send() goes now: the configured remote, else the last sender, else nothing.
  std::optional<UdpEndpoint> peer() const;

 private:
  struct Peer {
    std::uint32_t address_be = 0;  // network byte order
    std::uint16_t port_be = 0;
  };
  int fd_ = -1;
  std::string bind_address_;
  std::uint16_t local_port_ = 0;
  bool fixed_remote_ = false;
  mutable std::mutex peer_mutex_;
  std::optional<Peer> peer_;
  std::atomic<std::uint64_t> bytes_sent_{0}, bytes_received_{0}, packets_sent_{0}, packets_received_{0};
  std::atomic<std::uint64_t> send_errors_{0}, receive_errors_{0}, send_without_peer_{0}, truncated_{0};
};

}  // namespace kestrel::mavlink
