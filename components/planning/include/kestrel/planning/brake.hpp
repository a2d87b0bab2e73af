// Emergency stop and hold trajectories: what the replan state machine publishes when no safe
// plan exists in time, or when its inputs cannot be trusted. A brake trajectory continues from
// the given state (position, velocity and acceleration exactly, so the command stays continuous)
// and decelerates along the current direction of motion at deceleration_mps2 to rest, ending
// with the last three control points equal (held). A hold trajectory is the state's position,
// held. Both are straight: they are the last resort and are not collision checked.
#pragma once

#include "kestrel/planning/bspline_fit.hpp"
#include "kestrel/planning/trajectory.hpp"

namespace kestrel::planning {

Trajectory brake_trajectory(const BoundaryState& state, double start_time_s, double deceleration_mps2);
Trajectory hold_trajectory(const Eigen::Vector3d& position, double start_time_s);

}  // namespace kestrel::planning
