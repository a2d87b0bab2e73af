// Run-time input checks for the planner: data problems are counted and survived, never a crash
// (COMMON.md). Moving obstacles are repaired conservatively where possible and dropped only when
// they cannot be placed at all.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "kestrel/common/ellipsoid.hpp"

namespace kestrel::planning {

struct ObstacleSanitizeConfig {
  double inflation_m = 0.35;      // what perception adds to every semi-axis (vehicle radius + margin)
  double min_semi_axis_m = 0.2;   // a zero, negative or tiny axis becomes this
  double max_speed_mps = 15.0;    // a faster (or non-finite) velocity is treated as unknown
};

struct ObstacleSanitizeReport {
  int dropped = 0;            // non-finite position or stamp: cannot be placed
  int repaired_axes = 0;      // non-finite or below min_semi_axis_m
  int repaired_rotation = 0;  // non-finite or not a rotation: replaced by the enclosing sphere
  int unknown_velocity = 0;   // non-finite or implausible: taken as standing still
  int total() const { return dropped + repaired_axes + repaired_rotation + unknown_velocity; }
  std::string describe() const;  // empty when nothing was wrong
};

// The usable obstacles. A degenerate ellipsoid is replaced by one that contains it: missing or
// tiny axes take min_semi_axis_m (or the largest valid axis when that is bigger and some axis was
// non-finite), and an unusable rotation turns the ellipsoid into the sphere of its largest axis,
// which contains it whatever its orientation.
std::vector<MovingEllipsoid> sanitize_obstacles(const std::vector<MovingEllipsoid>& in,
                                                const ObstacleSanitizeConfig& config,
                                                ObstacleSanitizeReport* report);

bool all_finite(const Eigen::Vector3d& v);

}  // namespace kestrel::planning
