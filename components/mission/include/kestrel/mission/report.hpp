// The closed-loop flight's report: the figures a person reads after the demo, written as
// report.json (for scripts and the system benchmark) and report.md (for people).
#pragma once

#include <map>
#include <string>

#include "kestrel/common/stats.hpp"
#include "kestrel/mission/flight_record.hpp"
#include "kestrel/mission/perception_score.hpp"

namespace kestrel::mission {

struct MissionReport {
  std::string scenario;
  uint32_t seed = 0;
  std::string outcome;  // "goal reached", "timeout", "collision", "aborted: ..."
  bool success = false;  // goal reached with zero collisions
  FlightSummary flight;
  PerceptionScoreSummary perception;
  // Distributions in ms, by name: planner "replan", "search", "optimize", "check";
  // "perception_frame" (from its health), latencies "depth_to_obstacles", "depth_to_trajectory".
  std::map<std::string, Percentiles> timings_ms;
  uint64_t replans = 0;
  uint64_t planner_failures = 0;
  std::map<std::string, double> cpu_percent;  // mean per component
  std::map<std::string, double> rss_mb;       // max per component
};

std::string to_json(const MissionReport& r);
std::string to_markdown(const MissionReport& r, const std::string& picture_file);
// One line for the console at the end.
std::string one_line(const MissionReport& r);

}  // namespace kestrel::mission
