// kestrel top: one row per live component, from system/health.
#include <chrono>
#include <cstdio>
#include <iostream>
#include <map>
#include <mutex>
#include <thread>
#include <unistd.h>

#include "commands.hpp"
#include "kestrel/runtime/endpoint.hpp"
#include "kestrel/runtime/topics.hpp"
#include "kestrel_msgs/msg/Health.h"
#include "tool_signals.hpp"

namespace kestrel::cli {

using namespace kestrel::runtime;

namespace {

const char* state_name(uint8_t s) {
  switch (s) {
    case 0: return "starting";
    case 1: return "running";
    case 2: return "degraded";
    case 3: return "error";
    case 4: return "stopping";
  }
  return "?";
}

struct Entry {
  kestrel_msgs::msg::Health health;
  double received_s = 0;
};

void print_table(const std::map<std::string, Entry>& entries) {
  std::printf("%-16s %-14s %7s %-9s %8s %6s %7s %8s %8s  %s\n", "COMPONENT", "HOST", "PID", "STATE", "UPTIME",
              "CPU%", "RSS MB", "LOOP p50", "LOOP p99", "TOPICS / LAST ERROR");
  double now = now_s();
  for (const auto& [name, e] : entries) {
    const auto& h = e.health;
    std::string topics;
    for (const auto& t : h.topics()) {
      char buf[96];
      std::snprintf(buf, sizeof(buf), "%s%s %.1fHz", t.direction() == 0 ? ">" : "<", t.topic().c_str(), t.rate_hz());
      topics += (topics.empty() ? "" : "  ") + std::string(buf);
    }
    bool stale = now - e.received_s > 3.0;
    std::string state = stale ? "silent" : state_name(h.state());
    std::printf("%-16s %-14s %7u %-9s %7.0fs %6.1f %7.1f %7.2fms %7.2fms  %s%s%s\n", name.c_str(), h.host().c_str(),
                h.pid(), state.c_str(), h.uptime_s(), h.cpu_percent(), h.rss_mb(), h.loop_latency_p50_ms(),
                h.loop_latency_p99_ms(), topics.c_str(), h.last_error().empty() ? "" : "  ! ",
                h.last_error().c_str());
  }
  std::fflush(stdout);
}

}  // namespace

int top(const DdsFlags& dds, bool once, double wait_s) {
  try {
    Node node(tool_node_options(dds, false));
    install_interrupt_handler();
    std::mutex mutex;
    std::map<std::string, Entry> entries;
    auto reader = detail::make_reader(node, topics::health.info, [&](std::shared_ptr<void> s, const SampleMeta&) {
      auto* h = static_cast<kestrel_msgs::msg::Health*>(s.get());
      std::lock_guard<std::mutex> lock(mutex);
      entries[h->component_name()] = {*h, now_s()};
    });
    if (once) {
      for (double t = 0; t < wait_s && !interrupted(); t += 0.05)
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
      std::lock_guard<std::mutex> lock(mutex);
      if (entries.empty()) {
        std::cout << "no component seen on domain " << dds.domain << " within " << wait_s << " s\n";
        return 0;
      }
      print_table(entries);
      return 0;
    }
    bool tty = isatty(STDOUT_FILENO);
    while (!interrupted()) {
      {
        std::lock_guard<std::mutex> lock(mutex);
        if (tty) std::printf("\033[H\033[2J");
        print_table(entries);
        if (!tty) std::printf("\n");
      }
      for (int i = 0; i < 20 && !interrupted(); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "kestrel top: " << e.what() << "\n";
    return 3;
  }
}

}  // namespace kestrel::cli
