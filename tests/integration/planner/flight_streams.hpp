// What kestrel-test-planner-flight records from the stack's topics during a flight, and the
// checks it runs on those recordings once the flight is over (continuity, altitude band, stamps,
// the bridge's counters, status progression, truth, perception against truth) with the
// measurements it prints. Plain data in, verdicts out: the DDS side stays in planner_flight_main.cpp.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "kestrel/evaluation/truth_track.hpp"
#include "kestrel/trajectory/trajectory.hpp"
#include "kestrel_msgs/msg/Health.h"
#include "kestrel_msgs/msg/PlannerStatus.h"

namespace kestrel::test {

struct Received {
  trajectory::Trajectory trajectory;
  int64_t reception_ns;
  int64_t header_stamp_ns;
};

using evaluation::TruthSample;

struct ObstacleListSeen {
  int64_t stamp_ns;
  std::vector<Eigen::Vector3d> positions;
  std::vector<Eigen::Vector3d> dynamic_in_view;  // positions of the obstacles reported dynamic and not lost
};

// A copy of everything recorded, taken once the flight is over.
struct FlightStreams {
  std::vector<Received> trajectories;
  std::vector<kestrel_msgs::msg::PlannerStatus> statuses;
  evaluation::TruthTrack truth;
  std::vector<ObstacleListSeen> obstacle_lists;
  std::set<int64_t> obstacle_stamps;
  std::vector<kestrel_msgs::msg::Health> planner_health;
  std::optional<kestrel_msgs::msg::Health> bridge_health;  // the last one
  std::vector<double> goal_e2e_ms;                         // goal published -> first trajectory received here
};

struct StreamLimits {
  bool obstacles = false;  // perception/obstacles was published: trajectories carry its stamps
  double min_altitude_m = 0.5, max_altitude_m = 2.0;
  std::size_t goals = 1;
};

// Receives each check's outcome and its description.
using CheckSink = std::function<bool(bool ok, const std::string& what)>;

// v to three significant digits, for the check messages.
std::string three_digits(double v);

// The moving obstacles the planner was told of were the true ones: the walker was reported
// dynamic (in view) in at least 10 lists, each such report within 0.2 m of a true agent at the
// list's stamp (the nearest sim/truth sample, 30 Hz). A perception whose agents are placed on the
// wrong clock fails here, not by chance later.
void judge_obstacles_against_truth(const FlightStreams& s, const CheckSink& check);

// Every check on the recorded streams, then the measurements (replan times, latencies) logged.
void judge_streams(const FlightStreams& s, const StreamLimits& limits, const CheckSink& check);

}  // namespace kestrel::test
