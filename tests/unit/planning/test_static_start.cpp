// Leaving the map's inflation a motion starts inside (static_start.hpp), against distances
// worked out by hand on a 0.1 m grid.
#include <gtest/gtest.h>

#include <cmath>

#include "kestrel/planning/static_start.hpp"
#include "wall_grid.hpp"

namespace kestrel::planning {
namespace {

using Eigen::Vector3d;

// Origin (-1, -3, 0), 0.1 m voxels: voxel ix has its centre at x = -0.95 + 0.1 ix. A wall fills
// ix 30..32 (x in [2.0, 2.3)) at every y and z; inflation 0.25 m: ix 28 (centre 1.85, 0.2 m from
// the wall's first centre 2.05) and ix 29 (0.1 m) are inflated, ix 27 (0.3 m) is not.
mapping::LocalGrid wall_grid() {
  return test::wall_grid(Vector3d(-1, -3, 0), Eigen::Vector3i(60, 60, 30), 0.25, 30, 33, 0, 60);
}

TEST(OccupiedClearance, IsTheDistanceToTheNearestOccupiedCentreWithinTheSearchRadius) {
  const mapping::LocalGrid grid = wall_grid();
  EXPECT_NEAR(occupied_clearance(grid, Vector3d(1.85, 0.05, 1.05), 1.0), 0.2, 1e-9);
  // Off the voxel centres: 0.15 m in x and 0.05 m in y to the nearest centre (2.05, 0.05, 1.05).
  EXPECT_NEAR(occupied_clearance(grid, Vector3d(1.9, 0.0, 1.05), 1.0), std::hypot(0.15, 0.05), 1e-9);
  // Nothing within 0.5 m of x = 1.0: the search radius comes back.
  EXPECT_EQ(occupied_clearance(grid, Vector3d(1.0, 0.05, 1.05), 0.5), 0.5);
}

TEST(StaticStart, AllowsLeavingNeverDeeperOnlyForALimitedTime) {
  const mapping::LocalGrid grid = wall_grid();
  const StaticStart s(&grid, Vector3d(1.85, 0.05, 1.05), 10.0);
  ASSERT_TRUE(s.leaving());
  EXPECT_NEAR(s.start_clearance_m(), 0.2, 1e-9);
  EXPECT_TRUE(s.allows(Vector3d(1.85, 0.55, 1.05), 10.5));   // along the wall, as far from it
  EXPECT_FALSE(s.allows(Vector3d(1.95, 0.05, 1.05), 10.1));  // deeper: 0.1 m from it
  EXPECT_FALSE(s.allows(Vector3d(2.05, 0.05, 1.05), 10.1));  // in the wall
  EXPECT_FALSE(s.allows(Vector3d(1.85, 0.55, 1.05), 10.0 + StaticStart::kLeaveWithinS + 0.01));  // too late
  StaticStart out = s;
  out.left();
  EXPECT_FALSE(out.allows(Vector3d(1.85, 0.55, 1.05), 10.5));  // once out, the inflation blocks again
  // A start outside the inflation, in the wall itself, or without a grid leaves nothing.
  EXPECT_FALSE(StaticStart(&grid, Vector3d(1.75, 0.05, 1.05), 10.0).leaving());
  EXPECT_FALSE(StaticStart(&grid, Vector3d(2.05, 0.05, 1.05), 10.0).leaving());
  EXPECT_FALSE(StaticStart(nullptr, Vector3d(1.85, 0.05, 1.05), 10.0).leaving());
}

}  // namespace
}  // namespace kestrel::planning
