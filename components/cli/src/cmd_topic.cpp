// kestrel topic list / echo / hz
#include <algorithm>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <deque>
#include <iostream>
#include <map>
#include <mutex>
#include <set>
#include <thread>

#include "commands.hpp"
#include "kestrel/cli/cdr_yaml.hpp"
#include "kestrel/runtime/discovery.hpp"
#include "kestrel/runtime/endpoint.hpp"
#include "kestrel/runtime/topics.hpp"
#include "tool_signals.hpp"

namespace kestrel::cli {

using namespace kestrel::runtime;

namespace {

const TopicInfo* lookup_or_explain(const std::string& cmd, const std::string& name) {
  const TopicInfo* t = find_topic(name);
  if (t == nullptr) {
    std::string known;
    for (const auto& k : all_topics()) known += (known.empty() ? "" : ", ") + k.name;
    std::cerr << "kestrel topic " << cmd << ": unknown topic '" << name << "' (registry topics: " << known << ")\n";
  }
  return t;
}

void sleep_s(double s) { std::this_thread::sleep_for(std::chrono::duration<double>(s)); }

}  // namespace

int topic_list(const DdsFlags& dds, double wait_s) {
  try {
    Node node(tool_node_options(dds, true));
    install_interrupt_handler();
    for (double t = 0; t < wait_s && !interrupted(); t += 0.05) sleep_s(0.05);
    std::map<std::string, std::string> who;  // guid prefix -> "component@host"
    for (const auto& p : discovered_participants(node)) {
      if (!p.alive) continue;
      who[p.guid_prefix] = (p.component.empty() ? p.name : p.component) + (p.host.empty() ? "" : "@" + p.host);
    }
    struct Row {
      std::string type;
      std::set<std::string> publishers;
      int subscribers = 0;
    };
    std::map<std::string, Row> rows;
    for (const auto& e : discovered_endpoints(node)) {
      if (!e.alive || !who.count(e.participant_guid_prefix)) continue;
      auto& r = rows[e.topic];
      const TopicInfo* info = find_topic(e.topic);
      r.type = info != nullptr && info->dds_type_name == e.type ? info->ros_type_name : e.type;
      if (e.writer) {
        r.publishers.insert(who[e.participant_guid_prefix]);
      } else {
        ++r.subscribers;
      }
    }
    if (rows.empty()) {
      std::cout << "no topics seen on domain " << dds.domain << " within " << wait_s << " s\n";
      return 0;
    }
    std::size_t w = 0, tw = 0;
    for (const auto& kv : rows) {
      w = std::max(w, kv.first.size());
      tw = std::max(tw, kv.second.type.size());
    }
    for (const auto& [topic, r] : rows) {
      std::string pubs;
      for (const auto& p : r.publishers) pubs += (pubs.empty() ? "" : ", ") + p;
      std::printf("%-*s  %-*s  publishers: %s  subscribers: %d\n", static_cast<int>(w), topic.c_str(),
                  static_cast<int>(tw), r.type.c_str(), pubs.empty() ? "-" : pubs.c_str(), r.subscribers);
    }
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "kestrel topic list: " << e.what() << "\n";
    return 3;
  }
}

int topic_echo(const DdsFlags& dds, const std::string& name, bool once, int count, double timeout_s, bool full) {
  const TopicInfo* info = lookup_or_explain("echo", name);
  if (info == nullptr) return 2;
  if (once) count = 1;
  try {
    Schema schema = Schema::embedded();
    Node node(tool_node_options(dds, false));
    install_interrupt_handler();
    std::mutex mutex;
    std::condition_variable cv;
    std::deque<std::shared_ptr<void>> samples;
    auto reader = detail::make_reader(node, *info, [&](std::shared_ptr<void> s, const SampleMeta&) {
      std::lock_guard<std::mutex> lock(mutex);
      samples.push_back(std::move(s));
      if (samples.size() > 100) samples.pop_front();
      cv.notify_one();
    });
    YamlOptions yaml;
    if (full) yaml.max_array_items = static_cast<std::size_t>(-1);
    int printed = 0;
    auto last = std::chrono::steady_clock::now();
    while (!interrupted() && (count <= 0 || printed < count)) {
      std::shared_ptr<void> s;
      {
        std::unique_lock<std::mutex> lock(mutex);
        cv.wait_for(lock, std::chrono::milliseconds(100), [&] { return !samples.empty(); });
        if (!samples.empty()) {
          s = samples.front();
          samples.pop_front();
        }
      }
      if (!s) {
        if (timeout_s > 0 && std::chrono::steady_clock::now() - last > std::chrono::duration<double>(timeout_s)) {
          std::cerr << "kestrel topic echo: no sample on " << wire_name(dds.vehicle, info->name) << " within "
                    << timeout_s << " s\n";
          return 1;
        }
        continue;
      }
      last = std::chrono::steady_clock::now();
      std::cout << cdr_to_yaml(schema, info->ros_type_name, detail::serialize(*info, s.get()), yaml) << "---\n"
                << std::flush;
      ++printed;
    }
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "kestrel topic echo: " << e.what() << "\n";
    return 3;
  }
}

int topic_hz(const DdsFlags& dds, const std::string& name, double duration_s, int window) {
  const TopicInfo* info = lookup_or_explain("hz", name);
  if (info == nullptr) return 2;
  try {
    Node node(tool_node_options(dds, false));
    install_interrupt_handler();
    struct Arrival {
      double t;
      uint32_t bytes;
    };
    std::mutex mutex;
    std::deque<Arrival> arrivals;
    detail::ReaderOptions ro;
    ro.measure_size = true;
    auto reader = detail::make_reader(
        node, *info,
        [&](std::shared_ptr<void>, const SampleMeta& m) {
          std::lock_guard<std::mutex> lock(mutex);
          arrivals.push_back({1e-9 * static_cast<double>(now_ns()), m.serialized_bytes});
        },
        ro);
    const std::string wire = wire_name(dds.vehicle, info->name);
    auto start = std::chrono::steady_clock::now();
    while (!interrupted()) {
      sleep_s(1.0);
      double now = now_s();
      std::vector<Arrival> a;
      {
        std::lock_guard<std::mutex> lock(mutex);
        while (!arrivals.empty() && (window > 0 ? static_cast<int>(arrivals.size()) > window
                                                 : now - arrivals.front().t > 5.0)) {
          arrivals.pop_front();
        }
        a.assign(arrivals.begin(), arrivals.end());
      }
      if (a.size() < 2) {
        std::printf("%s: no samples\n", wire.c_str());
      } else {
        std::vector<double> periods;
        double bytes = 0;
        for (std::size_t i = 1; i < a.size(); ++i) {
          periods.push_back(a[i].t - a[i - 1].t);
          bytes += a[i].bytes;
        }
        double span = a.back().t - a.front().t;
        double mean = span / static_cast<double>(periods.size());
        double var = 0;
        for (double p : periods) var += (p - mean) * (p - mean);
        double jitter = std::sqrt(var / static_cast<double>(periods.size()));
        auto [mn, mx] = std::minmax_element(periods.begin(), periods.end());
        double bw = bytes / span;
        std::printf("%s: rate %.2f Hz  jitter %.2f ms  period min %.1f ms max %.1f ms  bandwidth %.2f MB/s  (%zu samples)\n",
                    wire.c_str(), 1.0 / mean, jitter * 1e3, *mn * 1e3, *mx * 1e3, bw / 1e6, a.size());
      }
      std::fflush(stdout);
      if (duration_s > 0 &&
          std::chrono::steady_clock::now() - start >= std::chrono::duration<double>(duration_s)) {
        break;
      }
    }
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "kestrel topic hz: " << e.what() << "\n";
    return 3;
  }
}

}  // namespace kestrel::cli
