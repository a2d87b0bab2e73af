#include "kestrel/sim/world.hpp"

#include "kestrel/common/paths.hpp"

#include <limits>

#include "world_impl.hpp"

namespace kestrel::sim {

ShapeKernel ShapeKernel::of(const StaticObstacle& o) {
  ShapeKernel k;
  if (o.kind == StaticObstacle::Kind::kBox) {
    k.kind = Kind::kBox;
    k.box = detail::BoxKernel(o.box);
  } else {
    k.kind = Kind::kCylinder;
    k.cylinder = detail::CylinderKernel(o.cylinder);
  }
  return k;
}

ShapeKernel ShapeKernel::of(const AgentState& a) {
  ShapeKernel k;
  if (a.shape == AgentShape::kCylinder) {
    k.kind = Kind::kCylinder;
    k.cylinder = detail::CylinderKernel(a.cylinder());
  } else {
    k.kind = Kind::kEllipsoid;
    k.ellipsoid = detail::EllipsoidKernel(a.ellipsoid());
  }
  return k;
}

World::World(const ScenarioSpec& spec, std::optional<uint32_t> seed) : impl_(std::make_unique<Impl>()) {
  impl_->spec = spec;
  impl_->seed = seed.value_or(spec.seed);
  impl_->obstacles = spec.obstacles;
  draw_random_obstacles(spec, impl_->seed, &impl_->obstacles);
  std::vector<Aabb> boxes;
  for (const auto& o : impl_->obstacles) {
    impl_->kernels.push_back(ShapeKernel::of(o));
    boxes.push_back(o.bounds());
  }
  impl_->bvh = Bvh(boxes);
  impl_->agents = make_agents(spec, impl_->seed, impl_->obstacles);
  validate_world(*this);
}

World::~World() = default;
World::World(World&&) noexcept = default;
World& World::operator=(World&&) noexcept = default;

const ScenarioSpec& World::spec() const { return impl_->spec; }
uint32_t World::seed() const { return impl_->seed; }
const Aabb& World::bounds() const { return impl_->spec.bounds; }
bool World::floor() const { return impl_->spec.floor; }
const Eigen::Vector3d& World::start() const { return impl_->spec.start; }
const Eigen::Vector3d& World::goal() const { return impl_->spec.goal; }
const VehicleLimits& World::vehicle() const { return impl_->spec.vehicle; }
const std::vector<StaticObstacle>& World::static_obstacles() const { return impl_->obstacles; }
const Bvh& World::static_bvh() const { return impl_->bvh; }
std::size_t World::agent_count() const { return impl_->agents.size(); }
const Agent& World::agent(std::size_t i) const { return *impl_->agents.at(i); }

std::vector<AgentState> World::agent_states(double t) const {
  std::vector<AgentState> out;
  out.reserve(impl_->agents.size());
  for (const auto& a : impl_->agents) out.push_back(a->state(t));
  return out;
}

namespace {

// Agents are few; each is skipped unless the ray passes within its bounding sphere.
void cast_agents(const Ray& ray, const std::vector<AgentState>& agents, bool cull, RayHit* best) {
  const double d2 = ray.direction.squaredNorm();
  for (std::size_t i = 0; i < agents.size(); ++i) {
    const AgentState& a = agents[i];
    if (cull) {
      const double radius = a.semi_axes.norm();
      const Eigen::Vector3d oc = a.position - ray.origin;
      const double along = oc.dot(ray.direction);
      const double perp2 = oc.squaredNorm() - along * along / d2;
      if (perp2 > radius * radius * (1.0 + 1e-9) + 1e-12) continue;
      if (along < 0.0 && oc.squaredNorm() > radius * radius * (1.0 + 1e-9) + 1e-12) continue;
    }
    double t;
    if (ShapeKernel::of(a).hit(ray.origin, ray.direction, best->t, &t) && t < best->t) {
      *best = RayHit{RayHit::What::kAgent, static_cast<int>(i), t};
    }
  }
}

}  // namespace

RayHit World::raycast(const Ray& ray, double t_max, const std::vector<AgentState>& agents) const {
  RayHit best{RayHit::What::kNone, -1, t_max};
  double t;
  if (floor() && detail::hit_floor(ray.origin, ray.direction, best.t, &t)) best = {RayHit::What::kFloor, -1, t};
  impl_->bvh.raycast(ray, best.t, [&](int i, double* t_max_now) {
    double th;
    if (impl_->kernels[i].hit(ray.origin, ray.direction, *t_max_now, &th) && th < *t_max_now) {
      *t_max_now = th;
      best = {RayHit::What::kStatic, i, th};
    }
  });
  cast_agents(ray, agents, true, &best);
  return best;
}

RayHit World::raycast_brute_force(const Ray& ray, double t_max, const std::vector<AgentState>& agents) const {
  RayHit best{RayHit::What::kNone, -1, t_max};
  double t;
  if (floor() && detail::hit_floor(ray.origin, ray.direction, best.t, &t)) best = {RayHit::What::kFloor, -1, t};
  for (std::size_t i = 0; i < impl_->kernels.size(); ++i) {
    if (impl_->kernels[i].hit(ray.origin, ray.direction, best.t, &t) && t < best.t)
      best = {RayHit::What::kStatic, static_cast<int>(i), t};
  }
  cast_agents(ray, agents, false, &best);
  return best;
}

double World::static_signed_distance(const Eigen::Vector3d& p, int* nearest) const {
  int item;
  const double d = impl_->bvh.nearest(
      p, [&](int i) { return impl_->obstacles[i].signed_distance(p); }, &item);
  if (nearest) *nearest = item;
  return item < 0 ? std::numeric_limits<double>::infinity() : d;
}

double World::static_signed_distance_brute_force(const Eigen::Vector3d& p, int* nearest) const {
  double best = std::numeric_limits<double>::infinity();
  int item = -1;
  for (std::size_t i = 0; i < impl_->obstacles.size(); ++i) {
    const double d = impl_->obstacles[i].signed_distance(p);
    if (d < best) {
      best = d;
      item = static_cast<int>(i);
    }
  }
  if (nearest) *nearest = item;
  return best;
}

bool World::static_occupied_box(const Aabb& box) const {
  bool hit = false;
  impl_->bvh.overlapping(box, [&](int i) {
    if (!hit && impl_->obstacles[i].overlaps(box)) hit = true;
  });
  return hit;
}

World load_world(const std::string& name_or_path, std::optional<uint32_t> seed) {
  return World(load_scenario(scenario_path(name_or_path)), seed);
}

}  // namespace kestrel::sim
