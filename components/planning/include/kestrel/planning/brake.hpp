// Emergency stop and hold trajectories: what the replan state machine publishes when no safe
// plan exists in time, or when its inputs cannot be trusted. A brake trajectory continues from
// the given state (position, velocity and acceleration exactly, so the command stays continuous)
// and decelerates along the current direction of motion at deceleration_mps2 to rest, ending
// with the last three control points equal (held). A hold trajectory is the state's position,
// held. Both are straight: they are the last resort and are not collision checked.
//
// A B-spline that starts with the current acceleration cannot follow a step to the brake's: its
// least-squares fit overshoots (acceleration control points of 8 m/s^2 from a 3 m/s^2 start and
// a 4 m/s^2 brake), and kestrel-fc-bridge refuses trajectories whose control points exceed its
// limit (6 m/s^2). So the reference's acceleration turns from the current one to the brake's
// (and from a push to its brake) over the shortest ramp of 0, 0.05, 0.1, 0.15, 0.25, 0.4 s whose
// fit keeps every acceleration control point within max_control_acceleration_mps2.
//
// The evasive brake picks, among stopping manoeuvres that first push with the full deceleration
// in one of several directions for a while and then brake to rest, the one that stays farthest
// (in the ellipsoids' own metric, at each sample's time) from the predicted moving obstacles
// while keeping out of the map's inflated voxels and the flight box: a walker keeps walking,
// so stopping straight ahead can be the worst choice.
#pragma once

#include "kestrel/mapping/local_grid.hpp"
#include "kestrel/planning/bspline_fit.hpp"
#include "kestrel/planning/predicted_obstacles.hpp"
#include "kestrel/planning/trajectory_checker.hpp"
#include "kestrel/planning/trajectory_types.hpp"

namespace kestrel::planning {

// The planner's braking limits: every brake, hold and turn in place it publishes, and the
// stopping time its replan rules assume (ReplanConfig::brake; emergency.* in planner.yaml).
struct BrakeLimits {
  double deceleration_mps2 = 4.0;  // of the constant-deceleration reference
  // The B-spline's acceleration control points stay within this, below kestrel-fc-bridge's
  // trajectory.max_acceleration_mps2 (6), which refuses anything above.
  double max_control_acceleration_mps2 = 5.5;
};

// What the evasive brake chooses among: its limits, where it may not go (the map's inflated
// voxels, the flight box of `band`), whom it keeps away from, and how fast a push may make it.
struct BrakeOptions {
  BrakeLimits limits;
  const mapping::LocalGrid* grid = nullptr;          // none: no static obstacles
  const PredictedObstacles* obstacles = nullptr;     // none: the straight brake
  TrajectoryCheckConfig band;                        // its inside_box() is the flight box
  double max_speed_mps = 0.0;                        // a push ends no faster than this or the current speed
  double push_s = 0.5;                               // pushes of push_s / 2, push_s and 2 push_s
};

Trajectory brake_trajectory(const BoundaryState& state, double start_time_s, const BrakeLimits& limits);
Trajectory hold_trajectory(const Eigen::Vector3d& position, double start_time_s);

// Candidates: the straight brake, and for each of 16 horizontal and 2 vertical directions a push
// of push_s / 2, push_s or 2 push_s at the brake deceleration, then a brake (pushes that would
// end faster than max(max_speed_mps, current speed) are skipped). Score: the smallest
// (p - c_j(t))^T Θ_j (p - c_j(t)) over the samples (every 0.02 s for 2.5 s), -inf when a sample
// is in an inflated voxel or outside the flight box.
Trajectory evasive_brake_trajectory(const BoundaryState& state, double start_time_s, const BrakeOptions& options);

// The largest acceleration control point (Q_i - 2 Q_{i+1} + Q_{i+2}) / dt^2, m/s^2.
double max_control_acceleration(const Trajectory& t);

}  // namespace kestrel::planning
