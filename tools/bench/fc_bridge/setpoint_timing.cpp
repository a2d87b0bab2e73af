// kestrel_bench_fc_setpoints: setpoint timing of the bridge at 50 Hz (or --rate-hz) over
// --duration-s of following, against the simulated PX4 flight controller in real time over UDP
// loopback, with the threads the process runs (receive thread, PeriodicLoop setpoint thread,
// a third thread delivering trajectories as Fast DDS would).
//
// Measured:
//   period / jitter: arrival times of SET_POSITION_TARGET_LOCAL_NED at the flight controller's
//     socket (kernel SO_TIMESTAMPNS stamps), jitter = |period - 1/rate|; the extra setpoint sent at
//     once for a new trajectory is not a period and is left out; sent_jitter: the same from the
//     bridge's side (stamped in its setpoint output)
//   wake lateness: how late the setpoint thread woke after its absolute deadline; tick: its work
//   baseline: an empty PeriodicLoop at the same rate and priority, alongside, in the same run
//   trajectory-to-first-setpoint latency: from Bridge::on_trajectory() to the first setpoint
//     sampled from that trajectory leaving for the FC, for replans that start at once, with the
//     off-tick send (send_on_new_trajectory) on, then off (tick-only, for comparison)
// Prints one JSON object. Never run by ctest.
#include <arpa/inet.h>
#include <netinet/in.h>
#include <pthread.h>
#include <sys/socket.h>
#include <unistd.h>
#include <sched.h>
#include <time.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <deque>
#include <fstream>
#include <mutex>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "figure_eight.hpp"  // tests/unit/fc_bridge: the scenario the tests fly
#include "kestrel/common/json.hpp"
#include "kestrel/common/stats.hpp"
#include "kestrel/fc/bridge.hpp"
#include "kestrel/fc/periodic_loop.hpp"
#include "kestrel/fc/pi_mutex.hpp"
#include "kestrel/mavlink/parser.hpp"
#include "kestrel/mavlink/udp_link.hpp"
#include "kestrel/sim/fc_endpoint.hpp"
#include "kestrel/sim/vehicle_autopilot.hpp"

namespace ml = kestrel::mavlink;
using namespace kestrel::fc;

namespace {

thread_local bool t_in_tick = false;  // true inside Bridge::tick on the setpoint thread

std::int64_t realtime_ns() {  // the clock of SO_TIMESTAMPNS
  timespec ts{};
  clock_gettime(CLOCK_REALTIME, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1000000000LL + ts.tv_nsec;
}

void sleep_until_ns(std::int64_t t) {
  timespec ts{static_cast<time_t>(t / 1000000000LL), static_cast<long>(t % 1000000000LL)};
  while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr) == EINTR) {
  }
}

// The simulated flight controller in real time: a receive thread stamping every datagram, and a
// 500 Hz stepping thread running the autopilot and its MAVLink endpoint.
class RealTimeFc {
 public:
  // priority > 0: the receive thread that stamps arrivals runs SCHED_FIFO too, the stepping thread
  // one below (a real FC is its own processor; here its stamps must not wait for the shared cores).
  explicit RealTimeFc(int priority)
      : priority_(priority), params_(make_params()), autopilot_(params_, Eigen::Vector3d::Zero(), 0.0),
        endpoint_(autopilot_, params_.endpoint) {
    // A plain socket rather than UdpLink: SO_TIMESTAMPNS gives each datagram's arrival time from
    // the kernel, independent of when this process's thread gets to read it.
    fd_ = ::socket(AF_INET, SOCK_DGRAM, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    ::bind(fd_, reinterpret_cast<sockaddr*>(&a), sizeof a);
    socklen_t len = sizeof a;
    ::getsockname(fd_, reinterpret_cast<sockaddr*>(&a), &len);
    port_ = ntohs(a.sin_port);
    const int on = 1;
    ::setsockopt(fd_, SOL_SOCKET, SO_TIMESTAMPNS, &on, sizeof on);
    timeval tv{0, 50000};
    ::setsockopt(fd_, SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof tv);
    rx_ = std::thread([this] { receive(); });
    step_ = std::thread([this] { steps(); });
  }
  ~RealTimeFc() {
    running_ = false;
    rx_.join();
    step_.join();
    ::close(fd_);
  }
  std::uint16_t port() const { return port_; }
  void record(bool on) { recording_ = on; }
  std::vector<std::int64_t> setpoint_arrivals() {
    std::lock_guard<PiMutex> l(m_);
    return arrivals_;
  }

 private:
  static kestrel::sim::VehicleParams make_params() {
    kestrel::sim::VehicleParams p;
    p.controller.hover_thrust = p.quadrotor.hover_thrust();
    return p;
  }
  void receive() {
    if (priority_ > 0) {
      sched_param sp{};
      sp.sched_priority = priority_;
      pthread_setschedparam(pthread_self(), SCHED_FIFO, &sp);
    }
    std::vector<std::uint8_t> buf(65536);
    ml::Parser peek;
    while (running_) {
      sockaddr_in from{};
      iovec iov{buf.data(), buf.size()};
      char control[256];
      msghdr msg{};
      msg.msg_name = &from;
      msg.msg_namelen = sizeof from;
      msg.msg_iov = &iov;
      msg.msg_iovlen = 1;
      msg.msg_control = control;
      msg.msg_controllen = sizeof control;
      const ssize_t got = ::recvmsg(fd_, &msg, 0);
      if (got <= 0) continue;
      const std::size_t n = static_cast<std::size_t>(got);
      std::int64_t t = 0;  // kernel arrival time (CLOCK_REALTIME: only differences are used)
      for (cmsghdr* c = CMSG_FIRSTHDR(&msg); c; c = CMSG_NXTHDR(&msg, c))
        if (c->cmsg_level == SOL_SOCKET && c->cmsg_type == SCM_TIMESTAMPNS) {
          timespec ts;
          std::memcpy(&ts, CMSG_DATA(c), sizeof ts);
          t = static_cast<std::int64_t>(ts.tv_sec) * 1000000000LL + ts.tv_nsec;
        }
      {
        std::lock_guard<PiMutex> l(m_);
        peer_ = from;
        have_peer_ = true;
      }
      peek.push(buf.data(), n);
      peek.end_of_datagram();
      ml::Frame f;
      bool setpoint = false;
      while (peek.next(f)) setpoint = setpoint || f.message_id == ml::SetPositionTargetLocalNed::kMessageId;
      std::lock_guard<PiMutex> l(m_);
      if (setpoint && recording_) arrivals_.push_back(t);
      inbox_.emplace_back(buf.begin(), buf.begin() + static_cast<long>(n));
    }
  }
  void steps() {
    // Just below the receive thread: the two share the link's peer lock (reply-to-sender mode), and
    // a normal-priority holder preempted by the busy machine would hold the stamping thread back.
    if (priority_ > 1) {
      sched_param sp{};
      sp.sched_priority = priority_ - 1;
      pthread_setschedparam(pthread_self(), SCHED_FIFO, &sp);
    }
    std::int64_t next = monotonic_ns();
    std::vector<ml::EncodedFrame> out;
    while (running_) {
      next += 2000000;
      sleep_until_ns(next);
      std::deque<std::vector<std::uint8_t>> in;
      {
        std::lock_guard<PiMutex> l(m_);
        in.swap(inbox_);
      }
      out.clear();
      for (const auto& d : in) endpoint_.handle_datagram(d.data(), d.size(), out);
      autopilot_.step(0.002);
      endpoint_.poll(out);
      sockaddr_in to{};
      bool have = false;
      {
        std::lock_guard<PiMutex> l(m_);
        to = peer_;
        have = have_peer_;
      }
      if (have)
        for (const auto& f : out)
          ::sendto(fd_, f.data(), f.size, MSG_DONTWAIT, reinterpret_cast<const sockaddr*>(&to), sizeof to);
    }
  }

  int priority_;
  kestrel::sim::VehicleParams params_;
  kestrel::sim::VehicleAutopilot autopilot_;
  kestrel::sim::FcEndpoint endpoint_;
  int fd_ = -1;
  std::uint16_t port_ = 0;
  sockaddr_in peer_{};
  bool have_peer_ = false;
  std::atomic<bool> running_{true}, recording_{false};
  PiMutex m_;
  std::deque<std::vector<std::uint8_t>> inbox_;
  std::vector<std::int64_t> arrivals_;
  std::thread rx_, step_;
};

struct RunResult {
  kestrel::Percentiles period_ms, jitter_ms, wake_late_ms, latency_ms;  // at the FC's socket
  kestrel::Percentiles tick_ms;  // one Bridge::tick, wake to return
  kestrel::Percentiles sent_period_ms, sent_jitter_ms;                 // when the bridge sent them
  kestrel::Percentiles bare_jitter_ms;  // baseline: an empty PeriodicLoop at the same rate and priority, same time
  std::size_t setpoints = 0, off_tick = 0;
  std::uint64_t skipped_deadlines = 0;
  std::string scheduling;
  bool flew = false;
};

RunResult run(double rate_hz, double duration_s, int priority, bool off_tick_send, unsigned seed) {
  RunResult r;
  RealTimeFc fc(priority);
  ml::UdpLinkConfig lc;
  lc.bind_address = "127.0.0.1";
  lc.bind_port = 0;
  lc.remote = ml::UdpEndpoint{"127.0.0.1", fc.port()};
  ml::UdpLink link(lc);

  BridgeConfig config;
  config.ground_link.source = GroundLinkSource::None;
  config.send_on_new_trajectory = off_tick_send;
  std::mutex lat_m;
  std::uint32_t waiting_id = 0;
  std::int64_t waiting_since = 0;
  bool waiting = false;
  std::vector<double> latency_ms;
  std::atomic<int> phase{0};
  std::atomic<bool> airborne{false}, linked{false};
  std::vector<CommandReply> replies;
  std::mutex reply_m;
  std::vector<std::int64_t> sent, bare_woke, off_tick;
  std::atomic<bool> record_sent{false};
  BridgeOutputs o;
  o.send = [&](const std::uint8_t* d, std::size_t n) {
    // An off-tick SET_POSITION_TARGET_LOCAL_NED (id 84): stamped just before it leaves, on the clock
    // of the FC's kernel arrival stamps, so its arrival can be told from the periodic ones.
    const bool setpoint = n > 10 && d[0] == 0xFD && (d[7] | d[8] << 8 | d[9] << 16) == 84;
    if (setpoint && !t_in_tick && record_sent) off_tick.push_back(realtime_ns());
    return link.send(d, n);
  };
  o.setpoint = [&](const Setpoint& s) {
    // Called under the bridge's lock. Off-tick setpoints (a new trajectory sent at once) are extras
    // between periods: kept apart so they do not count as periods.
    if (record_sent && t_in_tick) sent.push_back(monotonic_ns());
    if (s.source != SetpointSource::Trajectory) return;
    std::lock_guard<std::mutex> l(lat_m);
    if (waiting && s.trajectory_id == waiting_id) {
      latency_ms.push_back(1e-6 * static_cast<double>(monotonic_ns() - waiting_since));
      waiting = false;
    }
  };
  o.status_changed = [&](const BridgeStatus& s) {
    airborne = s.phase == FlightPhase::Airborne;
    linked = s.link_up;
  };
  o.command_reply = [&](const CommandReply& c) {
    std::lock_guard<std::mutex> l(reply_m);
    replies.push_back(c);
  };
  Bridge bridge(config, o, system_time_s());

  std::atomic<bool> running{true};
  std::thread rx([&] {
    std::vector<std::uint8_t> buf(65536);
    while (running) {
      const std::size_t n = link.receive(buf.data(), buf.size(), 0.05);
      if (n) bridge.on_mavlink_bytes(buf.data(), n, true, system_time_s());
    }
  });
  std::vector<double> wake_late, tick_ms;
  std::atomic<bool> record_wake{false};
  std::mutex wake_m;
  PeriodicLoop loop(rate_hz, priority, [&](const LoopTiming& t) {
    t_in_tick = true;
    bridge.tick(system_time_s());
    t_in_tick = false;
    if (record_wake) {
      std::lock_guard<std::mutex> l(wake_m);
      wake_late.push_back(1e-6 * static_cast<double>(t.woke_ns - t.deadline_ns));
      tick_ms.push_back(1e-6 * static_cast<double>(monotonic_ns() - t.woke_ns));
    }
  });
  loop.start();
  std::thread health([&] {
    while (running) {
      bridge.on_health("planner", 1, system_time_s());
      std::this_thread::sleep_for(std::chrono::milliseconds(500));
    }
  });

  auto wait_for = [&](const std::function<bool()>& pred, double timeout_s) {
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
    while (!pred() && std::chrono::steady_clock::now() < end) std::this_thread::sleep_for(std::chrono::milliseconds(10));
    return pred();
  };
  auto command = [&](CommandKind k, float alt) {
    static std::uint32_t id = 1;
    const std::uint32_t mine = id++;
    bridge.on_command({mine, static_cast<std::uint8_t>(k), alt}, system_time_s());
    return wait_for([&] {
      std::lock_guard<std::mutex> l(reply_m);
      for (const auto& c : replies)
        if (c.request_id == mine) return c.result == CommandResult::Accepted;
      return false;
    }, 10.0);
  };

  r.flew = wait_for([&] { return linked.load(); }, 5.0) && command(CommandKind::Arm, 0) &&
           command(CommandKind::Takeoff, 1.5F) && wait_for([&] { return airborne.load(); }, 15.0) &&
           command(CommandKind::StartFollowing, 0);
  if (r.flew) {
    kestrel::fc::test::FigureEight fig;
    fig.laps = duration_s / 8.9 + 1.0;  // a lap takes 8.9 s: longer than the measurement
    const kestrel::trajectory::Trajectory whole = fig.trajectory(1, system_time_s() + 0.1);
    bridge.on_trajectory(whole, system_time_s());
    std::this_thread::sleep_for(std::chrono::milliseconds(500));
    // Baseline in the same run: what this machine gives any thread that sleeps to absolute
    // deadlines at this rate and priority, with no bridge work at all.
    std::vector<std::int64_t> bare;
    PeriodicLoop bare_loop(rate_hz, priority, [&](const LoopTiming& t) { bare.push_back(t.woke_ns); });
    bare_loop.start();
    fc.record(true);
    record_wake = true;
    record_sent = true;
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> gap(0.9, 1.3);  // replans at random phases of the tick
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(duration_s);
    std::uint32_t id = 2;
    while (std::chrono::steady_clock::now() < end) {
      std::this_thread::sleep_for(std::chrono::duration<double>(gap(rng)));
      // A replan from the current trajectory's state: the same curve re-issued from the knot
      // before now, so it starts at once (up to 0.1 s in the past) and joins without a jump.
      const double now = system_time_s();
      kestrel::trajectory::Trajectory next = whole;
      const int shift = static_cast<int>(std::floor((now - whole.start_time_s) / whole.knot_span_s));
      if (shift < 1 || shift + 4 >= static_cast<int>(whole.control_points.size())) continue;
      next.control_points.erase(next.control_points.begin(), next.control_points.begin() + shift);
      next.start_time_s = whole.start_time_s + shift * whole.knot_span_s;
      next.trajectory_id = id++;
      {
        std::lock_guard<std::mutex> l(lat_m);
        waiting_id = next.trajectory_id;
        waiting = true;
        waiting_since = monotonic_ns();
      }
      bridge.on_trajectory(next, system_time_s());
    }
    record_wake = false;
    record_sent = false;
    fc.record(false);
    bare_loop.stop();
    bare_woke = bare;
  }
  running = false;
  loop.stop();
  rx.join();
  health.join();

  auto period_stats = [&](const std::vector<std::int64_t>& stamps, kestrel::Percentiles* period, kestrel::Percentiles* jit) {
    std::vector<double> periods, jitter;
    for (std::size_t i = 1; i < stamps.size(); ++i) {
      const double p = 1e-6 * static_cast<double>(stamps[i] - stamps[i - 1]);
      periods.push_back(p);
      jitter.push_back(std::abs(p - 1e3 / rate_hz));
    }
    *period = kestrel::summarize(periods);
    *jit = kestrel::summarize(jitter);
  };
  // At the FC, the arrival that follows each off-tick send is that extra setpoint: drop it.
  std::vector<std::int64_t> arrivals;
  {
    const auto all = fc.setpoint_arrivals();
    std::size_t k = 0;
    for (std::int64_t t : all) {
      if (k < off_tick.size() && t >= off_tick[k]) {
        ++k;
        continue;
      }
      arrivals.push_back(t);
    }
    r.setpoints = all.size();
    r.off_tick = off_tick.size();
  }
  period_stats(arrivals, &r.period_ms, &r.jitter_ms);
  period_stats(sent, &r.sent_period_ms, &r.sent_jitter_ms);
  kestrel::Percentiles unused;
  period_stats(bare_woke, &unused, &r.bare_jitter_ms);
  r.wake_late_ms = kestrel::summarize(wake_late);
  r.tick_ms = kestrel::summarize(tick_ms);
  r.latency_ms = kestrel::summarize(latency_ms);
  r.skipped_deadlines = loop.skipped_deadlines();
  r.scheduling = priority == 0 ? "normal" : loop.scheduling_error().empty() ? "SCHED_FIFO " + std::to_string(priority)
                                                                             : "normal (" + loop.scheduling_error() + ")";
  return r;
}

// {"p50", "p99", "max", "mean", "count"} in ms, to 3 decimals.
kestrel::json::Json json(const kestrel::Percentiles& p) { return kestrel::json::percentiles(p, 3); }

double load_average() {
  std::ifstream f("/proc/loadavg");
  double l = 0;
  f >> l;
  return l;
}

}  // namespace

int main(int argc, char** argv) {
  double rate = 50.0, duration = 60.0;
  int priority = 0;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string a = argv[i];
    if (a == "--rate-hz") rate = std::atof(argv[i + 1]);
    else if (a == "--duration-s") duration = std::atof(argv[i + 1]);
    else if (a == "--realtime-priority") priority = std::atoi(argv[i + 1]);
    else {
      std::fprintf(stderr, "usage: %s [--rate-hz 50] [--duration-s 60] [--realtime-priority 0]\n", argv[0]);
      return 2;
    }
  }
  const double load = load_average();
  const RunResult with = run(rate, duration, priority, true, 1);
  const RunResult without = run(rate, duration, priority, false, 2);
  if (!with.flew || !without.flew) {
    std::fprintf(stderr, "the simulated vehicle did not take off\n");
    return 1;
  }
  using kestrel::json::rounded;
  kestrel::json::Json j;
  j["benchmark"] = "fc_bridge setpoint timing";
  j["rate_hz"] = rounded(rate, 1);
  j["duration_s"] = rounded(duration, 1);
  j["scheduling"] = with.scheduling;  // may carry the OS's reason SCHED_FIFO was refused
  j["load_average_1min"] = rounded(load, 2);
  j["setpoints_received"] = with.setpoints;
  j["off_tick_setpoints"] = with.off_tick;
  j["period_ms"] = json(with.period_ms);
  j["jitter_ms"] = json(with.jitter_ms);
  j["sent_jitter_ms"] = json(with.sent_jitter_ms);
  j["wake_late_ms"] = json(with.wake_late_ms);
  j["tick_ms"] = json(with.tick_ms);
  j["skipped_deadlines"] = with.skipped_deadlines;
  j["baseline_empty_loop_jitter_ms"] = json(with.bare_jitter_ms);
  j["trajectory_to_first_setpoint_ms"] = json(with.latency_ms);
  j["tick_only"] = {{"jitter_ms", json(without.jitter_ms)}, {"trajectory_to_first_setpoint_ms", json(without.latency_ms)}};
  std::fputs(kestrel::json::to_text(j).c_str(), stdout);
  return 0;
}
