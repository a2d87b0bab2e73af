// Emergency stop and hold trajectories: what the replan state machine publishes when no safe
// plan exists in time, or when its inputs cannot be trusted. A brake trajectory continues from
// the given state (position, velocity and acceleration exactly, so the command stays continuous)
// and decelerates along the current direction of motion at deceleration_mps2 to rest (the
// acceleration turning from the current one to the brake's over 0.15 s, which a B-spline can
// follow: its acceleration control points stay near max(|a|, deceleration)), ending
// with the last three control points equal (held). A hold trajectory is the state's position,
// held. Both are straight: they are the last resort and are not collision checked.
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
#include "kestrel/planning/trajectory.hpp"
#include "kestrel/planning/trajectory_checker.hpp"

namespace kestrel::planning {

Trajectory brake_trajectory(const BoundaryState& state, double start_time_s, double deceleration_mps2);
Trajectory hold_trajectory(const Eigen::Vector3d& position, double start_time_s);

// Candidates: the straight brake, and for each of 16 horizontal and 2 vertical directions a push
// of push_s / 2, push_s or 2 push_s then a brake (pushes that would end faster than
// max(max_speed_mps, current speed) are skipped). Score: the smallest
// (p - c_j(t))^T Θ_j (p - c_j(t)) over the samples (every 0.02 s for 2.5 s), -inf when a sample
// is in an inflated voxel or outside the flight box.
Trajectory evasive_brake_trajectory(const BoundaryState& state, double start_time_s, double deceleration_mps2,
                                    const mapping::LocalGrid* grid, const PredictedObstacles& obstacles,
                                    const TrajectoryCheckConfig& band, double max_speed_mps, double push_s = 0.5);

}  // namespace kestrel::planning
