// kestrel launch FILE.yaml [--arg name=value]...
#include <signal.h>
#include <unistd.h>

#include <filesystem>
#include <iostream>

#include "commands.hpp"
#include "kestrel/cli/launch_checks.hpp"
#include "kestrel/cli/launch_file.hpp"
#include "kestrel/cli/supervisor.hpp"
#include "kestrel/common/config.hpp"
#include "kestrel/common/paths.hpp"
#include "kestrel/runtime/component.hpp"

namespace kestrel::cli {

int launch(const std::string& path, const std::vector<std::string>& args, double stop_timeout_s) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const std::string bin_dir = fs::read_symlink("/proc/self/exe", ec).parent_path().string();
  std::map<std::string, std::string> overrides;
  for (const auto& a : args) {
    auto eq = a.find('=');
    if (eq == std::string::npos || eq == 0) {
      std::cerr << "kestrel launch: --arg " << a << ": expected name=value\n";
      return 2;
    }
    overrides[a.substr(0, eq)] = a.substr(eq + 1);
  }
  LaunchFile file;
  try {
    const std::string config_dir = kestrel::find_config_dir();
    file = load_launch_file(path, overrides, config_dir, bin_dir);
    resolve_binaries(&file, bin_dir);
    check_cross_process_rules(file, config_dir);
  } catch (const ConfigError& e) {
    std::cerr << "kestrel launch: " << e.what() << "\n";
    return 2;
  }
  SupervisorOptions options;
  options.stop_timeout_s = stop_timeout_s;
  options.color = isatty(STDOUT_FILENO) != 0;
  return supervise(file, options);
}

}  // namespace kestrel::cli
