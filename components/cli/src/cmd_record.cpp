// kestrel record: every registry topic of a vehicle (or a list, minus --exclude) into one MCAP
// file, CDR payloads as received (raw readers: nothing is decoded), one channel per topic with its
// QoS as rosbag2 writes it. The DDS side only copies bytes into the recorder's queue; the
// recorder's thread compresses and writes (components/recording/include/kestrel/recording/recorder.hpp).
#include <sys/resource.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <thread>

#include "commands.hpp"
#include "kestrel/cli/idl_schema.hpp"
#include "kestrel/common/json.hpp"
#include "kestrel/recording/bag_info.hpp"
#include "kestrel/recording/qos_metadata.hpp"
#include "kestrel/recording/recorder.hpp"
#include "kestrel/runtime/raw_endpoint.hpp"
#include "kestrel/runtime/topics.hpp"
#include "tool_signals.hpp"

namespace kestrel::cli {

using namespace kestrel::runtime;
namespace rec = kestrel::recording;

namespace {

// The registry topics to record; "" with the reason when a name is unknown.
std::vector<const TopicInfo*> select_topics(const RecordArgs& a, std::string* error) {
  std::vector<const TopicInfo*> out;
  for (const auto& name : a.exclude) {
    if (!name.empty() && find_topic(name) == nullptr) *error = "unknown topic '" + name + "' in --exclude";
  }
  auto excluded = [&](const TopicInfo& t) {
    for (const auto& name : a.exclude) {
      if (!name.empty() && find_topic(name) == &t) return true;
    }
    return false;
  };
  if (a.topics.empty()) {
    for (const auto& t : all_topics()) {
      if (!excluded(t)) out.push_back(&t);
    }
  } else {
    for (const auto& name : a.topics) {
      const TopicInfo* t = find_topic(name);
      if (t == nullptr) {
        *error = "unknown topic '" + name + "'";
      } else if (!excluded(*t)) {
        out.push_back(t);
      }
    }
  }
  if (!error->empty()) {
    std::string known;
    for (const auto& k : all_topics()) known += (known.empty() ? "" : ", ") + k.name;
    *error += " (registry topics: " + known + ")";
  }
  return out;
}

rec::RecorderChannel channel_for(const TopicInfo& t, const std::string& vehicle, const Schema& idl) {
  rec::RecorderChannel c;
  c.topic = "/" + vehicle + "/" + t.name;
  c.schema = rec::schema_for(t.ros_type_name);
  const bool reliable = t.qos.reliability == Qos::Reliability::Reliable;
  const bool latched = t.qos.durability == Qos::Durability::TransientLocal;
  c.metadata[rec::kQosMetadataKey] = rec::offered_qos_profiles_yaml({reliable, latched, t.qos.depth});
  const StructDef* def = idl.find(t.ros_type_name);
  c.stamp_in_header = def != nullptr && !def->fields.empty() && def->fields[0].type.name == "std_msgs::msg::Header";
  return c;
}

double cpu_seconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
         1e-6 * static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

double max_rss_mb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_maxrss) / 1024.0;  // ru_maxrss is in KiB on Linux
}

// Processes started with KESTREL_WAIT_FOR_RECORDER wait until they know all the readers a recorder
// has: it announces how many, per participant (host-local topics on kestrel_local where the profile has one).
NodeOptions recorder_node_options(const DdsFlags& dds, const std::vector<const TopicInfo*>& topics) {
  NodeOptions no = tool_node_options(dds, false);
  no.component = "record";
  const bool local = profile_has_local_participant(no);
  int on_local = 0;
  for (const TopicInfo* t : topics) on_local += (local && t->host_local) ? 1 : 0;
  no.properties = {{kRecorderProperty, std::to_string(::getpid()) + "@" + no.vehicle},
                   {std::string(kRecorderReadersProperty) + "kestrel", std::to_string(topics.size() - on_local)},
                   {std::string(kRecorderReadersProperty) + "kestrel_local", std::to_string(on_local)}};
  return no;
}

void print_summary(const rec::RecorderStats& s, double elapsed_s) {
  uint64_t messages = 0, dropped = 0, bytes = 0;
  for (const auto& c : s.channels) {
    messages += c.written;
    bytes += c.bytes;
    const uint64_t lost = c.dropped_queue + c.dropped_stopped;
    dropped += lost;
    if (c.received == 0) continue;
    std::printf("  %-40s %8llu messages %10.1f KiB%s\n", c.topic.c_str(), static_cast<unsigned long long>(c.written),
                static_cast<double>(c.bytes) / 1024.0,
                lost > 0 ? (" (" + std::to_string(lost) + " not written)").c_str() : "");
  }
  std::printf("kestrel record: %llu messages, %.1f MiB of payload in %.1f s (%.2f MB/s); %s on disk in %zu file%s%s\n",
              static_cast<unsigned long long>(messages), static_cast<double>(bytes) / (1 << 20), elapsed_s,
              elapsed_s > 0 ? 1e-6 * static_cast<double>(bytes) / elapsed_s : 0.0,
              rec::human_bytes(s.file_bytes).c_str(), s.files.size(), s.files.size() == 1 ? "" : "s",
              dropped > 0 ? (", " + std::to_string(dropped) + " messages not written").c_str() : "");
  std::fflush(stdout);
}

void write_stats(const std::string& path, const rec::RecorderStats& s, double elapsed_s, double cpu_s) {
  using kestrel::json::Json;
  Json topics = Json::object();
  for (const auto& c : s.channels) {
    topics[c.topic] = {{"received", c.received},         {"written", c.written},
                       {"dropped_queue", c.dropped_queue}, {"dropped_stopped", c.dropped_stopped},
                       {"bytes", c.bytes}};
  }
  const Json j = {{"files", s.files},
                  {"file_bytes", s.file_bytes},
                  {"elapsed_s", elapsed_s},
                  {"cpu_s", cpu_s},
                  {"max_rss_mb", max_rss_mb()},
                  {"max_queue_bytes", s.max_queue_bytes},
                  {"failure", s.failure},
                  {"topics", topics}};
  std::ofstream(path) << kestrel::json::to_text(j, 2) << "\n";
}

}  // namespace

int record(const DdsFlags& dds, const RecordArgs& a) {
  std::string error;
  const std::vector<const TopicInfo*> topics = select_topics(a, &error);
  if (!error.empty()) {
    std::cerr << "kestrel record: " << error << "\n";
    return 2;
  }
  rec::RecorderOptions o;
  o.path = a.output;
  if (!rec::parse_compression(a.compression, &o.writer.compression)) {
    std::cerr << "kestrel record: --compression '" << a.compression << "': expected zstd, lz4 or none\n";
    return 2;
  }
  o.writer.overwrite = a.overwrite;
  o.writer.library = "kestrel record";
  o.writer.chunk_size = static_cast<uint64_t>(a.chunk_size_mb * (1 << 20));
  o.chunk_duration_s = a.chunk_duration_s;
  o.split_size_bytes = static_cast<uint64_t>(a.split_size_mb * (1 << 20));
  o.split_duration_s = a.split_duration_s;
  try {
    const Schema idl = Schema::embedded();
    rec::Recorder recorder(o);
    std::vector<int> channels;
    for (const TopicInfo* t : topics) channels.push_back(recorder.add_channel(channel_for(*t, dds.vehicle, idl)));
    NodeOptions no = recorder_node_options(dds, topics);
    Node node(no);
    install_interrupt_handler();
    const auto start = std::chrono::steady_clock::now();
    const double cpu_start = cpu_seconds();
    {
      std::vector<std::shared_ptr<RawReader>> readers;
      for (std::size_t i = 0; i < topics.size(); ++i) {
        const int ch = channels[i];
        // A burst waits in the reader's history rather than being replaced there; host-local
        // topics keep their own depth, which config/dds/shm.xml sizes the shared memory for.
        RawReaderOptions ro;
        ro.depth = topics[i]->host_local ? topics[i]->qos.depth : std::max(topics[i]->qos.depth, 32);
        readers.push_back(make_raw_reader(
            node, *topics[i],
            [&recorder, ch](std::vector<uint8_t>&& cdr, const SampleMeta& m) {
              const int64_t received = m.reception_stamp_ns > 0 ? m.reception_stamp_ns : system_now_ns();
              recorder.push(ch, std::move(cdr), received, m.source_stamp_ns > 0 ? m.source_stamp_ns : received);
            },
            ro));
      }
      std::printf("kestrel record: recording %zu topics of vehicle %s to %s\n", topics.size(), dds.vehicle.c_str(),
                  o.path.c_str());
      std::fflush(stdout);
      while (!interrupted() && !recorder.failed()) {
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
        if (a.duration_s > 0 && std::chrono::steady_clock::now() - start >= std::chrono::duration<double>(a.duration_s)) break;
        if (a.max_messages > 0) {
          uint64_t received = 0;
          for (const auto& c : recorder.stats().channels) received += c.received;
          if (received >= a.max_messages) break;
        }
      }
    }  // readers gone: nothing more arrives
    const rec::RecorderStats s = recorder.stop();
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    print_summary(s, elapsed);
    if (!a.stats_json.empty()) write_stats(a.stats_json, s, elapsed, cpu_seconds() - cpu_start);
    if (!s.failure.empty()) {
      std::cerr << "kestrel record: " << s.failure << "\n";
      return 4;
    }
    return 0;
  } catch (const rec::McapError& e) {
    std::cerr << "kestrel record: " << e.what() << "\n";
    return 3;
  } catch (const std::exception& e) {
    std::cerr << "kestrel record: " << e.what() << "\n";
    return 3;
  }
}

}  // namespace kestrel::cli
