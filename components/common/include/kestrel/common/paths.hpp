// Where Kestrel's configuration and scenario files are, for every process and tool: one lookup,
// so the simulator and the planner of one launch read the same scenario file.
#pragma once

#include <string>

namespace kestrel {

// $KESTREL_CONFIG_DIR when set; else <exe>/../share/kestrel/config (installed), <exe>/../../config
// (the build tree's binaries), the source tree's config/ (compiled in), each only if it holds dds/;
// else ./config.
std::string find_config_dir();

// $KESTREL_SCENARIO_DIR when set (a benchmark's copy, a user's folder), else <config_dir>/scenarios.
std::string scenario_dir(const std::string& config_dir);
inline std::string scenario_dir() { return scenario_dir(find_config_dir()); }

// A scenario NAME (no extension, no folder) is <dir>/NAME.yaml; anything else is a path as given.
std::string scenario_path(const std::string& name_or_path, const std::string& dir);
inline std::string scenario_path(const std::string& name_or_path) { return scenario_path(name_or_path, scenario_dir()); }

}  // namespace kestrel
