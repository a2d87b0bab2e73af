#include "kestrel/mavlink/udp_link.hpp"

#include <arpa/inet.h>
#include <netdb.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

#include "fd_wait.hpp"

namespace kestrel::mavlink {
namespace {

std::string endpoint_text(const std::string& host, std::uint16_t port) { return host + ":" + std::to_string(port); }

// IPv4 address of a numeric address or host name, network byte order.
std::uint32_t resolve_ipv4(const std::string& host, const char* what) {
  in_addr numeric{};
  if (::inet_pton(AF_INET, host.c_str(), &numeric) == 1) return numeric.s_addr;
  addrinfo hints{};
  hints.ai_family = AF_INET;
  hints.ai_socktype = SOCK_DGRAM;
  addrinfo* found = nullptr;
  const int rc = ::getaddrinfo(host.c_str(), nullptr, &hints, &found);
  if (rc != 0 || found == nullptr) {
    throw std::runtime_error(std::string("udp link: cannot resolve ") + what + " '" + host + "': " + ::gai_strerror(rc));
  }
  const std::uint32_t address = reinterpret_cast<const sockaddr_in*>(found->ai_addr)->sin_addr.s_addr;
  ::freeaddrinfo(found);
  return address;
}

std::string address_text(std::uint32_t address_be) {
  char text[INET_ADDRSTRLEN] = {};
  in_addr a{};
  a.s_addr = address_be;
  ::inet_ntop(AF_INET, &a, text, sizeof text);
  return text;
}

}  // namespace

void UdpLinkConfig::validate() const {
  if (bind_address.empty()) throw std::invalid_argument("udp link: bind_address is empty");
  if (remote) {
    if (remote->host.empty()) throw std::invalid_argument("udp link: remote.host is empty");
    if (remote->port == 0) throw std::invalid_argument("udp link: remote.port must be 1..65535");
  }
}

UdpLink::UdpLink(const UdpLinkConfig& config) : bind_address_(config.bind_address) {
  config.validate();
  const std::string where = endpoint_text(config.bind_address, config.bind_port);
  sockaddr_in local{};
  local.sin_family = AF_INET;
  local.sin_port = htons(config.bind_port);
  local.sin_addr.s_addr = resolve_ipv4(config.bind_address, "bind address");
  std::optional<Peer> remote;
  if (config.remote) remote = Peer{resolve_ipv4(config.remote->host, "remote host"), htons(config.remote->port)};

  fd_ = ::socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0);
  if (fd_ < 0) throw std::runtime_error("udp link: cannot create a socket for " + where + ": " + std::strerror(errno));
  if (::bind(fd_, reinterpret_cast<const sockaddr*>(&local), sizeof local) != 0) {
    const int e = errno;
    ::close(fd_);
    throw std::runtime_error("udp link: cannot bind " + where + ": " + std::strerror(e));
  }
  sockaddr_in bound{};
  socklen_t length = sizeof bound;
  ::getsockname(fd_, reinterpret_cast<sockaddr*>(&bound), &length);
  local_port_ = ntohs(bound.sin_port);
  if (remote) {
    fixed_remote_ = true;
    peer_ = remote;
  }
}

UdpLink::~UdpLink() {
  if (fd_ >= 0) ::close(fd_);
}

bool UdpLink::send(const std::uint8_t* data, std::size_t size) {
  std::optional<Peer> peer;
  {
    std::lock_guard<std::mutex> lock(peer_mutex_);
    peer = peer_;
  }
  if (!peer) {
    ++send_without_peer_;
    return false;
  }
  sockaddr_in to{};
  to.sin_family = AF_INET;
  to.sin_addr.s_addr = peer->address_be;
  to.sin_port = peer->port_be;
  const ssize_t n =
      ::sendto(fd_, data, size, MSG_DONTWAIT | MSG_NOSIGNAL, reinterpret_cast<const sockaddr*>(&to), sizeof to);
  if (n < 0 || static_cast<std::size_t>(n) != size) {
    ++send_errors_;
    return false;
  }
  bytes_sent_ += size;
  ++packets_sent_;
  return true;
}

std::size_t UdpLink::receive(std::uint8_t* buffer, std::size_t capacity, double timeout_s) {
  const auto deadline = io::deadline_after(timeout_s, "udp link receive");
  const io::WaitResult ready = io::wait_fd(fd_, POLLIN, deadline);
  if (ready == io::WaitResult::kTimeout) return 0;
  sockaddr_in from{};
  socklen_t from_length = sizeof from;
  ssize_t n = -1;
  if (ready == io::WaitResult::kReady) {
    // MSG_TRUNC: the return value is the datagram's real size, so a cut datagram is noticed.
    n = ::recvfrom(fd_, buffer, capacity, MSG_DONTWAIT | MSG_TRUNC, reinterpret_cast<sockaddr*>(&from),
                   &from_length);
    if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR)) return 0;
  }
  if (n < 0) {
    ++receive_errors_;
    io::sleep_until(deadline);
    return 0;
  }
  std::size_t size = static_cast<std::size_t>(n);
  if (size > capacity) {
    ++truncated_;
    size = capacity;
  }
  if (!fixed_remote_) {
    std::lock_guard<std::mutex> lock(peer_mutex_);
    peer_ = Peer{from.sin_addr.s_addr, from.sin_port};
  }
  bytes_received_ += size;
  ++packets_received_;
  return size;
}

LinkCounters UdpLink::counters() const {
  LinkCounters c;
  c.bytes_sent = bytes_sent_;
  c.bytes_received = bytes_received_;
  c.packets_sent = packets_sent_;
  c.packets_received = packets_received_;
  c.send_errors = send_errors_;
  c.receive_errors = receive_errors_;
  c.send_without_peer = send_without_peer_;
  c.truncated_datagrams = truncated_;
  return c;
}

std::optional<UdpEndpoint> UdpLink::peer() const {
  std::lock_guard<std::mutex> lock(peer_mutex_);
  if (!peer_) return std::nullopt;
  return UdpEndpoint{address_text(peer_->address_be), ntohs(peer_->port_be)};
}

std::string UdpLink::description() const {
  const std::string local = "udp " + endpoint_text(bind_address_, local_port_);
  if (!fixed_remote_) return local + " -> last sender";
  const auto p = peer();
  return local + " -> " + endpoint_text(p->host, p->port);
}

}  // namespace kestrel::mavlink
