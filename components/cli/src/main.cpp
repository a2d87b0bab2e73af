// kestrel: the command line for a running Kestrel system.
//   kestrel topic list | echo TOPIC | hz TOPIC     what DDS carries
//   kestrel top                                    one row per live component (system/health)
//   kestrel launch FILE.yaml [--arg k=v]           start a set of processes
//   kestrel record [-o FILE] [--topics a,b]        every registry topic into one MCAP file
//   kestrel play FILE [--rate R] [--clock]         republish a recording with its timing and QoS
//   kestrel bag info FILE | recover FILE           what a recording holds; repair a damaged one
#include <CLI/CLI.hpp>

#include <cstdlib>
#include <iostream>

#include "commands.hpp"

namespace {
std::string env_or(const char* name, const char* fallback) {
  const char* v = std::getenv(name);
  return (v != nullptr && *v) ? v : fallback;
}
}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"kestrel: inspect and launch a Kestrel system", "kestrel"};
  app.require_subcommand(1);
  kestrel::cli::DdsFlags dds{env_or("KESTREL_VEHICLE", "uav1"), env_or("ROS_DOMAIN_ID", "0"),
                             env_or("KESTREL_DDS_PROFILE", "shm")};
  auto add_dds = [&dds](CLI::App* c) {
    c->add_option("--vehicle", dds.vehicle, "vehicle namespace (env KESTREL_VEHICLE)");
    c->add_option("--domain", dds.domain, "DDS domain id (env ROS_DOMAIN_ID)");
    c->add_option("--dds-profile", dds.profile, "shm, udp or a Fast DDS XML file (env KESTREL_DDS_PROFILE)");
  };

  auto* topic = app.add_subcommand("topic", "list, print or time topics");
  topic->require_subcommand(1);
  double wait_s = 2.0;
  auto* list = topic->add_subcommand("list", "topics discovery sees, with types and publishers' hosts");
  list->add_option("--wait", wait_s, "seconds to listen for discovery")->capture_default_str();
  add_dds(list);

  std::string name;
  bool once = false, full = false;
  int count = 0;
  double timeout_s = 0.0;
  auto* echo = topic->add_subcommand("echo", "print samples of a topic as YAML");
  echo->add_option("topic", name, "registry name (vehicle/odometry) or wire name (rt/uav1/vehicle/odometry)")
      ->required();
  echo->add_flag("--once", once, "print one sample and exit");
  echo->add_option("--count", count, "exit after this many samples");
  echo->add_option("--timeout", timeout_s, "exit 1 if no sample arrives within this many seconds");
  echo->add_flag("--full", full, "print whole arrays");
  add_dds(echo);

  double duration_s = 0.0;
  int window = 0;
  auto* hz = topic->add_subcommand("hz", "rate, jitter and bandwidth of a topic");
  hz->add_option("topic", name, "registry or wire name")->required();
  hz->add_option("--duration", duration_s, "exit after this many seconds (default: until Ctrl-C)");
  hz->add_option("--window", window, "samples in the statistics window (default: the last 5 s)");
  add_dds(hz);

  bool top_once = false;
  auto* top = app.add_subcommand("top", "one row per live component, from system/health");
  top->add_flag("--once", top_once, "print one table and exit");
  top->add_option("--wait", wait_s, "with --once, seconds to collect health first")->capture_default_str();
  add_dds(top);

  std::string launch_file;
  std::vector<std::string> launch_args;
  double stop_timeout_s = 10.0;
  auto* launch = app.add_subcommand("launch", "start the processes of a launch file (config/launch/*.yaml)");
  launch->add_option("file", launch_file, "launch file")->required();
  launch->add_option("--arg", launch_args, "override a launch argument: name=value (repeatable)");
  launch->add_option("--stop-timeout", stop_timeout_s, "seconds a process gets to stop before SIGKILL")
      ->capture_default_str();

  kestrel::cli::RecordArgs rec;
  auto* record = app.add_subcommand("record", "record registry topics into an MCAP file (Foxglove, ros2 bag read it)");
  record->add_option("-o,--output", rec.output, "the file (with --split-*: FILE_0.mcap, FILE_1.mcap, ...)")
      ->capture_default_str();
  record->add_option("--topics", rec.topics, "only these topics (registry names, comma separated; default: all)")
      ->delimiter(',');
  record->add_option("--exclude", rec.exclude, "leave these out (comma separated)")->delimiter(',');
  record->add_option("--compression", rec.compression, "chunk compression: zstd, lz4 or none")->capture_default_str();
  record->add_option("--chunk-size", rec.chunk_size_mb, "MiB of messages per chunk (uncompressed)")->capture_default_str();
  record->add_option("--chunk-duration", rec.chunk_duration_s,
                     "seconds a chunk stays open at most: what a crash can lose")->capture_default_str();
  record->add_option("--split-size", rec.split_size_mb, "start a new file past this many MiB (0: never)");
  record->add_option("--split-duration", rec.split_duration_s, "start a new file past this many seconds (0: never)");
  record->add_option("--duration", rec.duration_s, "stop after this many seconds (default: at SIGINT/SIGTERM)");
  record->add_option("--max-messages", rec.max_messages, "stop once this many messages have arrived");
  record->add_flag("--overwrite", rec.overwrite, "replace an existing file");
  record->add_option("--stats", rec.stats_json, "write counts, bytes, CPU and memory as JSON here at the end");
  add_dds(record);

  kestrel::cli::PlayArgs pl;
  std::string play_vehicle;
  auto* play = app.add_subcommand("play", "republish a recording with its recorded timing and QoS");
  play->add_option("file", pl.file, "an MCAP file")->required();
  play->add_option("--rate", pl.rate, "playback speed (2: twice as fast)")->capture_default_str()->check(CLI::PositiveNumber);
  play->add_option("--start", pl.start_s, "skip this many seconds of the recording")->check(CLI::NonNegativeNumber);
  play->add_option("--topics", pl.topics, "only these (registry or recorded names, comma separated)")->delimiter(',');
  play->add_option("--exclude", pl.exclude, "leave these out (comma separated)")->delimiter(',');
  play->add_flag("--loop", pl.loop, "start again at the end, until Ctrl-C");
  play->add_option("--clock", pl.clock_hz, "publish the recorded clock on rt/<vehicle>/clock at this rate (Hz)")
      ->expected(0, 1)
      ->default_str("100");
  play->add_option("--wait-for-subscribers", pl.wait_subscribers_s,
                   "first wait up to this many seconds until every played topic has a subscriber");
  play->add_option("--stats", pl.stats_json, "write counts and timing errors as JSON here at the end");
  play->add_option("--vehicle", play_vehicle, "publish under this vehicle name (default: the recording's)");
  play->add_option("--domain", dds.domain, "DDS domain id (env ROS_DOMAIN_ID)");
  play->add_option("--dds-profile", dds.profile, "shm, udp or a Fast DDS XML file (env KESTREL_DDS_PROFILE)");

  auto* bag = app.add_subcommand("bag", "inspect and repair recordings");
  bag->require_subcommand(1);
  std::string bag_file, recover_out, recover_compression = "zstd";
  bool verify = false;
  auto* info = bag->add_subcommand("info", "duration, messages and rate per topic, schemas, compression, size");
  info->add_option("file", bag_file, "an MCAP file")->required();
  info->add_flag("--verify", verify, "also read every chunk: CRCs, records, message indexes, statistics");
  auto* recover = bag->add_subcommand("recover", "an indexed copy of what a damaged recording still holds");
  recover->add_option("file", bag_file, "an MCAP file")->required();
  recover->add_option("-o,--output", recover_out, "the copy (default FILE.recovered.mcap)");
  recover->add_option("--compression", recover_compression, "zstd, lz4 or none")->capture_default_str();

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "kestrel: " << e.what() << " (see kestrel --help)\n";
    return 2;
  }
  if (*list) return kestrel::cli::topic_list(dds, wait_s);
  if (*echo) return kestrel::cli::topic_echo(dds, name, once, count, timeout_s, full);
  if (*hz) return kestrel::cli::topic_hz(dds, name, duration_s, window);
  if (*top) return kestrel::cli::top(dds, top_once, wait_s);
  if (*launch) return kestrel::cli::launch(launch_file, launch_args, stop_timeout_s);
  if (*record) return kestrel::cli::record(dds, rec);
  if (*play) {
    pl.vehicle = play_vehicle;
    if (play->count("--clock") > 0 && pl.clock_hz <= 0) pl.clock_hz = 100.0;
    return kestrel::cli::play(dds, pl);
  }
  if (*info) return kestrel::cli::bag_info(bag_file, verify);
  if (*recover) return kestrel::cli::bag_recover(bag_file, recover_out, recover_compression);
  return 2;
}
