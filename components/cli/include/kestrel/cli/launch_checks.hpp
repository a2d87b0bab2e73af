// Rules between the processes of one launch that neither process can check alone: the planner
// must not write trajectories the flight-controller bridge refuses. `kestrel launch` reads both
// processes' parameter files as they will (their --config, or <config dir>/<name>.yaml, with their
// --set overrides) and refuses to start when a rule is broken, naming both files and keys.
//
//   planner emergency.max_control_acceleration_mps2  <  fc_bridge trajectory.max_acceleration_mps2
//     (a brake's acceleration control points; the bridge refuses anything above its limit)
//   planner limits.max_acceleration_mps2 x optimization.feasibility_tolerance  <=  fc_bridge trajectory.max_acceleration_mps2
//   planner limits.max_velocity_mps x optimization.feasibility_tolerance  <=  fc_bridge trajectory.max_velocity_mps
//     (the optimiser lets a curve exceed its limits by the tolerance)
//
// A launch without both processes has nothing to check.
#pragma once

#include <string>

#include "kestrel/cli/launch_file.hpp"

namespace kestrel::cli {

// Throws kestrel::ConfigError with one line per broken rule; config_dir is where a process
// without --config reads <name>.yaml (its env's KESTREL_CONFIG_DIR wins).
void check_cross_process_rules(const LaunchFile& file, const std::string& config_dir);

}  // namespace kestrel::cli
