// The static world as voxels, cheaply (per obstacle, not per voxel against every obstacle): for
// ground-truth maps in the mapping benchmarks, and a coarse reachability search used to
// validate scenarios. Index order x fastest, as kestrel_msgs/LocalMap: i = ix + nx (iy + ny iz);
// voxel (ix, iy, iz) is the cube origin + resolution [ix, ix+1) x [iy, iy+1) x [iz, iz+1).
// The floor is not an obstacle here. Pure functions of the world; thread safe.
#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "kestrel/sim/world.hpp"

namespace kestrel::sim {

struct VoxelGrid {
  Eigen::Vector3d origin_m = Eigen::Vector3d::Zero();
  double resolution_m = 0.1;
  Eigen::Vector3i size = Eigen::Vector3i::Zero();
  std::vector<uint8_t> cells;  // 1 occupied, 0 free; size.prod() entries

  std::size_t index(int ix, int iy, int iz) const {
    return static_cast<std::size_t>(ix) + static_cast<std::size_t>(size.x()) * (iy + static_cast<std::size_t>(size.y()) * iz);
  }
  Eigen::Vector3d center(int ix, int iy, int iz) const {
    return origin_m + resolution_m * Eigen::Vector3d(ix + 0.5, iy + 0.5, iz + 0.5);
  }
};

// 1 where the voxel's cube shares a point with a static obstacle (exact cube-solid overlap).
VoxelGrid rasterize_static_overlap(const World& world, const Eigen::Vector3d& origin_m, double resolution_m,
                                   const Eigen::Vector3i& size);
// 1 where the voxel centre is closer than inflation_m to a static obstacle, or inside one
// (signed distance at the centre < inflation_m).
VoxelGrid rasterize_static_inflated(const World& world, const Eigen::Vector3d& origin_m, double resolution_m,
                                    const Eigen::Vector3i& size, double inflation_m);

// Whether a sphere of radius_m can travel from start to goal through the static world inside the
// bounds, above the floor: a 6-connected search over voxel centres of resolution_m whose
// centres keep radius_m from obstacles, bounds and floor. Coarse: gaps narrower than about one
// voxel may be judged either way. The start and goal voxels count as free.
bool reachable(const World& world, const Eigen::Vector3d& start, const Eigen::Vector3d& goal, double radius_m,
               double resolution_m);

}  // namespace kestrel::sim
