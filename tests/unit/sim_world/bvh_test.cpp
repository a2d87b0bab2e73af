// The BVH paths (ray cast, distance, overlap, frustum) against brute force over every primitive.
#include "kestrel/sim/bvh.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <set>

#include "kestrel/sim/world.hpp"
#include "test_worlds.hpp"

using namespace kestrel::sim;
using Eigen::Vector3d;

namespace {

// 250 static obstacles of every kind (some overhead) and 50 agents in a 20 x 20 x 3 m world.
const char* kClutter = R"(
static_obstacles:
  boxes:
    - {center: [10, 10, 2.7], size: [3, 2, 0.4], yaw_deg: 20}
  random:
    - {shape: box, count: 150, size_min: [0.2, 0.2, 0.3], size_max: [1.5, 1.5, 3.0], random_yaw: true, keep_clear_m: 0.5}
    - {shape: cylinder, count: 100, radius_m: [0.1, 0.6], height_m: [0.5, 3.0], keep_clear_m: 0.5}
agents:
  random:
    - {count: 30, shape: ellipsoid, size: [0.6, 0.6, 1.8], motion: constant_velocity, speed_mps: [0.5, 2.0]}
    - {count: 20, shape: cylinder, size: [0.5, 0.5, 1.7], motion: constant_velocity, speed_mps: [0.5, 2.0]}
)";

tw::Base clutter_base() {
  tw::Base b;
  b.bounds = "{min: [0, 0, 0], max: [20, 20, 3]}";
  b.start = "[0.5, 0.5, 1]";
  b.goal = "[19.5, 19.5, 1]";
  return b;
}

}  // namespace

TEST(Bvh, WorldRaycastEqualsBruteForceOnRandomRays) {
  const World world(tw::spec_of(tw::yaml_of(kClutter, clutter_base())));
  ASSERT_EQ(world.static_obstacles().size(), 251u);
  ASSERT_EQ(world.agent_count(), 50u);
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> x(-2.0, 22.0), z(-0.5, 3.5), unit(-1.0, 1.0), scale(0.5, 2.0),
      tmax(0.5, 30.0), time(0.0, 10.0);
  int hits[4] = {0, 0, 0, 0};
  for (int i = 0; i < 20000; ++i) {
    Vector3d d(unit(rng), unit(rng), 0.5 * unit(rng));
    if (d.norm() < 1e-3) continue;
    const Ray ray{Vector3d(x(rng), x(rng), z(rng)), d.normalized() * scale(rng)};
    const double t_max = tmax(rng);
    const auto agents = world.agent_states(time(rng));
    const RayHit fast = world.raycast(ray, t_max, agents);
    const RayHit slow = world.raycast_brute_force(ray, t_max, agents);
    ASSERT_EQ(fast.t, slow.t) << "ray " << i;  // bit-identical: same kernels, only the culling differs
    ASSERT_EQ(fast.what, slow.what) << "ray " << i;
    ++hits[static_cast<int>(slow.what)];
  }
  // The test means something only if every kind of surface was hit many times.
  EXPECT_GT(hits[static_cast<int>(RayHit::What::kStatic)], 4000);
  EXPECT_GT(hits[static_cast<int>(RayHit::What::kAgent)], 300);
  EXPECT_GT(hits[static_cast<int>(RayHit::What::kFloor)], 1000);
  EXPECT_GT(hits[static_cast<int>(RayHit::What::kNone)], 1000);
}

TEST(Bvh, StaticDistanceAndOverlapEqualBruteForce) {
  const World world(tw::spec_of(tw::yaml_of(kClutter, clutter_base())));
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> x(-2.0, 22.0), z(-0.5, 3.5), half(0.01, 1.0);
  int inside = 0;
  for (int i = 0; i < 5000; ++i) {
    const Vector3d p(x(rng), x(rng), z(rng));
    int fast_i, slow_i;
    const double fast = world.static_signed_distance(p, &fast_i);
    const double slow = world.static_signed_distance_brute_force(p, &slow_i);
    if (slow >= 0.0) {
      ASSERT_EQ(fast, slow) << i;
    } else {  // inside: the depth in one containing obstacle, never deeper than the deepest
      ++inside;
      ASSERT_LT(fast, 0.0);
      ASSERT_GE(fast, slow);
    }
    Aabb box;
    const Vector3d h(half(rng), half(rng), half(rng));
    box.min = p - h;
    box.max = p + h;
    bool brute = false;
    for (const auto& o : world.static_obstacles()) brute = brute || o.overlaps(box);
    ASSERT_EQ(world.static_occupied_box(box), brute) << i;
  }
  EXPECT_GT(inside, 100);
}

TEST(Bvh, FrustumAndNearestQueriesVisitExactlyWhatBruteForceFinds) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> c(-50.0, 50.0), e(0.01, 3.0), unit(-1.0, 1.0);
  std::vector<Aabb> boxes(2000);
  for (auto& b : boxes) {
    const Vector3d center(c(rng), c(rng), c(rng)), h(e(rng), e(rng), e(rng));
    b.min = center - h;
    b.max = center + h;
  }
  const Bvh bvh(boxes);
  for (int trial = 0; trial < 50; ++trial) {
    std::vector<Eigen::Vector4d> planes;
    for (int k = 0; k < 5; ++k) {
      const Vector3d n = Vector3d(unit(rng), unit(rng), unit(rng)).normalized();
      planes.emplace_back(n.x(), n.y(), n.z(), 20.0 * unit(rng));
    }
    std::set<int> visited;
    bvh.inside_planes(planes, [&](int i) { visited.insert(i); });
    std::set<int> expected;
    for (int i = 0; i < static_cast<int>(boxes.size()); ++i) {
      bool out = false;
      for (const auto& pl : planes) {
        double best = -1e300;  // the corner farthest along the normal
        for (int k = 0; k < 8; ++k) {
          const Vector3d q((k & 1) ? boxes[i].max.x() : boxes[i].min.x(), (k & 2) ? boxes[i].max.y() : boxes[i].min.y(),
                           (k & 4) ? boxes[i].max.z() : boxes[i].min.z());
          best = std::max(best, pl.head<3>().dot(q) + pl.w());
        }
        out = out || best < 0.0;
      }
      if (!out) expected.insert(i);
    }
    ASSERT_EQ(visited, expected) << trial;

    const Vector3d p(c(rng), c(rng), c(rng));
    int item;
    const double d = bvh.nearest(p, [&](int i) { return boxes[i].distance(p); }, &item);
    double brute = 1e300;
    for (const auto& b : boxes) brute = std::min(brute, b.distance(p));
    ASSERT_EQ(d, brute);
    ASSERT_EQ(boxes[item].distance(p), brute);

    Aabb q;
    q.min = p - Vector3d::Constant(5.0);
    q.max = p + Vector3d::Constant(5.0);
    std::set<int> over, over_expected;
    bvh.overlapping(q, [&](int i) { over.insert(i); });
    for (int i = 0; i < static_cast<int>(boxes.size()); ++i)
      if (boxes[i].overlaps(q)) over_expected.insert(i);
    ASSERT_EQ(over, over_expected);
  }
  EXPECT_LT(bvh.node_count(), 2 * boxes.size());
}
