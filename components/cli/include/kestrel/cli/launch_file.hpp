// A launch file (config/launch/*.yaml): the processes `kestrel launch` starts together.
//
//   description: one line
//   args: {scenario: crossing}        # defaults of ${name} substitutions (--arg name=value overrides)
//   env: {KESTREL_DDS_PROFILE: shm}   # for every process (optional)
//   processes:
//     - name: sim
//       command: [kestrel-sim, --set, "scenario=${scenario}"]
//       required: true     # dies -> everything stops, launch exits non-zero
//       exit_with: false   # exits -> everything stops, launch exits with its code (tests, demo)
//       delay_s: 0.0       # wait this long before starting it
//       env: {}            # (optional) added to this process's environment
//       enabled: "true"    # "false" (after substitution, e.g. "${record}"): not started at all
//       ready_when: "text" # the processes after it start once it printed a line containing this
//       ready_timeout_s: 30  # ... within this many seconds, or the launch stops (exit 1)
//       stop_last: false   # when stopping, this one gets SIGINT only once every other has ended
//                          # (a recorder that must keep the others' last messages)
//
// Built-in substitutions: ${config_dir}, ${bin_dir}. Anything else in ${...} must be an arg.
#pragma once

#include <map>
#include <string>
#include <vector>

namespace kestrel::cli {

struct ProcessSpec {
  std::string name;
  std::vector<std::string> command;  // command[0] resolved to a path by resolve_binaries()
  bool required = true;
  bool exit_with = false;
  double delay_s = 0.0;
  std::map<std::string, std::string> env;
  std::string ready_when;
  double ready_timeout_s = 30.0;
  bool stop_last = false;
};

struct LaunchFile {
  std::string path;
  std::string description;
  std::vector<ProcessSpec> processes;
};

// Parses and substitutes; throws kestrel::ConfigError (one line naming the file and key).
LaunchFile load_launch_file(const std::string& path, const std::map<std::string, std::string>& arg_overrides,
                            const std::string& config_dir, const std::string& bin_dir);

// Replaces each command[0] without a '/' by the first executable found in bin_dir, then PATH.
// Throws kestrel::ConfigError naming the process and the binary when one is missing.
void resolve_binaries(LaunchFile* file, const std::string& bin_dir);

}  // namespace kestrel::cli
