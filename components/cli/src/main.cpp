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
#include <string>
#include <vector>

#include "commands.hpp"

namespace {

using kestrel::cli::DdsFlags;

std::string env_or(const char* name, const char* fallback) {
  const char* v = std::getenv(name);
  return (v != nullptr && *v) ? v : fallback;
}

void add_dds(CLI::App* c, DdsFlags& dds) {
  c->add_option("--vehicle", dds.vehicle, "vehicle namespace (env KESTREL_VEHICLE)");
  c->add_option("--domain", dds.domain, "DDS domain id (env ROS_DOMAIN_ID)");
  c->add_option("--dds-profile", dds.profile, "shm, udp or a Fast DDS XML file (env KESTREL_DDS_PROFILE)");
}

// What the inspecting subcommands (topic list / echo / hz, top) were asked.
struct InspectArgs {
  double wait_s = 2.0;
  std::string topic;
  bool once = false, full = false;
  int count = 0;
  double timeout_s = 0.0;
  double duration_s = 0.0;
  int window = 0;
  bool top_once = false;
};

struct LaunchArgs {
  std::string file;
  std::vector<std::string> args;
  double stop_timeout_s = 10.0;
};

struct BagArgs {
  std::string file, recover_out, recover_compression = "zstd";
  bool verify = false;
};

// The subcommands, to see after parsing which one was given.
struct Commands {
  CLI::App *list, *echo, *hz, *top, *launch, *record, *play, *info, *recover;
};

void add_inspect_commands(CLI::App& app, DdsFlags& dds, InspectArgs& a, Commands& c) {
  auto* topic = app.add_subcommand("topic", "list, print or time topics");
  topic->require_subcommand(1);
  c.list = topic->add_subcommand("list", "topics discovery sees, with types and publishers' hosts");
  c.list->add_option("--wait", a.wait_s, "seconds to listen for discovery")->capture_default_str();
  add_dds(c.list, dds);

  c.echo = topic->add_subcommand("echo", "print samples of a topic as YAML");
  c.echo->add_option("topic", a.topic, "registry name (vehicle/odometry) or wire name (rt/uav1/vehicle/odometry)")
      ->required();
  c.echo->add_flag("--once", a.once, "print one sample and exit");
  c.echo->add_option("--count", a.count, "exit after this many samples");
  c.echo->add_option("--timeout", a.timeout_s, "exit 1 if no sample arrives within this many seconds");
  c.echo->add_flag("--full", a.full, "print whole arrays");
  add_dds(c.echo, dds);

  c.hz = topic->add_subcommand("hz", "rate, jitter and bandwidth of a topic");
  c.hz->add_option("topic", a.topic, "registry or wire name")->required();
  c.hz->add_option("--duration", a.duration_s, "exit after this many seconds (default: until Ctrl-C)");
  c.hz->add_option("--window", a.window, "samples in the statistics window (default: the last 5 s)");
  add_dds(c.hz, dds);

  c.top = app.add_subcommand("top", "one row per live component, from system/health");
  c.top->add_flag("--once", a.top_once, "print one table and exit");
  c.top->add_option("--wait", a.wait_s, "with --once, seconds to collect health first")->capture_default_str();
  add_dds(c.top, dds);
}

void add_launch_command(CLI::App& app, LaunchArgs& a, Commands& c) {
  c.launch = app.add_subcommand("launch", "start the processes of a launch file (config/launch/*.yaml)");
  c.launch->add_option("file", a.file, "launch file")->required();
  c.launch->add_option("--arg", a.args, "override a launch argument: name=value (repeatable)");
  c.launch->add_option("--stop-timeout", a.stop_timeout_s, "seconds a process gets to stop before SIGKILL")
      ->capture_default_str();
}

void add_record_command(CLI::App& app, DdsFlags& dds, kestrel::cli::RecordArgs& rec, Commands& c) {
  auto* record = c.record =
      app.add_subcommand("record", "record registry topics into an MCAP file (Foxglove, ros2 bag read it)");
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
  add_dds(record, dds);
}

// kestrel play takes --vehicle as the name to publish under (default: the recording's), so it
// does not share add_dds's --vehicle.
void add_play_command(CLI::App& app, DdsFlags& dds, kestrel::cli::PlayArgs& pl, Commands& c) {
  auto* play = c.play = app.add_subcommand("play", "republish a recording with its recorded timing and QoS");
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
  play->add_option("--vehicle", pl.vehicle, "publish under this vehicle name (default: the recording's)");
  play->add_option("--domain", dds.domain, "DDS domain id (env ROS_DOMAIN_ID)");
  play->add_option("--dds-profile", dds.profile, "shm, udp or a Fast DDS XML file (env KESTREL_DDS_PROFILE)");
}

void add_bag_commands(CLI::App& app, BagArgs& a, Commands& c) {
  auto* bag = app.add_subcommand("bag", "inspect and repair recordings");
  bag->require_subcommand(1);
  c.info = bag->add_subcommand("info", "duration, messages and rate per topic, schemas, compression, size");
  c.info->add_option("file", a.file, "an MCAP file")->required();
  c.info->add_flag("--verify", a.verify, "also read every chunk: CRCs, records, message indexes, statistics");
  c.recover = bag->add_subcommand("recover", "an indexed copy of what a damaged recording still holds");
  c.recover->add_option("file", a.file, "an MCAP file")->required();
  c.recover->add_option("-o,--output", a.recover_out, "the copy (default FILE.recovered.mcap)");
  c.recover->add_option("--compression", a.recover_compression, "zstd, lz4 or none")->capture_default_str();
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"kestrel: inspect and launch a Kestrel system", "kestrel"};
  app.require_subcommand(1);
  DdsFlags dds{env_or("KESTREL_VEHICLE", "uav1"), env_or("ROS_DOMAIN_ID", "0"), env_or("KESTREL_DDS_PROFILE", "shm")};
  Commands c{};
  InspectArgs in;
  LaunchArgs la;
  kestrel::cli::RecordArgs rec;
  kestrel::cli::PlayArgs pl;
  BagArgs bag;
  add_inspect_commands(app, dds, in, c);
  add_launch_command(app, la, c);
  add_record_command(app, dds, rec, c);
  add_play_command(app, dds, pl, c);
  add_bag_commands(app, bag, c);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "kestrel: " << e.what() << " (see kestrel --help)\n";
    return 2;
  }
  namespace cli = kestrel::cli;
  if (*c.list) return cli::topic_list(dds, in.wait_s);
  if (*c.echo) return cli::topic_echo(dds, in.topic, in.once, in.count, in.timeout_s, in.full);
  if (*c.hz) return cli::topic_hz(dds, in.topic, in.duration_s, in.window);
  if (*c.top) return cli::top(dds, in.top_once, in.wait_s);
  if (*c.launch) return cli::launch(la.file, la.args, la.stop_timeout_s);
  if (*c.record) return cli::record(dds, rec);
  if (*c.play) {
    if (c.play->count("--clock") > 0 && pl.clock_hz <= 0) pl.clock_hz = 100.0;
    return cli::play(dds, pl);
  }
  if (*c.info) return cli::bag_info(bag.file, bag.verify);
  if (*c.recover) return cli::bag_recover(bag.file, bag.recover_out, bag.recover_compression);
  return 2;
}
