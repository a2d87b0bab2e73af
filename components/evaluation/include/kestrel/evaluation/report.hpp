// The closed-loop flight's report: the figures a person reads after the demo, written as
// report.json (for scripts and the system benchmark) and report.md (for people).
#pragma once

#include <Eigen/Core>
#include <map>
#include <optional>
#include <string>

#include "kestrel/common/stats.hpp"
#include "kestrel/evaluation/flight_record.hpp"
#include "kestrel/evaluation/perception_score.hpp"

namespace kestrel::evaluation {

// What was going on at the flight's first collision (sim/truth's count rising during the flight),
// so a failed flight says why without its log: where and how fast the vehicle was, what it hit
// (the simulator's world, as the simulator judges it), and what the planner was doing.
struct CollisionContext {
  double t_s = 0.0;  // since the goal was sent
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();
  double speed_mps = 0.0;
  std::string with;                  // "agent 12", "static obstacle 3"
  std::string planner_state;         // planner/status state at that moment ("-": none seen)
  std::string planner_last_failure;  // its last_failure
  double since_emergency_stop_s = -1.0;  // since the planner last entered EMERGENCY_STOP (-1: it never did)
};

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
  std::optional<CollisionContext> first_collision;
  // The flight's recording beside the report ("flight.mcap", every topic; `kestrel record` in
  // config/launch/sim_flight.yaml writes it), "" when there is none.
  std::string recording;
};

std::string to_json(const MissionReport& r);
std::string to_markdown(const MissionReport& r, const std::string& picture_file);
// One line for the console at the end.
std::string one_line(const MissionReport& r);
// The first collision in one sentence (report.md, the console, the system benchmark's table).
std::string describe(const CollisionContext& c);

}  // namespace kestrel::evaluation
