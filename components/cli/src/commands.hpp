// The kestrel CLI's subcommands. Each returns the process exit code.
#pragma once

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

}  // namespace kestrel::cli
