// The planner writes kestrel_trajectory's types (the B-spline and the Trajectory the bridge flies):
// these declarations let planning code name them as its own vocabulary.
#pragma once

#include "kestrel/trajectory/trajectory.hpp"
#include "kestrel/trajectory/uniform_bspline.hpp"

namespace kestrel::planning {

using trajectory::ScalarBspline;
using trajectory::Trajectory;
using trajectory::UniformBspline;

}  // namespace kestrel::planning
