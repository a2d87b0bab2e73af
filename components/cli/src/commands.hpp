// The kestrel CLI's subcommands. Each returns the process exit code.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "kestrel/runtime/node.hpp"

namespace kestrel::cli {

struct DdsFlags {
  std::string vehicle;
  std::string domain;
  std::string profile;
};

// A node for a CLI tool: no health, no instance lock. Throws StartupError.
kestrel::runtime::NodeOptions tool_node_options(const DdsFlags& flags, bool track_discovery);

int topic_list(const DdsFlags& dds, double wait_s);
int topic_echo(const DdsFlags& dds, const std::string& topic, bool once, int count, double timeout_s, bool full);
int topic_hz(const DdsFlags& dds, const std::string& topic, double duration_s, int window);
int top(const DdsFlags& dds, bool once, double wait_s);
int launch(const std::string& file, const std::vector<std::string>& args, double stop_timeout_s);

struct RecordArgs {
  std::string output = "recording.mcap";
  std::vector<std::string> topics;   // empty: every registry topic
  std::vector<std::string> exclude;
  std::string compression = "zstd";
  double chunk_size_mb = 4.0;
  double chunk_duration_s = 1.0;
  double split_size_mb = 0.0;
  double split_duration_s = 0.0;
  double duration_s = 0.0;  // 0: until SIGINT/SIGTERM
  uint64_t max_messages = 0;  // > 0: stop once this many have arrived (tests: a known recording's size)
  bool overwrite = false;
  std::string stats_json;   // counts, MB, CPU and RSS at the end (benchmarks, tests)
};
int record(const DdsFlags& dds, const RecordArgs& args);

struct PlayArgs {
  std::string file;
  double rate = 1.0;
  double start_s = 0.0;
  std::vector<std::string> topics;
  std::vector<std::string> exclude;
  bool loop = false;
  std::string vehicle;  // "": the recording's
  double clock_hz = 0.0;  // > 0: publish the recorded clock at this rate
  double wait_subscribers_s = 0.0;
  std::string stats_json;
};
int play(const DdsFlags& dds, const PlayArgs& args);

int bag_info(const std::string& path, bool verify);
int bag_recover(const std::string& in, const std::string& out, const std::string& compression);

}  // namespace kestrel::cli
