// CPU and memory of this process, read from /proc (Linux), for health reports.
#pragma once

namespace kestrel {

class ProcessStats {
 public:
  ProcessStats();
  // CPU use since the previous call (or construction), in percent of one core.
  double cpu_percent();
  // Resident set size in MiB.
  static double rss_mb();

 private:
  double last_cpu_s_;
  double last_wall_s_;
};

}  // namespace kestrel
