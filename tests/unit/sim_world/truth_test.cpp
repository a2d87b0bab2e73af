// Ground-truth clearance and collision of the vehicle sphere, and the voxel rasterisation and
// reachability search against brute force.
#include "kestrel/sim/truth.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "kestrel/sim/occupancy.hpp"
#include "test_worlds.hpp"

using namespace kestrel::sim;
using Eigen::Vector3d;

namespace {

World box_and_walker() {
  // A box with faces at x = 4 and 6, y = 4 and 6, up to z = 2; a walker (semi-axes 0.3, 0.3,
  // 0.9) from (2, 8) at 1 m/s along +x.
  return World(tw::spec_of(tw::yaml_of(
      "static_obstacles:\n  boxes:\n    - {center: [5, 5, 1], size: [2, 2, 2]}\n"
      "agents:\n  explicit:\n    - {shape: ellipsoid, size: [0.6, 0.6, 1.8], motion: constant_velocity, start: [2, 8], "
      "velocity_mps: [1, 0]}\n")));
}

}  // namespace

TEST(Truth, SphereClearanceToObstacleAgentAndFloorHandComputed) {
  const World w = box_and_walker();
  // At (3, 5, 1): 1 m from the face x = 4, 0.8 with the 0.2 m sphere.
  SphereClearance c = sphere_clearance(w, Vector3d(3, 5, 1), 0.0);
  EXPECT_NEAR(c.static_m, 0.8, 1e-12);
  EXPECT_EQ(c.static_index, 0);
  EXPECT_NEAR(c.floor_m, 0.8, 1e-12);
  // The walker's centre at t = 2 is (4, 8, 0.9): from (4, 6.5, 0.9) its surface is 1.5 - 0.3 away.
  c = sphere_clearance(w, Vector3d(4, 6.5, 0.9), 2.0);
  EXPECT_NEAR(c.agents_m, 1.2 - 0.2, 1e-9);
  EXPECT_EQ(c.agent_index, 0);
  EXPECT_NEAR(c.static_m, 0.5 - 0.2, 1e-12);
  EXPECT_NEAR(c.min_m, 0.3, 1e-12);
  EXPECT_FALSE(c.in_collision);
  // 0.1 m from the walker's side: the sphere overlaps it.
  c = sphere_clearance(w, Vector3d(4, 8.4, 0.9), 2.0, 0.2);
  EXPECT_NEAR(c.agents_m, -0.1, 1e-9);
  EXPECT_TRUE(c.in_collision);
  // Inside the box.
  c = sphere_clearance(w, Vector3d(5, 5, 1), 0.0);
  EXPECT_NEAR(c.static_m, -1.2, 1e-12);
  EXPECT_TRUE(c.in_collision);
  // The floor is reported, never a collision.
  c = sphere_clearance(w, Vector3d(1, 1, 0.1), 0.0);
  EXPECT_NEAR(c.floor_m, -0.1, 1e-12);
  EXPECT_FALSE(c.in_collision);
  const auto d = agent_distances(w, Vector3d(4, 6.5, 0.9), 2.0);
  ASSERT_EQ(d.size(), 1u);
  EXPECT_NEAR(d[0], 1.2, 1e-9);
}

TEST(Truth, VoxelRasterisationEqualsPerVoxelBruteForce) {
  tw::Base b;
  b.bounds = "{min: [0, 0, 0], max: [12, 12, 3]}";
  b.goal = "[11, 11, 1]";
  const World w(tw::spec_of(tw::yaml_of(
      "static_obstacles:\n  random:\n"
      "    - {shape: box, count: 25, size_min: [0.2, 0.2, 0.5], size_max: [1.5, 1.5, 3.0], random_yaw: true}\n"
      "    - {shape: cylinder, count: 25, radius_m: [0.1, 0.5], height_m: [0.5, 3.0]}\n", b)));
  const Vector3d origin(-0.37, -0.21, -0.1);
  const double res = 0.15;
  const Eigen::Vector3i size(85, 84, 22);
  const VoxelGrid overlap = rasterize_static_overlap(w, origin, res, size);
  const VoxelGrid inflated = rasterize_static_inflated(w, origin, res, size, 0.3);
  long occupied = 0, grown = 0;
  for (int z = 0; z < size.z(); ++z)
    for (int y = 0; y < size.y(); ++y)
      for (int x = 0; x < size.x(); ++x) {
        Aabb cube;
        cube.min = origin + res * Vector3d(x, y, z);
        cube.max = cube.min + Vector3d::Constant(res);
        const bool o = w.static_occupied_box(cube);
        const bool g = w.static_signed_distance_brute_force(overlap.center(x, y, z)) < 0.3;
        ASSERT_EQ(overlap.cells[overlap.index(x, y, z)], o) << x << " " << y << " " << z;
        ASSERT_EQ(inflated.cells[inflated.index(x, y, z)], g) << x << " " << y << " " << z;
        occupied += o;
        grown += g;
      }
  EXPECT_GT(occupied, 2000);
  EXPECT_GT(grown, occupied);
}
