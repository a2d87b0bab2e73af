// kestrel: the command line for a running Kestrel system.
//   kestrel topic list | echo TOPIC | hz TOPIC     what DDS carries
//   kestrel top                                    one row per live component (system/health)
//   kestrel launch FILE.yaml [--arg k=v]           start a set of processes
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
  return 2;
}
