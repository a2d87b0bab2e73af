// Test helper: a local grid with a wall filling voxels ix in [ix_begin, ix_end), iy in
// [iy_begin, iy_end) at every height, its inflation computed.
#pragma once

#include <Eigen/Core>

#include "kestrel/mapping/local_grid.hpp"

namespace kestrel::planning::test {

inline mapping::LocalGrid wall_grid(const Eigen::Vector3d& origin, const Eigen::Vector3i& size, double inflation_m,
                                    int ix_begin, int ix_end, int iy_begin, int iy_end) {
  mapping::LocalGrid grid(origin, 0.1, size, inflation_m);
  for (int ix = ix_begin; ix < ix_end; ++ix)
    for (int iy = iy_begin; iy < iy_end; ++iy)
      for (int iz = 0; iz < size.z(); ++iz) grid.set_occupied(Eigen::Vector3i(ix, iy, iz), true);
  grid.update_inflation();
  return grid;
}

}  // namespace kestrel::planning::test
