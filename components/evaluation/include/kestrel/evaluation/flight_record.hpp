// What a flight was, judged by the simulator's ground truth (never by what the stack
// believes): the flown path, collisions, clearance, time and speed (closed-loop issue).
// Fed with sim/truth samples in time order. Not thread safe.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

namespace kestrel::evaluation {

struct TruthPoint {
  double t_s = 0.0;  // sim time
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d velocity_mps = Eigen::Vector3d::Zero();
  double clearance_m = 0.0;  // surface distance minus the vehicle radius (negative: overlap)
  uint32_t collisions = 0;   // the simulator's cumulative count
  bool goal_reached = false;
};

struct FlightSummary {
  bool goal_reached = false;
  uint32_t collisions = 0;        // during the flight phase
  double min_clearance_m = 0.0;   // during the flight phase
  double flight_time_s = 0.0;     // goal sent -> goal reached (or the end of the record)
  double path_length_m = 0.0;     // flown during that time
  double mean_speed_mps = 0.0;    // path_length / flight_time
  double max_speed_mps = 0.0;
};

class FlightRecord {
 public:
  void add(const TruthPoint& p);
  // The flight phase starts when the goal is sent, at sim time t_s.
  void start_flight(double t_s);
  // Ends the flight phase (goal reached, timeout or abort) at sim time t_s.
  void end_flight(double t_s);
  bool flying() const { return started_ && !ended_; }
  double flight_start_s() const { return start_s_; }  // sim time the goal was sent (0 before)
  FlightSummary summary() const;
  const std::vector<TruthPoint>& points() const { return points_; }
  // Samples within the flight phase.
  std::vector<TruthPoint> flight_points() const;

 private:
  std::vector<TruthPoint> points_;
  bool started_ = false, ended_ = false;
  double start_s_ = 0.0, end_s_ = 0.0;
};

}  // namespace kestrel::evaluation
