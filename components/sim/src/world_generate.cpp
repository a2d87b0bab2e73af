// Drawing a world's random parts. Every group draws from its own stream derived from the world
// seed and the group's index, so editing one group leaves the others' draws unchanged.
#include <cmath>
#include <sstream>

#include "arena.hpp"
#include "rng.hpp"
#include "world_impl.hpp"

namespace kestrel::sim {

namespace {

constexpr uint64_t kObstacleStream = 1;         // + group index
constexpr uint64_t kAgentStream = 1000;         // + group index
constexpr uint64_t kAgentMotionStream = 100000;  // + agent index (random acceleration)
constexpr int kAttemptsPerItem = 500;
constexpr double kAgentPlacementGapM = 0.05;    // a drawn agent starts at least this clear of obstacles

// Points along the walk of an explicit agent: its start, or its waypoint legs every 0.1 m.
std::vector<Eigen::Vector2d> walk_points(const AgentSpec& a) {
  std::vector<Eigen::Vector2d> pts;
  const auto* w = std::get_if<WaypointMotion>(&a.motion);
  if (!w) return {a.start_xy};
  const std::size_t n = w->waypoints.size();
  const std::size_t legs = w->cyclic ? n : n - 1;
  pts.push_back(w->waypoints[0]);
  for (std::size_t i = 0; i < legs; ++i) {
    const Eigen::Vector2d p = w->waypoints[i], q = w->waypoints[(i + 1) % n];
    const int steps = std::max(1, static_cast<int>(std::ceil((q - p).norm() / 0.1)));
    for (int k = 1; k <= steps; ++k) pts.push_back(p + (q - p) * (static_cast<double>(k) / steps));
  }
  return pts;
}

StaticObstacle draw_obstacle(const RandomObstacles& g, const Aabb& bounds, Rng& rng, const std::string& key) {
  if (g.shape == RandomObstacles::Shape::kBox) {
    Box b;
    const Eigen::Vector3d size(rng.uniform(g.size_min.x(), g.size_max.x()), rng.uniform(g.size_min.y(), g.size_max.y()),
                               rng.uniform(g.size_min.z(), g.size_max.z()));
    b.half_extents = 0.5 * size;
    b.yaw_rad = g.random_yaw ? rng.uniform(0.0, M_PI) : 0.0;
    const Aabb local = bounding_box(b);  // centred at the origin
    const Eigen::Vector2d h = local.max.head<2>();
    b.center = Eigen::Vector3d(rng.uniform(g.region_min.x() + h.x(), g.region_max.x() - h.x()),
                               rng.uniform(g.region_min.y() + h.y(), g.region_max.y() - h.y()),
                               bounds.min.z() + b.half_extents.z());
    return StaticObstacle::make_box(b, key);
  }
  Cylinder c;
  c.radius = rng.uniform(g.radius_min_m, g.radius_max_m);
  c.z_min = bounds.min.z();
  c.z_max = c.z_min + rng.uniform(g.height_min_m, g.height_max_m);
  c.center_xy = Eigen::Vector2d(rng.uniform(g.region_min.x() + c.radius, g.region_max.x() - c.radius),
                                rng.uniform(g.region_min.y() + c.radius, g.region_max.y() - c.radius));
  return StaticObstacle::make_cylinder(c, key);
}

}  // namespace

void draw_random_obstacles(const ScenarioSpec& spec, uint32_t seed, std::vector<StaticObstacle>* obstacles) {
  std::vector<std::pair<std::vector<Eigen::Vector2d>, double>> walks;  // points, required gap
  for (const auto& a : spec.agents) walks.push_back({walk_points(a), a.footprint_radius()});
  for (std::size_t gi = 0; gi < spec.random_obstacles.size(); ++gi) {
    const RandomObstacles& g = spec.random_obstacles[gi];
    // The largest footprint half-extent must fit the region.
    const double reach = g.shape == RandomObstacles::Shape::kBox
                             ? (g.random_yaw ? 0.5 * g.size_max.head<2>().norm() : 0.5 * g.size_max.head<2>().maxCoeff())
                             : g.radius_max_m;
    if ((g.region_max - g.region_min).minCoeff() <= 2.0 * reach)
      scenario_error(spec, g.key, "the region is too small for the obstacle sizes");
    Rng rng(derive_seed(seed, kObstacleStream + gi));
    int placed = 0;
    const int max_attempts = kAttemptsPerItem * std::max(1, g.count);
    for (int attempt = 0; attempt < max_attempts && placed < g.count; ++attempt) {
      StaticObstacle o = draw_obstacle(g, spec.bounds, rng, g.key + " #" + std::to_string(placed));
      const Footprint f = footprint_of(o);
      bool ok = f.sdf(spec.start.head<2>(), nullptr) >= g.keep_clear_m && f.sdf(spec.goal.head<2>(), nullptr) >= g.keep_clear_m;
      for (std::size_t w = 0; ok && w < walks.size(); ++w)
        for (const auto& p : walks[w].first)
          if (f.sdf(p, nullptr) < walks[w].second + g.keep_clear_m) {
            ok = false;
            break;
          }
      for (std::size_t k = 0; ok && k < obstacles->size(); ++k) {
        const Footprint other = footprint_of((*obstacles)[k]);
        if (other.z_max < f.z_min || other.z_min > f.z_max) continue;  // one above the other
        if (footprint_gap(f, other) < g.min_gap_m) ok = false;
      }
      if (!ok) continue;
      obstacles->push_back(std::move(o));
      ++placed;
    }
    if (placed < g.count) {
      std::ostringstream os;
      os << "placed only " << placed << " of " << g.count << " obstacles in " << max_attempts
         << " attempts (seed " << seed << "): lower the count or density, min_gap_m or keep_clear_m";
      scenario_error(spec, g.key, os.str());
    }
  }
}

std::vector<std::unique_ptr<Agent>> make_agents(const ScenarioSpec& spec, uint32_t seed,
                                                const std::vector<StaticObstacle>& obstacles) {
  const AgentArena arena(spec.bounds.min.head<2>(), spec.bounds.max.head<2>(), obstacles);
  std::vector<std::unique_ptr<Agent>> agents;
  for (const AgentSpec& given : spec.agents) {
    AgentSpec a = given;
    if (auto* m = std::get_if<RandomAccelerationMotion>(&a.motion)) m->seed = derive_seed(seed, kAgentMotionStream + agents.size());
    const double r = a.footprint_radius(), h = a.size_m.z();
    const auto pts = walk_points(a);
    const bool patrol = std::holds_alternative<WaypointMotion>(a.motion);
    for (const auto& p : pts) {
      if (arena.clearance(p, r, h) < -1e-9) {
        std::ostringstream os;
        os << (patrol ? "a patrol leg passes through a static obstacle near (" : "the agent starts inside a static obstacle at (")
           << p.x() << ", " << p.y() << ")";
        scenario_error(spec, a.key + (patrol ? ".waypoints" : ".start"), os.str());
      }
    }
    agents.push_back(std::make_unique<Agent>(std::move(a), arena));
  }
  for (std::size_t gi = 0; gi < spec.random_agents.size(); ++gi) {
    const RandomAgents& g = spec.random_agents[gi];
    Rng rng(derive_seed(seed, kAgentStream + gi));
    AgentSpec a;
    a.shape = g.shape;
    a.size_m = g.size_m;
    const double r = a.footprint_radius(), h = a.size_m.z();
    if ((g.region_max - g.region_min).minCoeff() <= 2.0 * r) scenario_error(spec, g.key, "the region is narrower than an agent");
    for (int k = 0; k < g.count; ++k) {
      bool placed = false;
      for (int attempt = 0; attempt < kAttemptsPerItem && !placed; ++attempt) {
        const Eigen::Vector2d p(rng.uniform(g.region_min.x() + r, g.region_max.x() - r),
                                rng.uniform(g.region_min.y() + r, g.region_max.y() - r));
        if (arena.clearance(p, r, h) < kAgentPlacementGapM) continue;
        if ((p - spec.start.head<2>()).norm() - r < g.keep_clear_m) continue;
        if ((p - spec.goal.head<2>()).norm() - r < g.keep_clear_m) continue;
        a.start_xy = p;
        placed = true;
      }
      if (!placed) {
        std::ostringstream os;
        os << "could not place agent " << k << " of " << g.count << " clear of obstacles, start and goal (seed " << seed
           << "): lower the count or keep_clear_m";
        scenario_error(spec, g.key, os.str());
      }
      const double heading = rng.uniform(0.0, 2.0 * M_PI);
      const double speed = rng.uniform(g.speed_min_mps, g.speed_max_mps);
      const Eigen::Vector2d v(speed * std::cos(heading), speed * std::sin(heading));
      switch (g.model) {
        case RandomAgents::Model::kConstantVelocity:
          a.motion = ConstantVelocityMotion{v};
          break;
        case RandomAgents::Model::kStopAndGo: {
          StopAndGoMotion m;
          m.velocity_mps = v;
          m.go_s = rng.uniform(g.go_min_s, g.go_max_s);
          m.stop_s = rng.uniform(g.stop_min_s, g.stop_max_s);
          m.phase_s = rng.uniform(0.0, m.go_s + m.stop_s);
          a.motion = m;
          break;
        }
        case RandomAgents::Model::kRandomAcceleration: {
          RandomAccelerationMotion m = g.accel;
          m.initial_velocity_mps = v;
          m.seed = derive_seed(seed, kAgentMotionStream + agents.size());
          a.motion = m;
          break;
        }
      }
      a.key = g.key + " #" + std::to_string(k);
      agents.push_back(std::make_unique<Agent>(a, arena));
    }
  }
  return agents;
}

}  // namespace kestrel::sim
