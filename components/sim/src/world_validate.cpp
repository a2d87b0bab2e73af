// Checks that need the generated world. Each names the key to fix.
#include <algorithm>
#include <sstream>

#include "kestrel/sim/occupancy.hpp"
#include "world_impl.hpp"

namespace kestrel::sim {

namespace {

// The start and goal keep the vehicle radius plus this from every static obstacle.
constexpr double kStartGoalMarginM = 0.1;

void check_point(const World& world, const std::string& key, const Eigen::Vector3d& p) {
  const ScenarioSpec& spec = world.spec();
  const double r = spec.vehicle.radius_m;
  const Aabb& b = world.bounds();
  if ((p.array() - r < b.min.array()).any() || (p.array() + r > b.max.array()).any())
    scenario_error(spec, key, "the vehicle (radius vehicle.radius_m) does not fit inside the bounds there");
  if (world.floor() && p.z() - r < 0.0) scenario_error(spec, key, "the vehicle (radius vehicle.radius_m) is below the floor");
  int nearest = -1;
  const double d = world.static_signed_distance(p, &nearest);
  if (nearest >= 0 && d < r + kStartGoalMarginM) {
    std::ostringstream os;
    os << (d < 0.0 ? "inside" : "too close to") << " static obstacle '" << world.static_obstacles()[nearest].key
       << "': clearance " << d << " m, needs >= vehicle.radius_m + " << kStartGoalMarginM << " = "
       << r + kStartGoalMarginM << " m";
    scenario_error(spec, key, os.str());
  }
}

}  // namespace

void validate_world(const World& world) {
  check_point(world, "start", world.start());
  check_point(world, "goal", world.goal());
  const double r = world.spec().vehicle.radius_m;
  const double resolution = std::min(0.25, std::max(0.1, r));
  if (!reachable(world, world.start(), world.goal(), r, resolution)) {
    std::ostringstream os;
    os << "unreachable from the start for a sphere of radius " << r << " m through the static obstacles (voxel search at "
       << resolution << " m, seed " << world.seed() << ")";
    scenario_error(world.spec(), "goal", os.str());
  }
}

}  // namespace kestrel::sim
