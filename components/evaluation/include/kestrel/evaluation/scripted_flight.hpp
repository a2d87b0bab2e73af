// A scripted vehicle flight through a simulated world, for judging perception and the map
// without a planner: the shortest grid path from the scenario's start to its goal (and back)
// keeping clearance_m from every static obstacle and the bounds, shortcut by line of sight and
// rounded (Chaikin, each cut kept only where it stays clear) into a smooth curve, flown at
// speed_mps with cosine speed ramps at the start and end of each leg, facing the path lookahead_m
// ahead, plus an optional sway so the field of view keeps changing. The body stays level; height
// varies around height_m by height_wave_m. Perception's Table I flies the defaults; the map's
// tests fly MapFlightOptions() (constant speed, no sway, start and goal exactly, one leg).
// World frame, metres, seconds. Immutable after construction; thread safe.
#pragma once

#include <vector>

#include <Eigen/Geometry>

#include "kestrel/sim/world.hpp"

namespace kestrel::evaluation {

struct FlightOptions {
  double speed_mps = 1.5;
  double height_m = 1.2;
  double height_wave_m = 0.1;   // amplitude of a slow height change
  double clearance_m = 0.8;     // from static obstacles, at flight height (lowered in 0.1 m steps to
                                // min_clearance_m when no path keeps it)
  double min_clearance_m = 0.3;
  double grid_m = 0.2;          // of the path search
  double yaw_sway_rad = 0.25;   // amplitude of the heading sway
  double yaw_sway_hz = 0.15;
  double ramp_s = 1.0;          // speed ramps at the start and end of each leg
  bool return_leg = true;
  double turn_s = 3.0;          // turning on the spot at the goal before the return leg
  double lookahead_m = 1.0;     // the heading faces the path this far ahead
  // The path starts exactly at the scenario's start and ends at its goal (else at the free grid
  // cells nearest to them).
  bool exact_endpoints = false;
};

// The map's scripted path: 2 m/s at constant speed, 1.2 m high, 0.7 m from static obstacles on a
// 0.1 m grid, no sway or height change, from the start exactly to the goal exactly, one leg.
FlightOptions map_flight_options();

class ScriptedFlight {
 public:
  // Throws std::runtime_error when no path exists.
  ScriptedFlight(const sim::World& world, const FlightOptions& options);

  double clearance_m() const { return clearance_m_; }  // the clearance the path keeps

  double duration_s() const { return duration_s_; }
  double length_m() const { return total_length_m_; }
  // T_world_body at t (clamped to [0, duration]).
  Eigen::Isometry3d pose(double t) const;
  Eigen::Vector3d position(double t) const { return pose(t).translation(); }
  // The smallest distance from the path at height_m to a static obstacle or the xy bounds
  // (sampled every 5 cm), m.
  double min_clearance_m() const { return min_clearance_m_; }

 private:
  Eigen::Vector2d point_at_arc(double s) const;
  double heading_at_arc(double s, double leg_start, double leg_end) const;

  void plan(const sim::World& world, double clearance_m);
  void time_legs(const std::vector<Eigen::Vector2d>& leg);
  void measure_min_clearance(const sim::World& world);

  FlightOptions options_;
  double clearance_m_ = 0.0;
  std::vector<Eigen::Vector2d> path_;  // dense polyline, start .. goal (.. start)
  std::vector<double> arc_;            // cumulative length
  std::vector<double> leg_end_arc_;    // arc length where each leg ends
  double total_length_m_ = 0.0;
  double duration_s_ = 0.0;
  double min_clearance_m_ = 0.0;
  std::vector<double> leg_start_time_;
};

}  // namespace kestrel::evaluation
