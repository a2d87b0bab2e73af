#include "kestrel/common/paths.hpp"

#include <cstdlib>
#include <filesystem>
#include <vector>

#ifndef KESTREL_SOURCE_CONFIG_DIR
#define KESTREL_SOURCE_CONFIG_DIR ""
#endif

namespace kestrel {

namespace fs = std::filesystem;

std::string find_config_dir() {
  if (const char* env = std::getenv("KESTREL_CONFIG_DIR"); env != nullptr && *env) return env;
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  std::vector<fs::path> candidates;
  if (!ec) {
    candidates.push_back(exe.parent_path().parent_path() / "share" / "kestrel" / "config");
    candidates.push_back(exe.parent_path().parent_path().parent_path() / "config");
  }
  if (*KESTREL_SOURCE_CONFIG_DIR) candidates.emplace_back(KESTREL_SOURCE_CONFIG_DIR);
  for (const fs::path& candidate : candidates)
    if (fs::is_directory(candidate / "dds", ec)) return candidate.string();
  return "config";
}

std::string scenario_dir(const std::string& config_dir) {
  if (const char* env = std::getenv("KESTREL_SCENARIO_DIR"); env != nullptr && *env) return env;
  return (fs::path(config_dir) / "scenarios").string();
}

std::string scenario_path(const std::string& name_or_path, const std::string& dir) {
  const fs::path p(name_or_path);
  if (p.has_extension() || p.has_parent_path()) return name_or_path;
  return (fs::path(dir) / (name_or_path + ".yaml")).string();
}

}  // namespace kestrel
