#include "kestrel/planning/trajectory_checker.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "kestrel/planning/static_start.hpp"

namespace kestrel::planning {

void TrajectoryCheckConfig::validate() const {
  if (!(time_step_s > 0.0 && time_step_s <= 0.5))
    throw std::invalid_argument("TrajectoryCheckConfig.time_step_s: must be in (0, 0.5] s");
  if (!(min_altitude_m < max_altitude_m))
    throw std::invalid_argument("TrajectoryCheckConfig.min_altitude_m: must be below max_altitude_m");
  if (!(box_min_xy.array() < box_max_xy.array()).all())
    throw std::invalid_argument("TrajectoryCheckConfig.box_min_xy: must be below box_max_xy");
}

std::string CheckResult::describe() const {
  char buf[160];
  switch (hit) {
    case Hit::kNone: return "collision free";
    case Hit::kStatic:
      std::snprintf(buf, sizeof buf, "static obstacle at t=%.3f s (%.2f, %.2f, %.2f)", time_s, position.x(),
                    position.y(), position.z());
      return buf;
    case Hit::kDynamic:
      std::snprintf(buf, sizeof buf, "moving obstacle %d at t=%.3f s (%.2f, %.2f, %.2f)", obstacle, time_s,
                    position.x(), position.y(), position.z());
      return buf;
    case Hit::kOutOfBox:
      std::snprintf(buf, sizeof buf, "flight box (map bounds, altitude band) left at t=%.3f s (%.2f, %.2f, %.2f)",
                    time_s, position.x(), position.y(), position.z());
      return buf;
  }
  return "?";
}

CheckResult check_trajectory(const UniformBspline& traj, double from_s, double to_s,
                             const mapping::LocalGrid* grid, const PredictedObstacles* obstacles,
                             const TrajectoryCheckConfig& cfg, bool stop_at_first_hit) {
  CheckResult out;
  // Before the start nothing is commanded by this trajectory; after its end it holds its last
  // point (clamped semantics), and that hold is checked like any other motion.
  from_s = std::max(from_s, traj.start_time());
  if (to_s < from_s) return out;
  const int steps = std::max(1, static_cast<int>(std::ceil((to_s - from_s) / cfg.time_step_s)));
  Eigen::Vector3d prev = traj.position(from_s);
  // Moving obstacles the trajectory starts inside: it may leave them (predicted_obstacles.hpp).
  PredictedObstacles::StartInside started_inside =
      cfg.check_dynamic && obstacles ? obstacles->start_inside(prev, from_s) : PredictedObstacles::StartInside{};
  // The map's inflation it starts inside: likewise (static_start.hpp).
  StaticStart leaving(grid, prev, from_s);
  for (int k = 0; k <= steps; ++k) {
    const double t = from_s + (to_s - from_s) * k / steps;
    const Eigen::Vector3d p = traj.position(t);
    const Eigen::Vector3d chord_start = prev;
    prev = p;
    if (t <= traj.end_time()) {
      out.max_speed_mps = std::max(out.max_speed_mps, traj.velocity(t).norm());
      out.max_acceleration_mps2 = std::max(out.max_acceleration_mps2, traj.acceleration(t).norm());
    }
    if (!out.collision_free()) continue;
    CheckResult::Hit hit = CheckResult::Hit::kNone;
    int which = -1;
    if (!cfg.inside_box(p)) {
      hit = CheckResult::Hit::kOutOfBox;
    } else if (grid) {
      Eigen::Vector3i idx;
      // The sample's voxel, and every voxel of the chord from the previous sample (exact
      // traversal), so that nothing slips between samples; while leaving the inflation it
      // started in, the sample's voxel by the leaving rule and no chord (samples are close).
      const bool in_grid = grid->index_of(p, &idx);
      const bool unknown_blocks = in_grid && cfg.unknown_is_occupied && grid->unknown(idx);
      const bool inflated = in_grid && grid->inflated(idx);
      const bool was_leaving = leaving.leaving();
      if (!inflated) leaving.left();
      if (unknown_blocks || (inflated && !leaving.allows(p, t)) ||
          (k > 0 && !was_leaving && !grid->segment_free(chord_start, p, cfg.unknown_is_occupied)))
        hit = CheckResult::Hit::kStatic;
    }
    if (hit == CheckResult::Hit::kNone && cfg.check_dynamic && obstacles &&
        obstacles->blocks(p, t, started_inside, nullptr, &which))
      hit = CheckResult::Hit::kDynamic;
    if (!started_inside.index.empty()) obstacles->leave_if_outside(p, t, &started_inside);
    if (hit != CheckResult::Hit::kNone) {
      out.hit = hit;
      out.time_s = t;
      out.position = p;
      out.obstacle = which;
      if (stop_at_first_hit) return out;
    }
  }
  return out;
}

}  // namespace kestrel::planning
