#include "kestrel/planning/static_start.hpp"

#include <algorithm>
#include <cmath>

namespace kestrel::planning {

double occupied_clearance(const mapping::LocalGrid& grid, const Eigen::Vector3d& p, double max_m) {
  Eigen::Vector3i c;
  const double res = grid.resolution();
  const Eigen::Vector3d r = (p - grid.origin()) / res;
  c = Eigen::Vector3i(static_cast<int>(std::floor(r.x())), static_cast<int>(std::floor(r.y())),
                      static_cast<int>(std::floor(r.z())));
  const int n = static_cast<int>(std::ceil(max_m / res)) + 1;
  double best_sq = max_m * max_m;
  for (int dz = -n; dz <= n; ++dz)
    for (int dy = -n; dy <= n; ++dy)
      for (int dx = -n; dx <= n; ++dx) {
        const Eigen::Vector3i v = c + Eigen::Vector3i(dx, dy, dz);
        if (!grid.contains(v) || !grid.occupied(v)) continue;
        best_sq = std::min(best_sq, (grid.center_of(v) - p).squaredNorm());
      }
  return std::sqrt(best_sq);
}

StaticStart::StaticStart(const mapping::LocalGrid* grid, const Eigen::Vector3d& start, double start_time_s)
    : grid_(grid), t0_(start_time_s) {
  Eigen::Vector3i idx;
  if (!grid || !grid->index_of(start, &idx) || !grid->inflated(idx) || grid->occupied(idx)) return;
  leaving_ = true;
  start_clearance_m_ = occupied_clearance(*grid, start, grid->inflation() + grid->resolution());
}

bool StaticStart::allows(const Eigen::Vector3d& p, double t) const {
  if (!leaving_ || t - t0_ > kLeaveWithinS) return false;
  Eigen::Vector3i idx;
  if (!grid_->index_of(p, &idx) || grid_->occupied(idx)) return false;
  // 1e-9: the same distance as the start (sliding along a wall at the start's distance) is allowed.
  return occupied_clearance(*grid_, p, start_clearance_m_ + grid_->resolution()) >= start_clearance_m_ - 1e-9;
}

}  // namespace kestrel::planning
