#include "kestrel/planning/anchor_builder.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace kestrel::planning {
namespace {

bool blocked(const mapping::LocalGrid& grid, const Eigen::Vector3d& p, bool unknown_is_occupied) {
  Eigen::Vector3i idx;
  if (!grid.index_of(p, &idx)) return false;
  return grid.inflated(idx) || (unknown_is_occupied && grid.unknown(idx));
}

// The point of the polyline on the plane through `origin` with normal `n` nearest to `origin`.
bool plane_hit(const std::vector<Eigen::Vector3d>& path, const Eigen::Vector3d& origin, const Eigen::Vector3d& n,
               Eigen::Vector3d* hit) {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k + 1 < path.size(); ++k) {
    const double da = (path[k] - origin).dot(n);
    const double db = (path[k + 1] - origin).dot(n);
    if ((da > 0.0 && db > 0.0) || (da < 0.0 && db < 0.0)) continue;
    const double s = (da == db) ? 0.0 : da / (da - db);
    const Eigen::Vector3d p = path[k] + s * (path[k + 1] - path[k]);
    const double d = (p - origin).squaredNorm();
    if (d < best) {
      best = d;
      *hit = p;
    }
  }
  return best < std::numeric_limits<double>::infinity();
}

}  // namespace

AnchorBuildResult build_static_anchors(const ControlPoints& q, int fixed_start, int fixed_end,
                                       const mapping::LocalGrid& grid, const AnchorConfig& cfg, GridAstar* astar,
                                       std::vector<Anchor>* anchors) {
  AnchorBuildResult result;
  const int n = static_cast<int>(q.size());
  const int first = std::max(fixed_start - 1, 0);  // last fixed start point
  const int last = std::min(n - fixed_end, n - 1);  // first fixed end point
  const double step = 0.5 * grid.resolution();

  // 1. Colliding stretches (in_id, out_id) on the control polygon.
  std::vector<std::pair<int, int>> stretches;
  bool inside = false;
  int in_id = first;
  for (int i = first; i < last; ++i) {
    const double len = (q[i + 1] - q[i]).norm();
    const int k_max = std::max(1, static_cast<int>(std::ceil(len / step)));
    for (int k = 0; k <= k_max; ++k) {
      const Eigen::Vector3d x = q[i] + (q[i + 1] - q[i]) * (static_cast<double>(k) / k_max);
      const bool occ = blocked(grid, x, cfg.unknown_is_occupied);
      if (occ && !inside) {
        inside = true;
        in_id = i;
      } else if (!occ && inside) {
        inside = false;
        stretches.emplace_back(in_id, k == 0 ? i : i + 1);
      }
    }
  }
  if (inside) stretches.emplace_back(in_id, last);
  result.colliding_stretches = static_cast<int>(stretches.size());

  // 2. A grid path around each and an anchor for every free control point inside it.
  std::vector<Eigen::Vector3d> path;
  for (const auto& [a, b] : stretches) {
    if (!astar->search(grid, q[a], q[b], cfg.search_margin_m, cfg.unknown_is_occupied, cfg.max_expansions, &path) ||
        path.size() < 2) {
      ++result.unresolved;
      continue;
    }
    path.front() = q[a];
    path.back() = q[b];
    for (int j = std::max(a + 1, fixed_start); j <= std::min(b - 1, n - 1 - fixed_end); ++j) {
      int count = 0;
      bool covered = false;
      for (const Anchor& an : *anchors) {
        if (an.index != j) continue;
        ++count;
        if ((q[j] - an.point).dot(an.direction) > 0.0) covered = true;
      }
      if (covered || count >= cfg.max_anchors_per_point) continue;
      Eigen::Vector3d tangent = q[j + 1] - q[j - 1];
      if (tangent.norm() < 1e-9) continue;
      tangent.normalize();
      Eigen::Vector3d hit = Eigen::Vector3d::Zero();
      if (!plane_hit(path, q[j], tangent, &hit)) continue;
      Eigen::Vector3d d = hit - q[j];
      const double reach = d.norm();
      if (reach < 1e-6) continue;
      d /= reach;
      // The surface: the first free point from Q_j toward the path (the path point is free).
      Eigen::Vector3d surface = hit;
      for (double s = 0.0; s <= reach; s += step) {
        const Eigen::Vector3d x = q[j] + s * d;
        if (!blocked(grid, x, cfg.unknown_is_occupied)) {
          surface = x;
          break;
        }
      }
      anchors->push_back({j, surface + cfg.clearance_m * d, -d});
      ++result.added;
    }
  }
  return result;
}

}  // namespace kestrel::planning
