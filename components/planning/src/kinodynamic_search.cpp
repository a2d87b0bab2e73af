#include "kestrel/planning/kinodynamic_search.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>
#include <stdexcept>
#include <string>
#include <utility>

#include "kestrel/common/hash.hpp"
#include "primitive_checker.hpp"

namespace kestrel::planning {
namespace {

void require(bool ok, const char* field, const char* what) {
  if (!ok) throw std::invalid_argument(std::string("KinodynamicSearchConfig.") + field + ": " + what);
}

}  // namespace

const char* to_string(SearchStatus s) {
  switch (s) {
    case SearchStatus::kReachedGoal: return "reached goal";
    case SearchStatus::kReachedHorizon: return "reached horizon";
    case SearchStatus::kNoPath: return "no path";
  }
  return "?";
}

void KinodynamicSearchConfig::validate() const {
  require(max_velocity_mps > 0.0 && std::isfinite(max_velocity_mps), "max_velocity_mps", "must be positive");
  require(max_acceleration_mps2 > 0.0 && std::isfinite(max_acceleration_mps2), "max_acceleration_mps2",
          "must be positive");
  require(acc_samples_per_axis >= 3 && acc_samples_per_axis % 2 == 1 && acc_samples_per_axis <= 11,
          "acc_samples_per_axis", "must be odd, in [3, 11]");
  require(!primitive_durations_s.empty(), "primitive_durations_s", "needs at least one duration");
  for (double d : primitive_durations_s)
    require(d > 0.0 && d <= 5.0, "primitive_durations_s", "each duration must be in (0, 5] s");
  require(rho > 0.0, "rho", "must be positive");
  require(heuristic_weight >= 1.0, "heuristic_weight", "must be >= 1");
  require(resolution_m > 0.0, "resolution_m", "must be positive");
  require(time_resolution_s >= 0.0, "time_resolution_s", "must be >= 0");
  require(horizon_m > 0.0, "horizon_m", "must be positive");
  require(goal_tolerance_m > 0.0, "goal_tolerance_m", "must be positive");
  require(shot_distance_m > 0.0, "shot_distance_m", "must be positive");
  require(shot_refinement_expansions >= 0, "shot_refinement_expansions", "must be >= 0");
  require(check_step_m > 0.0, "check_step_m", "must be positive");
  require(max_expansions > 0, "max_expansions", "must be positive");
  require(max_nodes > 1, "max_nodes", "must be > 1");
  require(min_altitude_m < max_altitude_m, "min_altitude_m", "must be below max_altitude_m");
  require((box_min_xy.array() < box_max_xy.array()).all(), "box_min_xy", "must be below box_max_xy");
}

struct KinodynamicSearch::Impl {
  struct Node {
    Eigen::Vector3d p, v;
    Eigen::Vector3d a_in;  // input of the primitive that led here
    double tau_in = 0.0;
    double t = 0.0;  // relative to the request's start time
    double g = 0.0;
    double f = 0.0;
    int parent = -1;
    uint64_t key = 0;
    bool closed = false;
  };

  std::vector<Node> nodes;
  std::vector<Eigen::Vector3d> inputs;
  // Open-addressing table key -> node index, cleared in O(1) by bumping the generation.
  std::vector<uint64_t> slot_key;
  std::vector<int> slot_node;
  std::vector<uint32_t> slot_gen;
  uint32_t generation = 0;
  uint64_t mask = 0;
  std::vector<int> subset;
  std::vector<int> shot_subset;

  void reset() {
    nodes.clear();
    if (++generation == 0) {
      std::fill(slot_gen.begin(), slot_gen.end(), 0u);
      generation = 1;
    }
  }
  int find(uint64_t key) const {
    for (uint64_t h = splitmix64_mix(key) & mask;; h = (h + 1) & mask) {
      if (slot_gen[h] != generation) return -1;
      if (slot_key[h] == key) return slot_node[h];
    }
  }
  void insert(uint64_t key, int node) {
    for (uint64_t h = splitmix64_mix(key) & mask;; h = (h + 1) & mask) {
      if (slot_gen[h] != generation || slot_key[h] == key) {
        slot_gen[h] = generation;
        slot_key[h] = key;
        slot_node[h] = node;
        return;
      }
    }
  }

  struct Pass;
};

KinodynamicSearch::KinodynamicSearch(const KinodynamicSearchConfig& config)
    : config_(config), impl_(std::make_unique<Impl>()) {
  config_.validate();
  const int n = config_.acc_samples_per_axis;
  const double step = 2.0 * config_.max_acceleration_mps2 / (n - 1);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < n; ++k) {
        Eigen::Vector3d a(-config_.max_acceleration_mps2 + i * step, -config_.max_acceleration_mps2 + j * step,
                          -config_.max_acceleration_mps2 + k * step);
        if (a.norm() <= config_.max_acceleration_mps2 * (1.0 + 1e-9)) impl_->inputs.push_back(a);
      }
  // Table at most half full.
  uint64_t cap = 1;
  while (cap < 2ULL * static_cast<uint64_t>(config_.max_nodes)) cap <<= 1;
  impl_->mask = cap - 1;
  impl_->slot_key.assign(cap, 0);
  impl_->slot_node.assign(cap, -1);
  impl_->slot_gen.assign(cap, 0);
  impl_->nodes.reserve(config_.max_nodes);
}

KinodynamicSearch::~KinodynamicSearch() = default;

bool KinodynamicSearch::primitive_free(const SearchRequest& request, double t_rel, const Eigen::Vector3d& p,
                                       const Eigen::Vector3d& v, const Eigen::Vector3d& a, double tau,
                                       bool* dynamic_hit) const {
  const detail::Checker checker{config_, request};
  const int r = checker.primitive(t_rel, p, v, a, tau, nullptr);
  if (dynamic_hit) *dynamic_hit = (r == 2);
  return r == 0;
}

// One search: the request's constants, the open list and the best complete path so far, with
// the steps of the A* loop as members (the node pool and its table stay in Impl, reused).
struct KinodynamicSearch::Impl::Pass {
  using Entry = std::pair<double, int>;

  Impl& m;
  const KinodynamicSearchConfig& cfg;
  const SearchRequest& req;
  const detail::Checker checker;
  const double inv_res;
  const double inv_time_res;
  const double tau_max;
  const double horizon;
  const int max_expansions;

  SearchResult result;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> open;
  double best_total = std::numeric_limits<double>::infinity();
  int best_node = -1;
  ObvpCubic best_shot;
  bool best_has_shot = false;
  int refine_left = -1;  // expansions left to look for a cheaper complete path (-1: none found yet)

  Pass(Impl& pool, const KinodynamicSearchConfig& c, const SearchRequest& r)
      : m(pool),
        cfg(c),
        req(r),
        checker{c, r},
        inv_res(1.0 / c.resolution_m),
        inv_time_res(c.time_resolution_s > 0.0 ? 1.0 / c.time_resolution_s : 0.0),
        tau_max(*std::max_element(c.primitive_durations_s.begin(), c.primitive_durations_s.end())),
        horizon(r.horizon_m > 0.0 ? r.horizon_m : c.horizon_m),
        max_expansions(r.max_expansions > 0 ? std::min(r.max_expansions, c.max_expansions) : c.max_expansions) {}

  SearchResult run();

  uint64_t key_of(const Eigen::Vector3d& p, double t) const {
    const Eigen::Vector3d r = (p - req.start_position) * inv_res;
    const auto ix = static_cast<int64_t>(std::floor(r.x()));
    const auto iy = static_cast<int64_t>(std::floor(r.y()));
    const auto iz = static_cast<int64_t>(std::floor(r.z()));
    const auto it = static_cast<int64_t>(std::floor(t * inv_time_res));
    return (static_cast<uint64_t>(ix & 0xFFFF) << 48) | (static_cast<uint64_t>(iy & 0xFFFF) << 32) |
           (static_cast<uint64_t>(iz & 0xFFFF) << 16) | static_cast<uint64_t>(it & 0xFFFF);
  }
  double heuristic(const Eigen::Vector3d& p, const Eigen::Vector3d& v) const;
  ObvpCubic shot_cubic(const Node& n, double duration_s) const;
  bool shot_within_limits(const ObvpCubic& c) const;
  bool shot_duration(const Node& n, double* t) const;
  bool shot_free(const Node& n, const ObvpCubic& c, double t);
  bool try_shot(const Node& n, ObvpCubic* out);
  void extract(int idx, KinodynamicPath* path) const;
  void push_start();
  bool note_complete(int idx, const Node& cur);
  void expand(int idx, const Node& cur);
};

double KinodynamicSearch::Impl::Pass::heuristic(const Eigen::Vector3d& p, const Eigen::Vector3d& v) const {
  const double t_min = (req.goal_position - p).norm() / cfg.max_velocity_mps;
  if (req.free_end_velocity) {
    const double t = obvp_free_end_optimal_duration(p, v, req.goal_position, cfg.rho, t_min);
    if (!(t > 0.0)) return 0.0;
    return cfg.heuristic_weight * (obvp_free_end_effort(p, v, req.goal_position, t) + cfg.rho * t);
  }
  const double t = obvp_optimal_duration(p, v, req.goal_position, req.goal_velocity, cfg.rho, t_min);
  if (!(t > 0.0)) return 0.0;
  return cfg.heuristic_weight * (obvp_control_effort(p, v, req.goal_position, req.goal_velocity, t) + cfg.rho * t);
}

ObvpCubic KinodynamicSearch::Impl::Pass::shot_cubic(const Node& n, double dur) const {
  return req.free_end_velocity ? obvp_free_end_fixed_duration(n.p, n.v, req.goal_position, dur, cfg.rho)
                               : obvp_fixed_duration(n.p, n.v, req.goal_position, req.goal_velocity, dur, cfg.rho);
}

// |a| is linear in time (its ends bound it); |v| is sampled.
bool KinodynamicSearch::Impl::Pass::shot_within_limits(const ObvpCubic& c) const {
  const double dur = c.duration_s;
  if (c.acceleration(0.0).norm() > cfg.max_acceleration_mps2 * 1.05 ||
      c.acceleration(dur).norm() > cfg.max_acceleration_mps2 * 1.05)
    return false;
  const int k_max = std::max(8, static_cast<int>(std::ceil(dur * cfg.max_velocity_mps / cfg.check_step_m)));
  for (int k = 1; k <= k_max; ++k)
    if (c.velocity(dur * k / k_max).norm() > cfg.max_velocity_mps * (1.0 + 1e-6)) return false;
  return true;
}

// The shot's duration from n: the optimal one, else slower cubics until one respects the limits
// (up to ~2.5x the optimal duration), then bisection back toward the fastest one that does.
bool KinodynamicSearch::Impl::Pass::shot_duration(const Node& n, double* t_out) const {
  const double t_min = (req.goal_position - n.p).norm() / cfg.max_velocity_mps;
  double t = req.free_end_velocity
                 ? obvp_free_end_optimal_duration(n.p, n.v, req.goal_position, cfg.rho, t_min)
                 : obvp_optimal_duration(n.p, n.v, req.goal_position, req.goal_velocity, cfg.rho, t_min);
  if (!(t > 1e-3)) return false;
  double t_bad = 0.0;
  bool found = false;
  for (int attempt = 0; attempt < 20 && !found; ++attempt) {
    found = shot_within_limits(shot_cubic(n, t));
    if (!found) {
      t_bad = t;
      t *= 1.05;
    }
  }
  if (!found) return false;
  if (t_bad > 0.0) {
    for (int k = 0; k < 5; ++k) {
      const double mid = 0.5 * (t_bad + t);
      if (shot_within_limits(shot_cubic(n, mid)))
        t = mid;
      else
        t_bad = mid;
    }
  }
  *t_out = t;
  return true;
}

// The cubic c (duration t) from n sampled every check_step_m against the map and the moving
// obstacles near its path.
bool KinodynamicSearch::Impl::Pass::shot_free(const Node& n, const ObvpCubic& c, double t) {
  const double length_bound = t * std::max({n.v.norm(), c.velocity(t).norm(), cfg.max_velocity_mps});
  const int k_max = std::max(4, static_cast<int>(std::ceil(length_bound / cfg.check_step_m)));
  if (cfg.check_dynamic && req.obstacles) {
    const Eigen::Vector3d mid = 0.5 * (n.p + req.goal_position);
    const double radius = 0.5 * (req.goal_position - n.p).norm() + length_bound;
    req.obstacles->near(mid, radius, req.start_time_s + n.t, req.start_time_s + n.t + t, &m.shot_subset);
  }
  bool free = true;
  Eigen::Vector3d prev = n.p;
  Eigen::Vector3i prev_idx(0, 0, 0), idx(0, 0, 0);
  if (req.grid) checker.view.index(n.p, &prev_idx);
  StaticStart leaving = checker.leaving_from(n.t);
  for (int k = 1; k <= k_max && free; ++k) {
    const double s = t * k / k_max;
    const Eigen::Vector3d p = c.position(s);
    free = checker.static_step(&leaving, prev, prev_idx, p, req.start_time_s + n.t + s, &idx) &&
           checker.dynamic_free(p, req.start_time_s + n.t + s, &m.shot_subset);
    prev = p;
    prev_idx = idx;
  }
  return free;
}

// The analytic expansion: the OBVP cubic to the goal, with the limits honoured (longer
// durations are tried when the optimal one is too fast) and every sample checked.
bool KinodynamicSearch::Impl::Pass::try_shot(const Node& n, ObvpCubic* out) {
  double t = 0.0;
  if (!shot_duration(n, &t)) return false;
  const ObvpCubic c = shot_cubic(n, t);
  if (!shot_free(n, c, t)) return false;  // a slower cubic runs along nearly the same curve: give up here
  *out = c;
  return true;
}

void KinodynamicSearch::Impl::Pass::extract(int idx, KinodynamicPath* path) const {
  std::vector<int> chain;
  for (int i = idx; m.nodes[i].parent >= 0; i = m.nodes[i].parent) chain.push_back(i);
  std::reverse(chain.begin(), chain.end());
  path->primitives.clear();
  for (int i : chain) {
    const Node& parent = m.nodes[m.nodes[i].parent];
    path->primitives.push_back({parent.p, parent.v, m.nodes[i].a_in, m.nodes[i].tau_in});
  }
  path->start_acceleration = req.start_acceleration;
}

void KinodynamicSearch::Impl::Pass::push_start() {
  Node start;
  start.p = req.start_position;
  start.v = req.start_velocity;
  start.a_in.setZero();
  start.t = 0.0;  // time origin of every search, dynamic or not
  start.g = 0.0;
  start.f = heuristic(start.p, start.v);
  start.key = key_of(start.p, 0.0);
  m.nodes.push_back(start);
  m.insert(start.key, 0);
  open.push({start.f, 0});
}

// Complete paths: a local target reached within tolerance, or the analytic expansion. The
// first one found need not be the cheapest (a single cubic cannot accelerate hard and then
// cruise), so up to shot_refinement_expansions more nodes are expanded for a cheaper one.
// Returns whether cur completes a path; keeps the cheapest.
bool KinodynamicSearch::Impl::Pass::note_complete(int idx, const Node& cur) {
  const double to_goal = (cur.p - req.goal_position).norm();
  if (req.free_end_velocity && to_goal <= cfg.goal_tolerance_m && idx != 0) {
    if (cur.g < best_total) {
      best_total = cur.g;
      best_node = idx;
      best_has_shot = false;
    }
    return true;
  }
  ObvpCubic shot;
  if ((req.free_end_velocity || to_goal <= cfg.shot_distance_m) && try_shot(cur, &shot)) {
    if (cur.g + shot.cost < best_total) {
      best_total = cur.g + shot.cost;
      best_node = idx;
      best_shot = shot;
      best_has_shot = true;
    }
    return true;
  }
  return false;
}

// Every sampled input for every duration from the popped node cur (index idx): new nodes, or
// cheaper arrivals at open ones, when the primitive is within |v| and free.
void KinodynamicSearch::Impl::Pass::expand(int idx, const Node& cur) {
  const std::vector<int>* subset = nullptr;
  if (cfg.check_dynamic && req.obstacles) {
    const double reach = cur.v.norm() * tau_max + 0.5 * cfg.max_acceleration_mps2 * tau_max * tau_max;
    req.obstacles->near(cur.p, reach, req.start_time_s + cur.t, req.start_time_s + cur.t + tau_max, &m.subset);
    subset = &m.subset;
  }
  for (const Eigen::Vector3d& a : m.inputs) {
    for (double tau : cfg.primitive_durations_s) {
      const Eigen::Vector3d v1 = cur.v + a * tau;
      if (v1.norm() > cfg.max_velocity_mps) continue;  // |v| is convex in time: the ends bound it
      const Eigen::Vector3d p1 = cur.p + cur.v * tau + 0.5 * a * tau * tau;
      const double t1 = cur.t + tau;
      const uint64_t key = key_of(p1, t1);
      if (key == cur.key) continue;
      const int existing = m.find(key);
      if (existing >= 0 && m.nodes[existing].closed) continue;
      const double g1 = cur.g + (a.squaredNorm() + cfg.rho) * tau;
      if (existing >= 0 && g1 >= m.nodes[existing].g) continue;
      const int hit = checker.primitive(cur.t, cur.p, cur.v, a, tau, subset);
      if (hit == 1) {
        ++result.rejected_static;
        continue;
      }
      if (hit == 2) {
        ++result.rejected_dynamic;
        continue;
      }
      int target = existing;
      if (target < 0) {
        if (static_cast<int>(m.nodes.size()) >= cfg.max_nodes) continue;  // pool full: no new nodes
        target = static_cast<int>(m.nodes.size());
        m.nodes.emplace_back();
        m.nodes[target].key = key;
        m.insert(key, target);
      }
      Node& n = m.nodes[target];
      n.p = p1;
      n.v = v1;
      n.a_in = a;
      n.tau_in = tau;
      n.t = t1;
      n.g = g1;
      n.f = g1 + heuristic(p1, v1);
      n.parent = idx;
      open.push({n.f, target});
    }
  }
}

SearchResult KinodynamicSearch::Impl::Pass::run() {
  push_start();
  while (!open.empty()) {
    const auto [f, idx] = open.top();
    open.pop();
    if (m.nodes[idx].closed || f > m.nodes[idx].f + 1e-9) continue;  // stale entry
    m.nodes[idx].closed = true;
    ++result.expansions;
    const Node cur = m.nodes[idx];

    const bool complete_here = note_complete(idx, cur);
    if (complete_here && refine_left < 0) refine_left = cfg.shot_refinement_expansions;
    if (refine_left == 0) break;
    if (refine_left > 0) {
      --refine_left;
    } else if ((cur.p - req.start_position).norm() >= horizon) {
      extract(idx, &result.path);
      result.status = SearchStatus::kReachedHorizon;
      break;
    }
    if (result.expansions >= max_expansions) break;
    expand(idx, cur);
  }
  if (best_node >= 0) {
    extract(best_node, &result.path);
    if (best_has_shot) result.path.shot = best_shot;
    result.status = SearchStatus::kReachedGoal;
  }
  result.nodes = static_cast<int>(m.nodes.size());
  return std::move(result);
}

SearchResult KinodynamicSearch::search(const SearchRequest& req) {
  impl_->reset();
  Impl::Pass pass(*impl_, config_, req);
  return pass.run();
}

}  // namespace kestrel::planning
