// The final safety check (paper §V: "a collision checker for both static and dynamic obstacles
// with enough clearance"): samples a trajectory every time_step_s over [from, to] and tests each
// sample against the local grid's inflated voxels (the grid is inflated by the vehicle radius and
// a margin), the flight box (map bounds, altitude band), and every predicted moving ellipsoid at the sample's own time
// (the PredictedObstacles carry the checker's extra clearance and the prediction horizon). A
// trajectory that starts inside a moving ellipsoid may leave it (PredictedObstacles::blocks).
// It also reports the largest speed and acceleration on the samples.
//
// Parts of the trajectory outside the local grid count as free (the grid cannot say); the
// planner keeps its plans inside the grid. Stateless and thread safe.
#pragma once

#include <Eigen/Core>
#include <string>

#include "kestrel/mapping/local_grid.hpp"
#include "kestrel/planning/predicted_obstacles.hpp"
#include "kestrel/planning/trajectory_types.hpp"

namespace kestrel::planning {

struct TrajectoryCheckConfig {
  double time_step_s = 0.02;
  double min_altitude_m = 0.5;  // the flight box: z in [min, max] and x, y in [box_min_xy, box_max_xy]
  double max_altitude_m = 2.0;
  Eigen::Vector2d box_min_xy = Eigen::Vector2d::Constant(-1e300);
  Eigen::Vector2d box_max_xy = Eigen::Vector2d::Constant(1e300);
  bool inside_box(const Eigen::Vector3d& p) const {
    return p.z() >= min_altitude_m && p.z() <= max_altitude_m && p.x() >= box_min_xy.x() && p.x() <= box_max_xy.x() &&
           p.y() >= box_min_xy.y() && p.y() <= box_max_xy.y();
  }
  bool unknown_is_occupied = false;
  bool check_dynamic = true;
  void validate() const;
};

struct CheckResult {
  enum class Hit { kNone, kStatic, kDynamic, kOutOfBox };
  Hit hit = Hit::kNone;
  double time_s = 0.0;  // absolute time of the first hit
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  int obstacle = -1;  // index into the PredictedObstacles for a dynamic hit
  double max_speed_mps = 0.0;
  double max_acceleration_mps2 = 0.0;
  bool collision_free() const { return hit == Hit::kNone; }
  std::string describe() const;
};

// [from_s, to_s] is clipped to start at the trajectory's start; beyond its end the held end point
// is checked (and contributes zero speed). Stops at the first hit when stop_at_first_hit (then the
// maxima cover the samples before it).
CheckResult check_trajectory(const UniformBspline& trajectory, double from_s, double to_s,
                             const mapping::LocalGrid* grid, const PredictedObstacles* obstacles,
                             const TrajectoryCheckConfig& config, bool stop_at_first_hit = true);

}  // namespace kestrel::planning
