// The world of kestrel-test-planner-poke and kestrel-bench-goal-latency: a 10 x 10 x 3 m local
// map (0.1 m voxels, all observed, origin (-5, -5, 0)) with a wall at x in [2, 2.3], |y| < 2,
// inflated by 0.3 m. A vehicle at (0, 0, 1) must go around the wall to reach anything behind it.
#pragma once

#include <cmath>

#include "kestrel/mapping/local_grid.hpp"

namespace kestrel::test {

inline mapping::LocalGrid wall_grid() {
  mapping::LocalGrid g(Eigen::Vector3d(-5, -5, 0), 0.1, Eigen::Vector3i(100, 100, 30), 0.3);
  for (int ix = 0; ix < 100; ++ix)
    for (int iy = 0; iy < 100; ++iy)
      for (int iz = 0; iz < 30; ++iz) {
        const Eigen::Vector3d c = g.center_of(Eigen::Vector3i(ix, iy, iz));
        g.set_unknown(Eigen::Vector3i(ix, iy, iz), false);
        if (c.x() > 2.0 && c.x() < 2.3 && std::abs(c.y()) < 2.0) g.set_occupied(Eigen::Vector3i(ix, iy, iz), true);
      }
  g.update_inflation();
  return g;
}

}  // namespace kestrel::test
