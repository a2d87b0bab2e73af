// Runs the processes of a launch file: prefixes each one's output with its name, stops all
// on SIGINT/SIGTERM, and stops all with a non-zero exit when a required process dies.
//
// Each child runs in its own process group and gets SIGTERM if the supervisor itself dies
// (PR_SET_PDEATHSIG), so no process outlives a launch. Stopping sends SIGINT to every group,
// waits stop_timeout_s, then SIGKILLs what is left.
#pragma once

#include <functional>
#include <string>

#include "kestrel/cli/launch_file.hpp"

namespace kestrel::cli {

struct SupervisorOptions {
  double stop_timeout_s = 10.0;
  bool color = false;  // colour the [name] prefixes
  // Called with every line a child prints (after prefixing it is also written to our stdout/stderr).
  std::function<void(const std::string& process, const std::string& line)> on_line;
};

// Returns the launch's exit code: the exit_with process's code; 0 if every process ended
// cleanly; 1 when a required process died (its name, pid and status are printed); 130 on SIGINT
// and 143 on SIGTERM. SIGINT/SIGTERM must be blocked in the calling thread (run_launch does it).
int supervise(const LaunchFile& file, const SupervisorOptions& options);

}  // namespace kestrel::cli
