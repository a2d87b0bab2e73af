// Test helpers: full-height walls (or pillars) in a local grid: voxels ix in [ix_begin, ix_end),
// iy in [iy_begin, iy_end) at every height, the inflation recomputed.
#pragma once

#include <Eigen/Core>

#include "kestrel/mapping/local_grid.hpp"

namespace kestrel::planning::test {

inline void add_wall(mapping::LocalGrid& grid, int ix_begin, int ix_end, int iy_begin, int iy_end) {
  for (int ix = ix_begin; ix < ix_end; ++ix)
    for (int iy = iy_begin; iy < iy_end; ++iy)
      for (int iz = 0; iz < grid.size().z(); ++iz) grid.set_occupied(Eigen::Vector3i(ix, iy, iz), true);
  grid.update_inflation();
}

// A new grid at 0.1 m with one such wall.
inline mapping::LocalGrid wall_grid(const Eigen::Vector3d& origin, const Eigen::Vector3i& size, double inflation_m,
                                    int ix_begin, int ix_end, int iy_begin, int iy_end) {
  mapping::LocalGrid grid(origin, 0.1, size, inflation_m);
  add_wall(grid, ix_begin, ix_end, iy_begin, iy_end);
  return grid;
}

}  // namespace kestrel::planning::test
