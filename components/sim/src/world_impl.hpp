// Internal: World's data and the steps of its construction.
#pragma once

#include <memory>
#include <vector>

#include "kestrel/sim/world.hpp"
#include "shape_kernels.hpp"

namespace kestrel::sim {

// A static obstacle or an agent, prepared for ray casting.
struct ShapeKernel {
  enum class Kind { kBox, kCylinder, kEllipsoid };
  Kind kind = Kind::kBox;
  detail::BoxKernel box;
  detail::CylinderKernel cylinder;
  detail::EllipsoidKernel ellipsoid;

  static ShapeKernel of(const StaticObstacle& o);
  static ShapeKernel of(const AgentState& a);
  bool hit(const Eigen::Vector3d& o, const Eigen::Vector3d& d, double t_max, double* t) const {
    switch (kind) {
      case Kind::kBox: return box.hit(o, d, t_max, t);
      case Kind::kCylinder: return cylinder.hit(o, d, t_max, t);
      default: return ellipsoid.hit(o, d, t_max, t);
    }
  }
};

struct World::Impl {
  ScenarioSpec spec;
  uint32_t seed = 0;
  std::vector<StaticObstacle> obstacles;  // explicit first, then drawn
  std::vector<ShapeKernel> kernels;       // one per obstacle
  Bvh bvh;
  std::vector<std::unique_ptr<Agent>> agents;
};

// Generation (world_generate.cpp): the drawn obstacles and all agents.
void draw_random_obstacles(const ScenarioSpec& spec, uint32_t seed, std::vector<StaticObstacle>* obstacles);
std::vector<std::unique_ptr<Agent>> make_agents(const ScenarioSpec& spec, uint32_t seed,
                                                const std::vector<StaticObstacle>& obstacles);
// Validation that needs the built world (world_validate.cpp).
void validate_world(const World& world);

}  // namespace kestrel::sim
