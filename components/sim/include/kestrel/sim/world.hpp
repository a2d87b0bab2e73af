// A simulated world built from a scenario and a seed: static obstacles (explicit and drawn),
// moving agents with exact motion, the floor, and the queries everything else is judged by —
// ray casts and static distances through a BVH, with brute-force twins as the reference.
//
// The same spec and seed give the same world and the same agent motion. Construction draws the
// random parts and validates the result (start/goal clearance, reachability), throwing
// kestrel::ConfigError naming the scenario file and key. Queries are const and thread safe.
// World frame (ENU, z up), metres, seconds.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "kestrel/sim/agents.hpp"
#include "kestrel/sim/bvh.hpp"
#include "kestrel/sim/primitives.hpp"
#include "kestrel/sim/scenario.hpp"

namespace kestrel::sim {

struct RayHit {
  enum class What { kNone, kFloor, kStatic, kAgent };
  What what = What::kNone;
  int index = -1;     // static obstacle or agent index
  double t = 0.0;     // ray parameter of the hit (t_max when none)
};

class World {
 public:
  // seed overrides spec.seed (benchmarks sweep seeds). Throws ConfigError on an invalid world.
  explicit World(const ScenarioSpec& spec, std::optional<uint32_t> seed = std::nullopt);
  ~World();
  World(World&&) noexcept;
  World& operator=(World&&) noexcept;

  const ScenarioSpec& spec() const;
  uint32_t seed() const;
  const Aabb& bounds() const;
  bool floor() const;
  const Eigen::Vector3d& start() const;
  const Eigen::Vector3d& goal() const;
  const VehicleLimits& vehicle() const;

  const std::vector<StaticObstacle>& static_obstacles() const;
  const Bvh& static_bvh() const;
  std::size_t agent_count() const;
  const Agent& agent(std::size_t i) const;
  std::vector<AgentState> agent_states(double t) const;

  // The nearest hit within t_max: floor, static obstacles (BVH) and the given agent states
  // (culled by bounding sphere). raycast_brute_force tests every primitive: the reference.
  RayHit raycast(const Ray& ray, double t_max, const std::vector<AgentState>& agents) const;
  RayHit raycast_brute_force(const Ray& ray, double t_max, const std::vector<AgentState>& agents) const;

  // Signed distance to the nearest static obstacle surface (+inf without obstacles; the floor is
  // not an obstacle here). Exact outside obstacles; inside, the depth in one containing obstacle.
  double static_signed_distance(const Eigen::Vector3d& p, int* nearest = nullptr) const;
  double static_signed_distance_brute_force(const Eigen::Vector3d& p, int* nearest = nullptr) const;
  // Whether any static obstacle shares a point with the box (exact; for voxel rasterisation).
  bool static_occupied_box(const Aabb& box) const;

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

// load_scenario(scenario_path(name_or_path)) then World(spec, seed).
World load_world(const std::string& name_or_path, std::optional<uint32_t> seed = std::nullopt);

}  // namespace kestrel::sim
