// kestrel-test-udp-relay: forwards MAVLink datagrams between kestrel-sim and kestrel-fc-bridge so a
// test can cut the link. It listens on --sim-side-port (kestrel-sim sends there) and forwards to
// the bridge at --bridge-port; it listens on --bridge-side-port (the bridge sends there) and
// forwards to kestrel-sim at --sim-port. When --drop-trigger FILE appears, every datagram either
// way is lost for --drop-for-s seconds, then FILE is removed (the test sees the link come back).
#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <signal.h>
#include <sys/socket.h>
#include <time.h>
#include <unistd.h>

#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

namespace {

std::atomic<bool> g_stop{false};
void on_signal(int) { g_stop = true; }

int bound_socket(int port) {
  const int fd = ::socket(AF_INET, SOCK_DGRAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  a.sin_port = htons(static_cast<std::uint16_t>(port));
  if (fd < 0 || ::bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0) {
    std::fprintf(stderr, "kestrel-test-udp-relay: cannot bind 127.0.0.1:%d\n", port);
    std::exit(3);
  }
  return fd;
}

sockaddr_in loopback(int port) {
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  a.sin_port = htons(static_cast<std::uint16_t>(port));
  return a;
}

double now_s() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

}  // namespace

int main(int argc, char** argv) {
  int sim_side = 0, bridge_side = 0, sim_port = 0, bridge_port = 0;
  double drop_for_s = 2.0;
  std::string trigger;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string a = argv[i];
    if (a == "--sim-side-port") sim_side = std::atoi(argv[i + 1]);
    else if (a == "--bridge-side-port") bridge_side = std::atoi(argv[i + 1]);
    else if (a == "--sim-port") sim_port = std::atoi(argv[i + 1]);
    else if (a == "--bridge-port") bridge_port = std::atoi(argv[i + 1]);
    else if (a == "--drop-trigger") trigger = argv[i + 1];
    else if (a == "--drop-for-s") drop_for_s = std::atof(argv[i + 1]);
    else {
      std::fprintf(stderr, "kestrel-test-udp-relay: unknown option %s\n", a.c_str());
      return 2;
    }
  }
  if (!sim_side || !bridge_side || !sim_port || !bridge_port) {
    std::fprintf(stderr, "kestrel-test-udp-relay: --sim-side-port, --bridge-side-port, --sim-port and --bridge-port are required\n");
    return 2;
  }
  signal(SIGINT, on_signal);
  signal(SIGTERM, on_signal);
  const int from_sim = bound_socket(sim_side), from_bridge = bound_socket(bridge_side);
  const sockaddr_in to_bridge = loopback(bridge_port), to_sim = loopback(sim_port);
  std::fprintf(stderr, "kestrel-test-udp-relay: sim -> :%d -> bridge :%d; bridge -> :%d -> sim :%d\n", sim_side,
               bridge_port, bridge_side, sim_port);
  double drop_until = 0.0;
  unsigned char buf[65536];
  while (!g_stop) {
    pollfd p[2] = {{from_sim, POLLIN, 0}, {from_bridge, POLLIN, 0}};
    ::poll(p, 2, 20);
    const double now = now_s();
    if (!trigger.empty() && drop_until == 0.0 && std::filesystem::exists(trigger)) {
      drop_until = now + drop_for_s;
      std::fprintf(stderr, "kestrel-test-udp-relay: link cut for %.1f s\n", drop_for_s);
    }
    if (drop_until != 0.0 && now >= drop_until) {
      std::filesystem::remove(trigger);
      drop_until = 0.0;
      std::fprintf(stderr, "kestrel-test-udp-relay: link restored\n");
    }
    const bool cut = drop_until != 0.0;
    for (int i = 0; i < 2; ++i) {
      if (!(p[i].revents & POLLIN)) continue;
      ssize_t n;
      while ((n = ::recv(p[i].fd, buf, sizeof buf, MSG_DONTWAIT)) > 0) {
        if (cut) continue;
        const sockaddr_in& to = i == 0 ? to_bridge : to_sim;
        ::sendto(i == 0 ? from_bridge : from_sim, buf, static_cast<std::size_t>(n), MSG_DONTWAIT,
                 reinterpret_cast<const sockaddr*>(&to), sizeof to);
      }
    }
  }
  ::close(from_sim);
  ::close(from_bridge);
  return 0;
}
