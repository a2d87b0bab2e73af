// Ground truth about the vehicle in the world: clearance and collision of a sphere against the
// static obstacles, the agents at time t and the floor — what kestrel-sim publishes on
// sim/truth (kestrel_msgs/SimTruth: clearance_m, in_collision) and benchmarks score against.
// Pure functions of the world; thread safe. Metres, seconds, world frame.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "kestrel/sim/world.hpp"

namespace kestrel::sim {

constexpr double kDefaultVehicleRadiusM = 0.2;

// Clearances are surface distance minus the sphere radius: negative means overlap.
struct SphereClearance {
  double static_m = 0.0;  // to the nearest static obstacle (+inf when there are none)
  int static_index = -1;
  double agents_m = 0.0;  // to the nearest agent at t (+inf when there are none)
  int agent_index = -1;
  double floor_m = 0.0;   // p.z - radius (+inf without a floor)
  // The smallest of static_m and agents_m. The floor is reported apart, not counted as a
  // collision: take-off and landing touch it; callers that fly decide.
  double min_m = 0.0;
  bool in_collision = false;  // min_m < 0
};

SphereClearance sphere_clearance(const World& world, const Eigen::Vector3d& p, double t,
                                 double radius_m = kDefaultVehicleRadiusM);

// Signed distance from p to every agent's surface at time t (negative inside), by index.
std::vector<double> agent_distances(const World& world, const Eigen::Vector3d& p, double t);

}  // namespace kestrel::sim
