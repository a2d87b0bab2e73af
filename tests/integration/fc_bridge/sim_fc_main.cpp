// kestrel-test-sim-fc: the simulator library's PX4-like flight controller (VehicleAutopilot +
// FcEndpoint, kestrel_sim_vehicle) in real time on a UDP port, PX4 SITL style (it listens on
// --bind-port, default 14580, and sends to --remote-port, default 14540). No DDS, no world, no
// camera: a stand-in for the kestrel-sim process so that the bridge's process-level tests run
// before kestrel-sim exists; the lead's tests replace it with kestrel-sim.
//
//   --drop-trigger FILE --drop-for-s 2   when FILE appears, every datagram either way is lost for
//                                        that long (a cut link), then FILE is removed
//   --duration-s S                       exit after S seconds (0: until SIGINT/SIGTERM)
#include <signal.h>
#include <time.h>
#include <unistd.h>

#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "kestrel/mavlink/udp_link.hpp"
#include "kestrel/sim/fc_endpoint.hpp"
#include "kestrel/sim/vehicle_autopilot.hpp"

namespace {

std::atomic<bool> g_stop{false};
void on_signal(int) { g_stop = true; }

std::int64_t monotonic_ns() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1000000000LL + ts.tv_nsec;
}

}  // namespace

int main(int argc, char** argv) {
  int bind_port = 14580, remote_port = 14540;
  double drop_for_s = 2.0, duration_s = 0.0;
  std::string trigger;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string a = argv[i];
    if (a == "--bind-port") bind_port = std::atoi(argv[i + 1]);
    else if (a == "--remote-port") remote_port = std::atoi(argv[i + 1]);
    else if (a == "--drop-trigger") trigger = argv[i + 1];
    else if (a == "--drop-for-s") drop_for_s = std::atof(argv[i + 1]);
    else if (a == "--duration-s") duration_s = std::atof(argv[i + 1]);
    else {
      std::fprintf(stderr, "kestrel-test-sim-fc: unknown option %s\n", a.c_str());
      return 2;
    }
  }
  signal(SIGINT, on_signal);
  signal(SIGTERM, on_signal);

  kestrel::sim::VehicleParams params;
  params.controller.hover_thrust = params.quadrotor.hover_thrust();
  kestrel::sim::VehicleAutopilot autopilot(params, Eigen::Vector3d::Zero(), 0.0);
  kestrel::sim::FcEndpoint endpoint(autopilot, params.endpoint);
  kestrel::mavlink::UdpLinkConfig lc;
  lc.bind_address = "127.0.0.1";
  lc.bind_port = static_cast<std::uint16_t>(bind_port);
  lc.remote = kestrel::mavlink::UdpEndpoint{"127.0.0.1", static_cast<std::uint16_t>(remote_port)};
  std::unique_ptr<kestrel::mavlink::UdpLink> link;
  try {
    link = std::make_unique<kestrel::mavlink::UdpLink>(lc);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "kestrel-test-sim-fc: %s\n", e.what());
    return 3;
  }
  std::fprintf(stderr, "kestrel-test-sim-fc: PX4-like flight controller on %s\n", link->description().c_str());

  const std::int64_t start = monotonic_ns();
  std::int64_t next = start, drop_until = 0;
  std::vector<std::uint8_t> buf(65536);
  std::vector<kestrel::mavlink::EncodedFrame> out;
  while (!g_stop) {
    next += 2000000;  // 500 Hz
    const timespec ts{static_cast<time_t>(next / 1000000000LL), static_cast<long>(next % 1000000000LL)};
    clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr);
    const std::int64_t now = monotonic_ns();
    if (next < now - 100000000) next = now;  // far behind (a stalled machine): do not burst
    if (duration_s > 0 && now - start > static_cast<std::int64_t>(duration_s * 1e9)) break;
    if (!trigger.empty() && drop_until == 0 && std::filesystem::exists(trigger)) {
      drop_until = now + static_cast<std::int64_t>(drop_for_s * 1e9);
      std::fprintf(stderr, "kestrel-test-sim-fc: link cut for %.1f s\n", drop_for_s);
    }
    const bool cut = drop_until != 0 && now < drop_until;
    if (drop_until != 0 && !cut) {
      std::filesystem::remove(trigger);
      drop_until = 0;
      std::fprintf(stderr, "kestrel-test-sim-fc: link restored\n");
    }
    out.clear();
    while (std::size_t n = link->receive(buf.data(), buf.size(), 0.0))
      if (!cut) endpoint.handle_datagram(buf.data(), n, out);
    autopilot.step(0.002);
    endpoint.poll(out);
    if (!cut)
      for (const auto& f : out) link->send(f.data(), f.size);
  }
  return 0;
}
