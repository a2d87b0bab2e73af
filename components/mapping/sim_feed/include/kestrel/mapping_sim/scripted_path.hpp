// A scripted vehicle path through a simulated world, for judging the map without a planner:
// the shortest 8-connected grid path from the scenario's start to its goal at height_m keeping
// clearance_m from every static obstacle and the bounds, shortened by line of sight, corners
// rounded (Chaikin, kept only where the clearance still holds), flown at speed_mps. The body
// stays level and faces the point lookahead_m further along the path (forward-looking camera).
// World frame, metres, seconds. Immutable after construction; thread safe.
#pragma once

#include <vector>

#include <Eigen/Geometry>

#include "kestrel/sim/world.hpp"

namespace kestrel::mapping_sim {

struct PathOptions {
  double speed_mps = 2.0;
  double height_m = 1.2;
  double clearance_m = 0.7;
  double grid_m = 0.1;
  double lookahead_m = 1.0;
};

class ScriptedPath {
 public:
  // Throws std::runtime_error when no path exists.
  ScriptedPath(const sim::World& world, const PathOptions& options);

  double length_m() const { return arc_.back(); }
  double duration_s() const { return length_m() / options_.speed_mps; }
  // T_world_body at t, clamped to [0, duration_s()].
  Eigen::Isometry3d pose(double t_s) const;
  Eigen::Vector3d position(double t_s) const { return pose(t_s).translation(); }
  // The smallest static clearance along the path (sampled every grid_m / 2), m.
  double min_clearance_m() const { return min_clearance_m_; }

 private:
  Eigen::Vector2d at_arc(double s) const;
  PathOptions options_;
  std::vector<Eigen::Vector2d> points_;
  std::vector<double> arc_;
  double min_clearance_m_ = 0.0;
};

}  // namespace kestrel::mapping_sim
