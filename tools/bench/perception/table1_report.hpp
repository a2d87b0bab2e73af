// Table I's results as table1.json (bench_perception_table1): what was flown, the scores of
// Kestrel's perception and of the baseline on the same frames, per seed, the paper's figures
// and the targets.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "kestrel/common/stats.hpp"
#include "kestrel/evaluation/mot_eval.hpp"

namespace kestrel::perception::bench {

struct Table1Setup {
  std::string scenario;
  std::string config;  // the perception parameter file
  std::uint64_t agents = 0, frames = 0;
  double flight_length_m = 0.0, flight_time_s = 0.0, speed_mps = 0.0, gate_m = 0.0;
  int visible_min_points = 0;
  double visible_min_fraction = 0.0, grace_s = 0.0;
};

struct Table1Seed {
  std::uint32_t seed = 0;
  double flight_length_m = 0.0;
  evaluation::MotSummary ours, baseline;
};

struct Table1Results {
  Table1Setup setup;
  evaluation::MotSummary ours, baseline;
  evaluation::MotSummary ours_with_lost_tracks;            // the coasting obstacles counted as hypotheses too
  evaluation::MotSummary ours_with_paper_vote_thresholds;  // l_abs 100, l_rel 0.8
  std::vector<Table1Seed> per_seed;
  Percentiles total_wall_ms, total_cpu_ms;  // perception per frame, in this run
  std::map<std::string, std::uint64_t> counters;  // perception's health counters, summed over the seeds
};

// The text of table1.json; figures to 6 significant digits.
std::string to_json(const Table1Results& r);

}  // namespace kestrel::perception::bench
