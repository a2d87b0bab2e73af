#include "kestrel/evaluation/scripted_flight.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>
#include <stdexcept>

namespace kestrel::evaluation {
namespace {

// Time to cover a leg of length L at speed v with cosine speed ramps of duration r at both
// ends (each ramp covers v r / 2), and the distance covered at time tau into the leg; r = 0 is
// constant speed.
double leg_time(double L, double v, double r) { return L / v + r; }

double leg_distance(double tau, double L, double v, double r) {
  const double T = leg_time(L, v, r);
  tau = std::clamp(tau, 0.0, T);
  if (r <= 0.0) return v * tau;
  auto ramp = [&](double x) {  // distance in the first x seconds of an accelerating ramp
    return v * (x / 2.0 - r / (2.0 * M_PI) * std::sin(M_PI * x / r));
  };
  if (tau < r) return ramp(tau);
  if (tau > T - r) return L - ramp(T - tau);
  return ramp(r) + v * (tau - r);
}

// The path search's grid over the bounds (cells grid_m apart from the bounds' corner): which
// cells keep clearance_m from the bounds and from static obstacles at both ends of the height wave.
struct FreeGrid {
  const sim::World& world;
  const sim::Aabb& b;
  const FlightOptions& o;
  double g;
  double clearance_m;
  int nx = 0, ny = 0;
  std::vector<char> free;

  FreeGrid(const sim::World& w, const FlightOptions& options, double clearance)
      : world(w), b(w.bounds()), o(options), g(options.grid_m), clearance_m(clearance) {
    nx = static_cast<int>((b.max.x() - b.min.x()) / g) + 1;
    ny = static_cast<int>((b.max.y() - b.min.y()) / g) + 1;
    free.resize(static_cast<std::size_t>(nx) * ny);
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) free[j * nx + i] = clear_at(cell_xy(i, j));
  }
  Eigen::Vector2d cell_xy(int i, int j) const { return Eigen::Vector2d(b.min.x() + i * g, b.min.y() + j * g); }
  Eigen::Vector2d cell_xy(int k) const { return cell_xy(k % nx, k / nx); }
  bool clear_at(const Eigen::Vector2d& xy) const {
    if (xy.x() < b.min.x() + clearance_m || xy.x() > b.max.x() - clearance_m ||
        xy.y() < b.min.y() + clearance_m || xy.y() > b.max.y() - clearance_m) {
      return false;
    }
    for (double z : {o.height_m - o.height_wave_m, o.height_m + o.height_wave_m}) {
      if (world.static_signed_distance(Eigen::Vector3d(xy.x(), xy.y(), z)) < clearance_m) return false;
    }
    return true;
  }
  bool segment_clear(const Eigen::Vector2d& a, const Eigen::Vector2d& c) const {
    const int steps = static_cast<int>((c - a).norm() / 0.05) + 1;
    for (int k = 0; k <= steps; ++k)
      if (!clear_at(a + (c - a) * (static_cast<double>(k) / steps))) return false;
    return true;
  }
  int nearest_free(const Eigen::Vector2d& p) const {
    int best = -1;
    double best_d = std::numeric_limits<double>::infinity();
    for (int k = 0; k < nx * ny; ++k) {
      if (!free[k]) continue;
      const double d = (cell_xy(k) - p).norm();
      if (d < best_d) {
        best_d = d;
        best = k;
      }
    }
    if (best < 0) throw std::runtime_error("ScriptedFlight: no free cell in the world");
    return best;
  }
};

// A* over the 8-connected free cells from s to goal: the cells' centres, s first.
std::vector<Eigen::Vector2d> grid_path(const FreeGrid& grid, int s, int goal) {
  const int nx = grid.nx, ny = grid.ny;
  std::vector<double> cost(grid.free.size(), std::numeric_limits<double>::infinity());
  std::vector<int> parent(grid.free.size(), -1);
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
  auto h = [&](int k) { return (grid.cell_xy(k) - grid.cell_xy(goal)).norm(); };
  cost[s] = 0.0;
  open.push({h(s), s});
  while (!open.empty()) {
    const auto [f, k] = open.top();
    open.pop();
    if (k == goal) break;
    if (f > cost[k] + h(k) + 1e-9) continue;
    const int i = k % nx, j = k / nx;
    for (int dj = -1; dj <= 1; ++dj) {
      for (int di = -1; di <= 1; ++di) {
        if (di == 0 && dj == 0) continue;
        const int ii = i + di, jj = j + dj;
        if (ii < 0 || jj < 0 || ii >= nx || jj >= ny || !grid.free[jj * nx + ii]) continue;
        const int n = jj * nx + ii;
        const double c = cost[k] + grid.g * std::hypot(di, dj);
        if (c < cost[n]) {
          cost[n] = c;
          parent[n] = k;
          open.push({c + h(n), n});
        }
      }
    }
  }
  if (parent[goal] < 0 && goal != s) throw std::runtime_error("ScriptedFlight: no collision-free path from start to goal");
  std::vector<Eigen::Vector2d> cells;
  for (int k = goal; k != -1; k = parent[k]) cells.push_back(grid.cell_xy(k));
  std::reverse(cells.begin(), cells.end());
  return cells;
}

// Shortcut: from each kept point, jump to the farthest point still in clear line of sight.
std::vector<Eigen::Vector2d> shortcut(const FreeGrid& grid, const std::vector<Eigen::Vector2d>& cells) {
  std::vector<Eigen::Vector2d> corners = {cells.front()};
  std::size_t at = 0;
  while (at + 1 < cells.size()) {
    std::size_t next = at + 1;
    for (std::size_t k = cells.size() - 1; k > at + 1; --k) {
      if (grid.segment_clear(cells[at], cells[k])) {
        next = k;
        break;
      }
    }
    corners.push_back(cells[next]);
    at = next;
  }
  return corners;
}

// Round the corners (Chaikin, four passes), keeping each cut only where it stays clear.
void round_corners(const FreeGrid& grid, std::vector<Eigen::Vector2d>* corners_io) {
  std::vector<Eigen::Vector2d>& corners = *corners_io;
  for (int iteration = 0; iteration < 4; ++iteration) {
    std::vector<Eigen::Vector2d> r = {corners.front()};
    for (std::size_t k = 0; k + 1 < corners.size(); ++k) {
      const Eigen::Vector2d q = 0.75 * corners[k] + 0.25 * corners[k + 1];
      const Eigen::Vector2d p = 0.25 * corners[k] + 0.75 * corners[k + 1];
      if (k > 0) r.push_back(grid.clear_at(q) ? q : corners[k]);
      if (k + 2 < corners.size()) r.push_back(grid.clear_at(p) ? p : corners[k + 1]);
    }
    r.push_back(corners.back());
    corners = r;
  }
}

// Dense resampling every 5 cm.
std::vector<Eigen::Vector2d> resample(const std::vector<Eigen::Vector2d>& corners) {
  std::vector<Eigen::Vector2d> leg;
  for (std::size_t k = 0; k + 1 < corners.size(); ++k) {
    const int steps = std::max(1, static_cast<int>((corners[k + 1] - corners[k]).norm() / 0.05));
    for (int i = 0; i < steps; ++i) leg.push_back(corners[k] + (corners[k + 1] - corners[k]) * (double(i) / steps));
  }
  leg.push_back(corners.back());
  return leg;
}

}  // namespace

ScriptedFlight::ScriptedFlight(const sim::World& world, const FlightOptions& o) : options_(o) {
  if (!(o.speed_mps > 0.0 && o.grid_m > 0.0 && o.lookahead_m > 0.0 && o.ramp_s >= 0.0 && o.turn_s >= 0.0 &&
        o.min_clearance_m >= 0.0 && o.clearance_m >= o.min_clearance_m)) {
    throw std::invalid_argument(
        "ScriptedFlight: speed, grid and lookahead must be > 0, ramp and turn >= 0, 0 <= min_clearance <= clearance");
  }
  for (double c = o.clearance_m; c >= o.min_clearance_m - 1e-9; c -= 0.1) {
    try {
      plan(world, c);
      clearance_m_ = c;
      return;
    } catch (const std::runtime_error&) {
      if (c - 0.1 < o.min_clearance_m - 1e-9) throw;
    }
  }
  throw std::runtime_error("ScriptedFlight: no collision-free path from start to goal");
}

void ScriptedFlight::plan(const sim::World& world, double clearance_m) {
  const FreeGrid grid(world, options_, clearance_m);
  const int s = grid.nearest_free(world.start().head<2>());
  const int goal = grid.nearest_free(world.goal().head<2>());
  std::vector<Eigen::Vector2d> cells = grid_path(grid, s, goal);
  if (options_.exact_endpoints) {
    cells.front() = world.start().head<2>();
    cells.back() = world.goal().head<2>();
  }
  std::vector<Eigen::Vector2d> corners = shortcut(grid, cells);
  round_corners(grid, &corners);
  time_legs(resample(corners));
  measure_min_clearance(world);
}

// The flown polyline from one leg (and its return), its arc lengths and each leg's start time.
void ScriptedFlight::time_legs(const std::vector<Eigen::Vector2d>& leg) {
  const FlightOptions& o = options_;
  path_ = leg;
  arc_.clear();
  leg_end_arc_.clear();
  leg_start_time_.clear();
  if (o.return_leg) path_.insert(path_.end(), leg.rbegin() + 1, leg.rend());
  arc_.assign(path_.size(), 0.0);
  for (std::size_t k = 1; k < path_.size(); ++k) arc_[k] = arc_[k - 1] + (path_[k] - path_[k - 1]).norm();
  total_length_m_ = arc_.back();
  const double leg_length = arc_[leg.size() - 1];
  leg_end_arc_ = {leg_length};
  if (o.return_leg) leg_end_arc_.push_back(total_length_m_);
  double t = 0.0;
  double start_arc = 0.0;
  for (double end : leg_end_arc_) {
    if (t > 0.0) t += o.turn_s;
    leg_start_time_.push_back(t);
    t += leg_time(end - start_arc, o.speed_mps, o.ramp_s);
    start_arc = end;
  }
  duration_s_ = t;
}

void ScriptedFlight::measure_min_clearance(const sim::World& world) {
  const sim::Aabb& b = world.bounds();
  min_clearance_m_ = std::numeric_limits<double>::infinity();
  for (double at_s = 0.0;; at_s = std::min(at_s + 0.05, total_length_m_)) {
    const Eigen::Vector2d p = point_at_arc(at_s);
    const double to_bounds = std::min({p.x() - b.min.x(), b.max.x() - p.x(), p.y() - b.min.y(), b.max.y() - p.y()});
    min_clearance_m_ = std::min({min_clearance_m_, to_bounds,
                                 world.static_signed_distance(Eigen::Vector3d(p.x(), p.y(), options_.height_m))});
    if (at_s >= total_length_m_) break;
  }
}

FlightOptions map_flight_options() {
  FlightOptions o;
  o.speed_mps = 2.0;
  o.height_m = 1.2;
  o.height_wave_m = 0.0;
  o.clearance_m = o.min_clearance_m = 0.7;
  o.grid_m = 0.1;
  o.yaw_sway_rad = 0.0;
  o.ramp_s = 0.0;
  o.return_leg = false;
  o.lookahead_m = 1.0;
  o.exact_endpoints = true;
  return o;
}

Eigen::Vector2d ScriptedFlight::point_at_arc(double s) const {
  s = std::clamp(s, 0.0, total_length_m_);
  const auto it = std::upper_bound(arc_.begin(), arc_.end(), s);
  if (it == arc_.end()) return path_.back();
  const std::size_t k = static_cast<std::size_t>(it - arc_.begin());
  const double w = (s - arc_[k - 1]) / std::max(1e-9, arc_[k] - arc_[k - 1]);
  return (1.0 - w) * path_[k - 1] + w * path_[k];
}

double ScriptedFlight::heading_at_arc(double s, double leg_start, double leg_end) const {
  // Toward the path lookahead_m ahead within the leg (from 0.5 m behind at its very end).
  const Eigen::Vector2d p = point_at_arc(s);
  const Eigen::Vector2d ahead = point_at_arc(std::min(s + options_.lookahead_m, leg_end));
  const Eigen::Vector2d behind = point_at_arc(std::max(s - 0.5, leg_start));
  const Eigen::Vector2d dir = (ahead - p).norm() > 0.3 ? Eigen::Vector2d(ahead - p) : Eigen::Vector2d(p - behind);
  return std::atan2(dir.y(), dir.x());
}

Eigen::Isometry3d ScriptedFlight::pose(double t) const {
  t = std::clamp(t, 0.0, duration_s_);
  std::size_t leg = 0;
  while (leg + 1 < leg_start_time_.size() && t >= leg_start_time_[leg + 1] - options_.turn_s) ++leg;
  const double leg_start = leg == 0 ? 0.0 : leg_end_arc_[leg - 1];
  const double leg_end = leg_end_arc_[leg];
  Eigen::Vector2d p;
  double yaw;
  if (t < leg_start_time_[leg]) {
    // Turning on the spot between legs: the heading swings smoothly from the end of the
    // previous leg to the start of this one, the short way round.
    const double prev_start = leg >= 2 ? leg_end_arc_[leg - 2] : 0.0;
    const double from = heading_at_arc(leg_start, prev_start, leg_start);
    const double to = heading_at_arc(leg_start, leg_start, leg_end);
    const double delta = std::remainder(to - from, 2 * M_PI);
    const double w = 0.5 - 0.5 * std::cos(M_PI * (1.0 - (leg_start_time_[leg] - t) / options_.turn_s));
    p = point_at_arc(leg_start);
    yaw = from + w * delta;
  } else {
    const double s = leg_start + leg_distance(t - leg_start_time_[leg], leg_end - leg_start, options_.speed_mps,
                                              options_.ramp_s);
    p = point_at_arc(s);
    yaw = heading_at_arc(s, leg_start, leg_end);
  }
  yaw += options_.yaw_sway_rad * std::sin(2 * M_PI * options_.yaw_sway_hz * t);
  const double z = options_.height_m + options_.height_wave_m * std::sin(2 * M_PI * 0.1 * t);
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  T.translation() = Eigen::Vector3d(p.x(), p.y(), z);
  return T;
}

}  // namespace kestrel::evaluation
