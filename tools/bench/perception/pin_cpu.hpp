// Pinning a perception benchmark to one core (--cpu), so its timings do not move with the
// scheduler between cores; -1 leaves it unpinned. A refusal is reported and the run goes on.
#pragma once

#include <sched.h>

#include <cstdio>

namespace kestrel::perception::bench {

inline void pin_to_cpu(int cpu) {
  if (cpu < 0) return;
  cpu_set_t set;
  CPU_ZERO(&set);
  CPU_SET(cpu, &set);
  if (sched_setaffinity(0, sizeof set, &set) != 0) std::perror("sched_setaffinity");
}

}  // namespace kestrel::perception::bench
