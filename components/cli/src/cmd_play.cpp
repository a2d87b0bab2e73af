// kestrel play: republishes a recording with its recorded timing and QoS. Everything selected is
// checked before the first message goes out (plan_playback), and every message is decoded with
// the registry type's deserialiser before it is published: a message that does not decode is
// reported with its file offset and not published.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>
#include <thread>

#include "commands.hpp"
#include "kestrel/common/json.hpp"
#include "kestrel/common/stats.hpp"
#include "kestrel/recording/playback.hpp"
#include "kestrel/runtime/convert.hpp"
#include "kestrel/runtime/pubsub.hpp"
#include "kestrel/runtime/raw_endpoint.hpp"
#include "rosgraph_msgs/msg/Clock.h"
#include "tool_signals.hpp"

namespace kestrel::cli {

using namespace kestrel::runtime;
namespace rec = kestrel::recording;
using Steady = std::chrono::steady_clock;

namespace {

std::vector<rec::RegistryTopic> registry() {
  std::vector<rec::RegistryTopic> out;
  for (const auto& t : all_topics()) {
    out.push_back({t.name, t.ros_type_name,
                   {t.qos.reliability == Qos::Reliability::Reliable,
                    t.qos.durability == Qos::Durability::TransientLocal, t.qos.depth}});
  }
  return out;
}

struct Output {
  const TopicInfo* topic = nullptr;
  std::shared_ptr<RawWriter> writer;
  bool reliable = false;
  uint64_t published = 0, undecodable = 0, refused = 0;
};

// Publishes the recording's time at clock_hz while playback runs (kestrel play --clock).
class ClockThread {
 public:
  ClockThread(Node& node, double hz, std::function<uint64_t()> now_recorded)
      : pub_(node, kestrel::topics::clock), now_(std::move(now_recorded)) {
    thread_ = std::thread([this, hz] {
      const auto period = std::chrono::duration_cast<Steady::duration>(std::chrono::duration<double>(1.0 / hz));
      auto next = Steady::now();
      while (!stop_) {
        rosgraph_msgs::msg::Clock c;
        c.clock(to_time_msg(static_cast<int64_t>(now_())));
        pub_.publish(c);
        next += period;
        std::this_thread::sleep_until(next);
      }
    });
  }
  ~ClockThread() {
    stop_ = true;
    thread_.join();
  }

 private:
  Publisher<rosgraph_msgs::msg::Clock> pub_;
  std::function<uint64_t()> now_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

// A raw writer per played channel, offering the recorded QoS (the topic's keyed flag kept).
std::map<uint16_t, Output> make_outputs(Node& node, const rec::PlayPlan& plan) {
  std::map<uint16_t, Output> outputs;
  for (const auto& c : plan.channels) {
    Output o;
    o.topic = find_topic(c.name);
    Qos q = o.topic->qos;
    q.reliability = c.qos.reliable ? Qos::Reliability::Reliable : Qos::Reliability::BestEffort;
    q.durability = c.qos.transient_local ? Qos::Durability::TransientLocal : Qos::Durability::Volatile;
    q.depth = c.qos.depth;
    o.reliable = c.qos.reliable;
    o.writer = make_raw_writer(node, *o.topic, q);
    outputs[c.channel_id] = o;
  }
  return outputs;
}

// The closing line: messages, time, lateness, what did not decode. Returns the undecodable count.
uint64_t print_summary(const std::map<uint16_t, Output>& outputs, const std::vector<double>& late_ms, double elapsed) {
  uint64_t published = 0, undecodable = 0;
  for (const auto& [id, o] : outputs) {
    published += o.published;
    undecodable += o.undecodable;
  }
  const Percentiles p = summarize(late_ms);
  std::printf("kestrel play: %llu messages in %.1f s, behind their recorded times by p50 %.2f / p99 %.2f ms%s\n",
              static_cast<unsigned long long>(published), elapsed, p.p50, p.p99,
              undecodable > 0 ? (", " + std::to_string(undecodable) + " not decodable (not published)").c_str() : "");
  return undecodable;
}

void wait_for_subscribers(const std::map<uint16_t, Output>& outputs, double timeout_s) {
  const auto deadline = Steady::now() + std::chrono::duration<double>(timeout_s);
  while (Steady::now() < deadline && !interrupted()) {
    bool all = true;
    for (const auto& [id, o] : outputs) all = all && matched_readers(*o.writer) > 0;
    if (all) return;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  for (const auto& [id, o] : outputs) {
    if (matched_readers(*o.writer) == 0) {
      std::cerr << "kestrel play: nobody subscribes to " << o.topic->name << " after " << timeout_s << " s; playing anyway\n";
    }
  }
}

void write_stats(const std::string& path, const std::map<uint16_t, Output>& outputs, const std::vector<double>& late_ms,
                 double elapsed_s) {
  using kestrel::json::Json;
  Json topics = Json::object();
  for (const auto& [id, o] : outputs) {
    topics[o.topic->name] = {{"published", o.published}, {"undecodable", o.undecodable}, {"refused", o.refused}};
  }
  const Percentiles p = summarize(late_ms);
  const Json j = {{"elapsed_s", elapsed_s},
                  {"messages", late_ms.size()},
                  {"late_ms", {{"p50", p.p50}, {"p99", p.p99}, {"max", p.max}}},
                  {"topics", topics}};
  std::ofstream(path) << kestrel::json::to_text(j, 2) << "\n";
}

}  // namespace

// The command's sequence: open and check the file, set up the writers and the clock, pace the
// messages, report. Long because each step reads in order here; the pieces are above.
int play(const DdsFlags& dds, const PlayArgs& a) {
  std::unique_ptr<rec::McapReader> file;
  try {
    file = std::make_unique<rec::McapReader>(a.file);
  } catch (const rec::McapError& e) {
    std::cerr << "kestrel play: " << e.what() << "\n";
    return 2;
  }
  if (!file->indexed()) {
    std::cerr << "kestrel play: " << a.file << ": " << file->summary_problem()
              << (file->damage().empty() ? "" : "; offset " + std::to_string(file->damage_offset()) + ": " + file->damage())
              << "\nkestrel play: `kestrel bag recover " << a.file << "` writes an indexed copy of what can be read\n";
    return 2;
  }
  std::vector<std::string> exclude = a.exclude;
  if (a.clock_hz > 0) exclude.push_back("clock");  // this playback publishes its own
  const rec::PlayPlan plan = rec::plan_playback(*file, registry(), a.topics, exclude);
  if (!plan.problems.empty()) {
    for (const auto& p : plan.problems) std::cerr << "kestrel play: " << p << "\n";
    std::cerr << "kestrel play: nothing published (choose what to play with --topics / --exclude)\n";
    return 2;
  }
  if (plan.channels.empty()) {
    std::cerr << "kestrel play: " << a.file << ": no channel to play\n";
    return 2;
  }
  DdsFlags target = dds;
  target.vehicle = a.vehicle.empty() ? plan.vehicle : a.vehicle;
  try {
    Node node(tool_node_options(target, false));
    install_interrupt_handler();
    std::map<uint16_t, Output> outputs = make_outputs(node, plan);
    if (a.wait_subscribers_s > 0) wait_for_subscribers(outputs, a.wait_subscribers_s);

    const rec::McapStatistics& st = file->statistics();
    rec::PlaybackTimeline timeline{st.message_start_time + static_cast<uint64_t>(a.start_s * 1e9), a.rate};
    rec::McapReadOptions ro;
    ro.start_time = timeline.origin_ns;
    for (const auto& [id, o] : outputs) ro.channels.insert(id);
    std::atomic<int64_t> pass_start_ns{Steady::now().time_since_epoch().count()};
    std::unique_ptr<ClockThread> clock;
    if (a.clock_hz > 0) {
      clock = std::make_unique<ClockThread>(node, a.clock_hz, [&] {
        const double elapsed = 1e-9 * static_cast<double>(Steady::now().time_since_epoch().count() - pass_start_ns.load());
        return timeline.recorded_ns(std::max(0.0, elapsed));
      });
    }
    std::printf("kestrel play: %s: %zu topics as vehicle %s, rate %g%s\n", a.file.c_str(), outputs.size(),
                target.vehicle.c_str(), a.rate, a.loop ? ", looping" : "");
    std::fflush(stdout);
    std::vector<double> late_ms;
    const auto started = Steady::now();
    do {
      const Steady::time_point pass_start = Steady::now();
      pass_start_ns = pass_start.time_since_epoch().count();
      file->read_messages(ro, [&](const rec::McapMessageView& m) {
        if (interrupted()) return false;
        Output& o = outputs.at(m.channel_id);
        const auto due = pass_start + std::chrono::duration_cast<Steady::duration>(
                                          std::chrono::duration<double>(timeline.due_s(m.log_time)));
        std::this_thread::sleep_until(due);
        if (!decodes(*o.topic, m.data, m.size)) {
          ++o.undecodable;
          std::cerr << "kestrel play: " << a.file << ": offset " << m.chunk_offset << ": message at +"
                    << m.offset_in_chunk << " of the chunk's records on " << o.topic->name << " does not decode as "
                    << o.topic->ros_type_name << "; not published\n";
          return true;
        }
        if (!write_raw(*o.writer, m.data, m.size)) ++o.refused;
        ++o.published;
        late_ms.push_back(1e3 * std::chrono::duration<double>(Steady::now() - due).count());
        return true;
      });
    } while (a.loop && !interrupted());
    for (auto& [id, o] : outputs) {
      if (o.reliable) wait_for_acknowledgments(*o.writer, 5.0);
    }
    clock.reset();
    const double elapsed = std::chrono::duration<double>(Steady::now() - started).count();
    const uint64_t undecodable = print_summary(outputs, late_ms, elapsed);
    if (!a.stats_json.empty()) write_stats(a.stats_json, outputs, late_ms, elapsed);
    return undecodable > 0 ? 1 : 0;
  } catch (const rec::McapError& e) {
    std::cerr << "kestrel play: " << e.what() << " (playback stopped there)\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "kestrel play: " << e.what() << "\n";
    return 3;
  }
}

}  // namespace kestrel::cli
