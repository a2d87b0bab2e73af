// The system benchmark's arithmetic (closed-loop issue, item 3): per scenario and variant, the
// figures of many flights' report.json files (components/mission) folded into one row.
// No processes, no DDS: the runner (bench_system_main.cpp) flies, this adds up.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "kestrel/common/stats.hpp"

namespace kestrel::bench {

// What one flight's report.json says (the keys the table needs).
struct FlightResult {
  std::string scenario, variant;
  uint32_t seed = 0;
  bool report_found = false;  // false: the flight produced no report (crashed, timed out)
  bool success = false;       // goal reached, zero collisions
  bool goal_reached = false;
  uint32_t collisions = 0;
  double min_clearance_m = 0.0;
  double time_s = 0.0, mean_speed_mps = 0.0;
  std::string outcome;
  std::string first_collision;  // report.json first_collision.description ("" when none)
  Percentiles depth_to_obstacles_ms, depth_to_trajectory_ms, replan_ms;
  std::map<std::string, double> cpu_percent, rss_mb;
};

// Reads <dir>/report.json; report_found = false (and outcome says why: "no report (path)", or
// "unreadable report (path: the byte offset or the key)") when absent or unreadable.
FlightResult read_flight(const std::string& report_json_path, const std::string& scenario, const std::string& variant,
                         uint32_t seed);

struct TableRow {
  std::string scenario, variant;
  int flights = 0, successes = 0, no_report = 0;
  double success_rate = 0.0;
  uint32_t collisions = 0;               // summed over flights
  int flights_with_collision = 0;
  double min_clearance_m = 0.0;          // smallest over flights with a report
  double median_min_clearance_m = 0.0;   // median of the flights' minimum clearances
  double mean_speed_mps = 0.0;           // mean over successful flights
  double time_to_goal_s = 0.0;           // mean over successful flights
  // Latency, depth stamp to arrival: the median of the flights' p50s and the worst flight's p99.
  double depth_to_obstacles_p50_ms = 0.0, depth_to_obstacles_p99_ms = 0.0;
  double depth_to_trajectory_p50_ms = 0.0, depth_to_trajectory_p99_ms = 0.0;
  double replan_p50_ms = 0.0, replan_p99_ms = 0.0;
  std::map<std::string, double> cpu_percent;  // mean over flights, per component
  std::map<std::string, double> rss_mb;       // max over flights, per component
};

// One row per (scenario, variant), in first-seen order.
std::vector<TableRow> fold(const std::vector<FlightResult>& flights);

// What the run was, written first in system.json.
struct RunInfo {
  int seeds = 0, first_seed = 0;
  double hours = 0.0;
  std::string load_before, load_after;  // /proc/loadavg's three figures
};

std::string to_json(const std::vector<TableRow>& rows, const std::vector<FlightResult>& flights, const RunInfo& run);
// The table, then every failed flight (seed, outcome, collisions, clearance, the first collision).
std::string to_markdown(const std::vector<TableRow>& rows, const std::vector<FlightResult>& flights,
                        const std::string& preamble);

}  // namespace kestrel::bench
