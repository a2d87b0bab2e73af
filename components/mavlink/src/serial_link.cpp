#include "kestrel/mavlink/serial_link.hpp"

#include <fcntl.h>
#include <poll.h>
#include <sys/ioctl.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

#include "fd_wait.hpp"

namespace kestrel::mavlink {
namespace {

struct BaudConstant {
  int baud;
  speed_t constant;
};

constexpr BaudConstant kBauds[] = {
    {9600, B9600},       {19200, B19200},     {38400, B38400},     {57600, B57600},     {115200, B115200},
    {230400, B230400},   {460800, B460800},   {500000, B500000},   {576000, B576000},   {921600, B921600},
    {1000000, B1000000}, {1500000, B1500000}, {2000000, B2000000}, {3000000, B3000000}, {4000000, B4000000},
};

const BaudConstant* find_baud(int baud) {
  for (const auto& b : kBauds)
    if (b.baud == baud) return &b;
  return nullptr;
}

[[noreturn]] void fail(int fd, const std::string& device, const std::string& what) {
  const int e = errno;
  if (fd >= 0) ::close(fd);
  throw std::runtime_error("serial link: " + what + " " + device + ": " + std::strerror(e));
}

}  // namespace

const std::vector<int>& supported_serial_bauds() {
  static const std::vector<int> bauds = [] {
    std::vector<int> v;
    for (const auto& b : kBauds) v.push_back(b.baud);
    return v;
  }();
  return bauds;
}

void SerialLinkConfig::validate() const {
  if (device.empty()) throw std::invalid_argument("serial link: device is empty");
  if (find_baud(baud) == nullptr) {
    std::string list;
    for (int b : supported_serial_bauds()) list += (list.empty() ? "" : ", ") + std::to_string(b);
    throw std::invalid_argument("serial link: baud " + std::to_string(baud) + " is not supported (supported: " +
                                list + ")");
  }
  if (!(write_timeout_s > 0.0) || write_timeout_s > 60.0) {
    throw std::invalid_argument("serial link: write_timeout_s must be in (0, 60], got " +
                                std::to_string(write_timeout_s));
  }
}

SerialLink::SerialLink(const SerialLinkConfig& config) : config_(config) {
  config_.validate();
  const std::string& device = config_.device;
  // Non-blocking: all waiting goes through poll with the caller's timeout. O_NOCTTY: a TTY
  // opened by a daemon must not become its controlling terminal.
  int fd = ::open(device.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) fail(-1, device, "cannot open");
  if (!::isatty(fd)) {
    ::close(fd);
    throw std::runtime_error("serial link: " + device + " is not a serial device (not a terminal)");
  }
  // Exclusive: a second process opening the port would steal bytes from the stream.
  ::ioctl(fd, TIOCEXCL);
  termios t{};
  if (::tcgetattr(fd, &t) != 0) fail(fd, device, "cannot read the settings of");
  ::cfmakeraw(&t);  // no echo, no line editing, no signals, no CR/LF translation, 8 bits
  t.c_cflag &= ~static_cast<tcflag_t>(CSIZE | PARENB | CSTOPB | CRTSCTS);
  t.c_cflag |= CS8 | CLOCAL | CREAD;  // 8N1, ignore modem lines, enable the receiver
  t.c_iflag &= ~static_cast<tcflag_t>(IXON | IXOFF | IXANY);  // no software flow control either
  t.c_cc[VMIN] = 0;
  t.c_cc[VTIME] = 0;
  const speed_t speed = find_baud(config_.baud)->constant;
  if (::cfsetispeed(&t, speed) != 0 || ::cfsetospeed(&t, speed) != 0) fail(fd, device, "cannot set the baud of");
  if (::tcsetattr(fd, TCSANOW, &t) != 0) fail(fd, device, "cannot configure");
  termios check{};
  if (::tcgetattr(fd, &check) != 0) fail(fd, device, "cannot read the settings of");
  if (::cfgetospeed(&check) != speed) {
    errno = EINVAL;
    fail(fd, device, "baud " + std::to_string(config_.baud) + " not accepted by");
  }
  ::tcflush(fd, TCIOFLUSH);  // bytes from before we owned the port are not ours
  fd_ = fd;
}

SerialLink::~SerialLink() {
  if (fd_ >= 0) ::close(fd_);
}

bool SerialLink::send(const std::uint8_t* data, std::size_t size) {
  std::lock_guard<std::mutex> lock(send_mutex_);  // frames from two threads must not interleave
  const auto deadline = io::Clock::now() + std::chrono::duration_cast<io::Clock::duration>(
                                               std::chrono::duration<double>(config_.write_timeout_s));
  std::size_t written = 0;
  while (written < size) {
    const ssize_t n = ::write(fd_, data + written, size - written);
    if (n > 0) {
      written += static_cast<std::size_t>(n);
      continue;
    }
    if (n < 0 && errno != EAGAIN && errno != EWOULDBLOCK && errno != EINTR) break;
    if (io::wait_fd(fd_, POLLOUT, deadline) != io::WaitResult::kReady) break;
  }
  bytes_sent_ += written;
  if (written < size) {
    ++send_errors_;
    return false;
  }
  ++packets_sent_;
  return true;
}

std::size_t SerialLink::receive(std::uint8_t* buffer, std::size_t capacity, double timeout_s) {
  const auto deadline = io::deadline_after(timeout_s, "serial link receive");
  const io::WaitResult ready = io::wait_fd(fd_, POLLIN, deadline);
  if (ready == io::WaitResult::kTimeout) return 0;
  if (ready == io::WaitResult::kReady) {
    const ssize_t n = ::read(fd_, buffer, capacity);
    if (n > 0) {
      bytes_received_ += static_cast<std::uint64_t>(n);
      ++packets_received_;
      return static_cast<std::size_t>(n);
    }
    if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR)) return 0;
  }
  // A hang-up (read() == 0, EIO, POLLHUP) or another error: count it and wait out the timeout.
  ++receive_errors_;
  io::sleep_until(deadline);
  return 0;
}

LinkCounters SerialLink::counters() const {
  LinkCounters c;
  c.bytes_sent = bytes_sent_;
  c.bytes_received = bytes_received_;
  c.packets_sent = packets_sent_;
  c.packets_received = packets_received_;
  c.send_errors = send_errors_;
  c.receive_errors = receive_errors_;
  return c;
}

std::string SerialLink::description() const {
  return "serial " + config_.device + " @ " + std::to_string(config_.baud);
}

}  // namespace kestrel::mavlink
