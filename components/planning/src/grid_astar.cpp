#include "kestrel/planning/grid_astar.hpp"

#include <algorithm>
#include <cmath>
#include <queue>

namespace kestrel::planning {

// One function (84 lines): a textbook A* (window, open list, expansion over 26 neighbours,
// path back-tracking) whose loop shares the window's flat index arrays; it reads as the
// algorithm does.
bool GridAstar::search(const mapping::LocalGrid& grid, const Eigen::Vector3d& from, const Eigen::Vector3d& to,
                       double margin_m, bool unknown_is_occupied, int max_expansions,
                       std::vector<Eigen::Vector3d>* path) {
  path->clear();
  Eigen::Vector3i a, b;
  if (!grid.index_of(from, &a) || !grid.index_of(to, &b)) return false;
  const int margin = static_cast<int>(std::ceil(margin_m / grid.resolution()));
  Eigen::Vector3i lo, hi, dim;
  for (int k = 0; k < 3; ++k) {
    lo[k] = std::max(0, std::min(a[k], b[k]) - margin);
    hi[k] = std::min(grid.size()[k] - 1, std::max(a[k], b[k]) + margin);
    dim[k] = hi[k] - lo[k] + 1;
  }
  const std::size_t n = static_cast<std::size_t>(dim.x()) * dim.y() * dim.z();
  if (g_.size() < n) {
    g_.resize(n);
    parent_.resize(n);
    stamp_.assign(n, 0);
    closed_.resize(n);
  }
  if (++generation_ == 0) {
    std::fill(stamp_.begin(), stamp_.end(), 0u);
    generation_ = 1;
  }
  auto local = [&](const Eigen::Vector3i& v) {
    const Eigen::Vector3i l = v - lo;
    return static_cast<int>(l.x() + dim.x() * (l.y() + dim.y() * l.z()));
  };
  auto voxel = [&](int id) -> Eigen::Vector3i {
    const int x = id % dim.x();
    const int y = (id / dim.x()) % dim.y();
    const int z = id / (dim.x() * dim.y());
    return Eigen::Vector3i(x, y, z) + lo;
  };
  auto blocked = [&](const Eigen::Vector3i& v) {
    return grid.inflated(v) || (unknown_is_occupied && grid.unknown(v));
  };
  auto h = [&](const Eigen::Vector3i& v) { return static_cast<float>((v - b).cast<double>().norm()); };

  using Entry = std::pair<float, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> open;
  const int start = local(a), goal = local(b);
  g_[start] = 0.0f;
  parent_[start] = -1;
  stamp_[start] = generation_;
  closed_[start] = 0;
  open.push({h(a), start});
  int expansions = 0;
  while (!open.empty()) {
    const auto [f, id] = open.top();
    open.pop();
    if (closed_[id]) continue;
    closed_[id] = 1;
    if (id == goal) {
      for (int i = goal; i >= 0; i = parent_[i]) path->push_back(grid.center_of(voxel(i)));
      std::reverse(path->begin(), path->end());
      return true;
    }
    if (++expansions > max_expansions) return false;
    const Eigen::Vector3i v = voxel(id);
    for (int dz = -1; dz <= 1; ++dz)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          if (dx == 0 && dy == 0 && dz == 0) continue;
          const Eigen::Vector3i w = v + Eigen::Vector3i(dx, dy, dz);
          if (w.x() < lo.x() || w.y() < lo.y() || w.z() < lo.z() || w.x() > hi.x() || w.y() > hi.y() ||
              w.z() > hi.z())
            continue;
          const int wid = local(w);
          if (wid != goal && blocked(w)) continue;
          const float step = static_cast<float>(std::sqrt(dx * dx + dy * dy + dz * dz));
          const float g = g_[id] + step;
          if (stamp_[wid] == generation_) {
            if (closed_[wid] || g >= g_[wid]) continue;
          } else {
            stamp_[wid] = generation_;
            closed_[wid] = 0;
          }
          g_[wid] = g;
          parent_[wid] = id;
          open.push({g + h(w), wid});
        }
  }
  return false;
}

}  // namespace kestrel::planning
