#include "kestrel/sim/occupancy.hpp"

#include <algorithm>
#include <cmath>
#include <deque>

#include "kestrel/sim/world.hpp"

namespace kestrel::sim {

namespace {

VoxelGrid make_grid(const Eigen::Vector3d& origin, double resolution, const Eigen::Vector3i& size) {
  VoxelGrid g;
  g.origin_m = origin;
  g.resolution_m = resolution;
  g.size = size.cwiseMax(0);
  g.cells.assign(static_cast<std::size_t>(g.size.x()) * g.size.y() * g.size.z(), 0);
  return g;
}

// Calls f(ix, iy, iz) for the voxels whose cubes meet the box grown by `grow`.
template <class F>
void for_voxels_near(const VoxelGrid& g, const Aabb& box, double grow, F&& f) {
  Eigen::Vector3i lo, hi;
  for (int k = 0; k < 3; ++k) {
    lo[k] = std::max(0, static_cast<int>(std::floor((box.min[k] - grow - g.origin_m[k]) / g.resolution_m)));
    hi[k] = std::min(g.size[k] - 1, static_cast<int>(std::floor((box.max[k] + grow - g.origin_m[k]) / g.resolution_m)));
  }
  for (int z = lo.z(); z <= hi.z(); ++z)
    for (int y = lo.y(); y <= hi.y(); ++y)
      for (int x = lo.x(); x <= hi.x(); ++x) f(x, y, z);
}

}  // namespace

VoxelGrid rasterize_static_overlap(const World& world, const Eigen::Vector3d& origin_m, double resolution_m,
                                   const Eigen::Vector3i& size) {
  VoxelGrid g = make_grid(origin_m, resolution_m, size);
  for (const auto& o : world.static_obstacles()) {
    for_voxels_near(g, o.bounds(), 0.0, [&](int x, int y, int z) {
      uint8_t& cell = g.cells[g.index(x, y, z)];
      if (cell) return;
      Aabb cube;
      cube.min = origin_m + resolution_m * Eigen::Vector3d(x, y, z);
      cube.max = cube.min + Eigen::Vector3d::Constant(resolution_m);
      if (o.overlaps(cube)) cell = 1;
    });
  }
  return g;
}

VoxelGrid rasterize_static_inflated(const World& world, const Eigen::Vector3d& origin_m, double resolution_m,
                                    const Eigen::Vector3i& size, double inflation_m) {
  VoxelGrid g = make_grid(origin_m, resolution_m, size);
  for (const auto& o : world.static_obstacles()) {
    for_voxels_near(g, o.bounds(), std::max(inflation_m, 0.0), [&](int x, int y, int z) {
      uint8_t& cell = g.cells[g.index(x, y, z)];
      if (!cell && o.signed_distance(g.center(x, y, z)) < inflation_m) cell = 1;
    });
  }
  return g;
}

bool reachable(const World& world, const Eigen::Vector3d& start, const Eigen::Vector3d& goal, double radius_m,
               double resolution_m) {
  const Aabb& b = world.bounds();
  const Eigen::Vector3d extent = b.max - b.min;
  Eigen::Vector3i size;
  for (int k = 0; k < 3; ++k) size[k] = std::max(1, static_cast<int>(std::ceil(extent[k] / resolution_m)));
  VoxelGrid g = rasterize_static_inflated(world, b.min, resolution_m, size, radius_m);
  // Centres that bring the sphere through a bound (or the floor, which is the lower z bound or
  // z = 0) are blocked too.
  const double floor_z = world.floor() ? std::max(b.min.z(), 0.0) : b.min.z();
  for (int z = 0; z < size.z(); ++z)
    for (int y = 0; y < size.y(); ++y)
      for (int x = 0; x < size.x(); ++x) {
        const Eigen::Vector3d c = g.center(x, y, z);
        const bool out = (c.array() - radius_m < b.min.array()).any() || (c.array() + radius_m > b.max.array()).any() ||
                         c.z() - radius_m < floor_z;
        if (out) g.cells[g.index(x, y, z)] = 1;
      }
  auto voxel_of = [&](const Eigen::Vector3d& p) {
    Eigen::Vector3i i;
    for (int k = 0; k < 3; ++k)
      i[k] = std::min(size[k] - 1, std::max(0, static_cast<int>(std::floor((p[k] - b.min[k]) / resolution_m))));
    return i;
  };
  const Eigen::Vector3i s = voxel_of(start), t = voxel_of(goal);
  const std::size_t target = g.index(t.x(), t.y(), t.z());
  g.cells[g.index(s.x(), s.y(), s.z())] = 0;
  g.cells[target] = 0;
  // Breadth-first search; visited voxels are marked 2.
  std::deque<Eigen::Vector3i> queue{s};
  g.cells[g.index(s.x(), s.y(), s.z())] = 2;
  const int steps[6][3] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  while (!queue.empty()) {
    const Eigen::Vector3i c = queue.front();
    queue.pop_front();
    if (g.index(c.x(), c.y(), c.z()) == target) return true;
    for (const auto& st : steps) {
      const Eigen::Vector3i n(c.x() + st[0], c.y() + st[1], c.z() + st[2]);
      if ((n.array() < 0).any() || (n.array() >= size.array()).any()) continue;
      uint8_t& cell = g.cells[g.index(n.x(), n.y(), n.z())];
      if (cell) continue;
      cell = 2;
      queue.push_back(n);
    }
  }
  return false;
}

}  // namespace kestrel::sim
