#include "kestrel/sim/truth.hpp"

#include <algorithm>
#include <limits>

namespace kestrel::sim {

SphereClearance sphere_clearance(const World& world, const Eigen::Vector3d& p, double t, double radius_m) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  SphereClearance c;
  c.static_m = world.static_signed_distance(p, &c.static_index) - radius_m;
  c.agents_m = kInf;
  for (std::size_t i = 0; i < world.agent_count(); ++i) {
    const double d = world.agent(i).state(t).signed_distance(p) - radius_m;
    if (d < c.agents_m) {
      c.agents_m = d;
      c.agent_index = static_cast<int>(i);
    }
  }
  c.floor_m = world.floor() ? p.z() - radius_m : kInf;
  c.min_m = std::min(c.static_m, c.agents_m);
  c.in_collision = c.min_m < 0.0;
  return c;
}

std::vector<double> agent_distances(const World& world, const Eigen::Vector3d& p, double t) {
  std::vector<double> out;
  out.reserve(world.agent_count());
  for (std::size_t i = 0; i < world.agent_count(); ++i) out.push_back(world.agent(i).state(t).signed_distance(p));
  return out;
}

}  // namespace kestrel::sim
