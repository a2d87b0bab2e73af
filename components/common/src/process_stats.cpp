#include "kestrel/common/process_stats.hpp"

#include <time.h>
#include <unistd.h>

#include <fstream>
#include <string>

namespace kestrel {
namespace {

double process_cpu_s() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

double wall_s() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

}  // namespace

ProcessStats::ProcessStats() : last_cpu_s_(process_cpu_s()), last_wall_s_(wall_s()) {}

double ProcessStats::cpu_percent() {
  double cpu = process_cpu_s();
  double wall = wall_s();
  double dt = wall - last_wall_s_;
  double pct = dt > 0.0 ? 100.0 * (cpu - last_cpu_s_) / dt : 0.0;
  last_cpu_s_ = cpu;
  last_wall_s_ = wall;
  return pct;
}

double ProcessStats::rss_mb() {
  std::ifstream statm("/proc/self/statm");
  long size_pages = 0, resident_pages = 0;
  if (!(statm >> size_pages >> resident_pages)) return 0.0;
  return static_cast<double>(resident_pages) * static_cast<double>(sysconf(_SC_PAGESIZE)) / (1024.0 * 1024.0);
}

}  // namespace kestrel
