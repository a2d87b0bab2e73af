#include "kestrel/mapping_sim/scripted_path.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>
#include <stdexcept>

namespace kestrel::mapping_sim {
namespace {

struct Clearance {
  const sim::World& world;
  double height;
  // Distance to the nearest static obstacle or xy bound at (p, height).
  double operator()(const Eigen::Vector2d& p) const {
    const sim::Aabb& b = world.bounds();
    const double to_bounds =
        std::min({p.x() - b.min.x(), b.max.x() - p.x(), p.y() - b.min.y(), b.max.y() - p.y()});
    return std::min(to_bounds, world.static_signed_distance(Eigen::Vector3d(p.x(), p.y(), height)));
  }
  double along(const Eigen::Vector2d& a, const Eigen::Vector2d& b, double step) const {
    const int n = std::max(1, static_cast<int>(std::ceil((b - a).norm() / step)));
    double m = std::numeric_limits<double>::infinity();
    for (int i = 0; i <= n; ++i) m = std::min(m, (*this)(a + (b - a) * (static_cast<double>(i) / n)));
    return m;
  }
};

}  // namespace

ScriptedPath::ScriptedPath(const sim::World& world, const PathOptions& options) : options_(options) {
  if (!(options.speed_mps > 0.0 && options.grid_m > 0.0 && options.clearance_m >= 0.0 && options.lookahead_m > 0.0)) {
    throw std::invalid_argument("ScriptedPath: speed, grid and lookahead must be > 0, clearance >= 0");
  }
  const Clearance clear{world, options.height_m};
  const sim::Aabb& b = world.bounds();
  const double g = options.grid_m;
  const int nx = static_cast<int>(std::floor((b.max.x() - b.min.x()) / g));
  const int ny = static_cast<int>(std::floor((b.max.y() - b.min.y()) / g));
  const auto centre = [&](int ix, int iy) {
    return Eigen::Vector2d(b.min.x() + (ix + 0.5) * g, b.min.y() + (iy + 0.5) * g);
  };
  const auto cell_of = [&](const Eigen::Vector3d& p) {
    return std::make_pair(std::clamp(static_cast<int>((p.x() - b.min.x()) / g), 0, nx - 1),
                          std::clamp(static_cast<int>((p.y() - b.min.y()) / g), 0, ny - 1));
  };
  std::vector<char> free(static_cast<std::size_t>(nx) * ny);
  for (int iy = 0; iy < ny; ++iy)
    for (int ix = 0; ix < nx; ++ix) free[ix + static_cast<std::size_t>(nx) * iy] = clear(centre(ix, iy)) >= options.clearance_m;
  const auto [sx, sy] = cell_of(world.start());
  const auto [gx, gy] = cell_of(world.goal());
  const std::size_t start = sx + static_cast<std::size_t>(nx) * sy, goal = gx + static_cast<std::size_t>(nx) * gy;
  free[start] = free[goal] = 1;

  // Dijkstra, 8-connected.
  std::vector<double> dist(free.size(), std::numeric_limits<double>::infinity());
  std::vector<std::size_t> parent(free.size(), free.size());
  using Item = std::pair<double, std::size_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> open;
  dist[start] = 0.0;
  open.push({0.0, start});
  while (!open.empty()) {
    const auto [d, i] = open.top();
    open.pop();
    if (d > dist[i]) continue;
    if (i == goal) break;
    const int ix = static_cast<int>(i % nx), iy = static_cast<int>(i / nx);
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        const int jx = ix + dx, jy = iy + dy;
        if ((dx == 0 && dy == 0) || jx < 0 || jy < 0 || jx >= nx || jy >= ny) continue;
        const std::size_t j = jx + static_cast<std::size_t>(nx) * jy;
        if (!free[j]) continue;
        const double nd = d + g * std::hypot(dx, dy);
        if (nd < dist[j]) {
          dist[j] = nd;
          parent[j] = i;
          open.push({nd, j});
        }
      }
  }
  if (!std::isfinite(dist[goal])) throw std::runtime_error("ScriptedPath: no path from start to goal with this clearance");
  std::vector<Eigen::Vector2d> grid_path;
  for (std::size_t i = goal; i != free.size(); i = parent[i]) {
    grid_path.push_back(centre(static_cast<int>(i % nx), static_cast<int>(i / nx)));
  }
  std::reverse(grid_path.begin(), grid_path.end());
  grid_path.front() = world.start().head<2>();
  grid_path.back() = world.goal().head<2>();

  // Line-of-sight shortening: from each kept point, jump to the farthest one still in view.
  const double check_step = 0.5 * g;
  const double keep = std::min(options.clearance_m, clear(world.start().head<2>()));
  std::vector<Eigen::Vector2d> path{grid_path.front()};
  std::size_t i = 0;
  while (i + 1 < grid_path.size()) {
    std::size_t j = grid_path.size() - 1;
    while (j > i + 1 && clear.along(grid_path[i], grid_path[j], check_step) < keep) --j;
    path.push_back(grid_path[j]);
    i = j;
  }
  // Round the corners (Chaikin); keep a rounding only if the clearance still holds.
  for (int round = 0; round < 3; ++round) {
    std::vector<Eigen::Vector2d> r{path.front()};
    for (std::size_t k = 0; k + 1 < path.size(); ++k) {
      r.push_back(0.75 * path[k] + 0.25 * path[k + 1]);
      r.push_back(0.25 * path[k] + 0.75 * path[k + 1]);
    }
    r.push_back(path.back());
    double m = std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k + 1 < r.size(); ++k) m = std::min(m, clear.along(r[k], r[k + 1], check_step));
    if (m < 0.8 * keep) break;
    path.swap(r);
  }
  points_ = path;
  arc_.assign(1, 0.0);
  min_clearance_m_ = std::numeric_limits<double>::infinity();
  for (std::size_t k = 1; k < points_.size(); ++k) {
    arc_.push_back(arc_.back() + (points_[k] - points_[k - 1]).norm());
    min_clearance_m_ = std::min(min_clearance_m_, clear.along(points_[k - 1], points_[k], check_step));
  }
}

Eigen::Vector2d ScriptedPath::at_arc(double s) const {
  s = std::clamp(s, 0.0, arc_.back());
  const std::size_t k = std::min<std::size_t>(
      static_cast<std::size_t>(std::upper_bound(arc_.begin(), arc_.end(), s) - arc_.begin()), arc_.size() - 1);
  const double len = arc_[k] - arc_[k - 1];
  const double w = len > 0.0 ? (s - arc_[k - 1]) / len : 0.0;
  return points_[k - 1] + w * (points_[k] - points_[k - 1]);
}

Eigen::Isometry3d ScriptedPath::pose(double t_s) const {
  const double s = std::clamp(t_s, 0.0, duration_s()) * options_.speed_mps;
  const Eigen::Vector2d p = at_arc(s);
  // Facing a point further along; at the very end, the direction of the last stretch.
  Eigen::Vector2d ahead = at_arc(s + options_.lookahead_m) - p;
  if (ahead.norm() < 1e-6) ahead = p - at_arc(s - options_.lookahead_m);
  const double yaw = std::atan2(ahead.y(), ahead.x());
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  T.translation() = Eigen::Vector3d(p.x(), p.y(), options_.height_m);
  return T;
}

}  // namespace kestrel::mapping_sim
