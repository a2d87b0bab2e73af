// The flight area: the box the vehicle may fly in (a room's walls, a geofence) and the vehicle's
// own limits. kestrel-planner --flight-area FILE|NAME reads it and applies it over
// config/planner.yaml, so one file describes a site for every process that needs it. A
// simulator scenario (config/scenarios/NAME.yaml) is such a file: the demo launches the planner
// with the scenario it flies, and the planner then knows where walkers turn at the walls and
// that corridor_person is flown at 1.5 m/s, as the sim's autopilot is.
//
// Keys read (every other key of the file is left alone, it belongs to another reader):
//   bounds: {min: [x, y, z], max: [x, y, z]}            world frame, m
//   vehicle: {v_max_mps: V, a_max_mps2: A}               the vehicle's limits
#pragma once

#include <Eigen/Core>
#include <string>

#include "kestrel/common/config.hpp"

namespace kestrel::planning {

struct FlightArea {
  Eigen::Vector3d bounds_min_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d bounds_max_m = Eigen::Vector3d::Zero();
  double max_velocity_mps = 0.0;
  double max_acceleration_mps2 = 0.0;
};

// A flight area is looked up as kestrel-sim looks up its scenario (kestrel::scenario_path,
// common/paths.hpp), so the planner of a launch takes it from the file the simulator flies.

// Throws kestrel::ConfigError naming the file and the key when one is missing, ill-typed,
// non-finite, or the box is empty on some axis, or a limit is not positive.
FlightArea load_flight_area(const std::string& path);

// Sets map.bounds_min_m / map.bounds_max_m of a planner configuration (config/planner.yaml's
// tree) to the area's box, and lowers limits.max_velocity_mps / max_acceleration_mps2 to the
// vehicle's when those are lower: a flight area can only make the planner more cautious.
void apply_flight_area(const FlightArea& area, Config* planner_config);

}  // namespace kestrel::planning
