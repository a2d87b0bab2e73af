// World generation: the seed decides everything, the rules of placement hold.
#include "kestrel/sim/world.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "kestrel/common/paths.hpp"
#include "test_worlds.hpp"

using namespace kestrel::sim;
using Eigen::Vector3d;

namespace {

bool same_obstacles(const World& a, const World& b) {
  if (a.static_obstacles().size() != b.static_obstacles().size()) return false;
  for (std::size_t i = 0; i < a.static_obstacles().size(); ++i) {
    const Aabb x = a.static_obstacles()[i].bounds(), y = b.static_obstacles()[i].bounds();
    if (x.min != y.min || x.max != y.max) return false;
  }
  return true;
}

bool same_motion(const World& a, const World& b) {
  if (a.agent_count() != b.agent_count()) return false;
  for (std::size_t i = 0; i < a.agent_count(); ++i)
    for (double t : {0.0, 3.3, 17.0, 41.5})
      if (a.agent(i).state(t).position != b.agent(i).state(t).position) return false;
  return true;
}

}  // namespace

TEST(World, SameSeedSameWorldAndMotionDifferentSeedDifferent) {
  for (const char* name : {"paper_table1", "dense_env1", "accelerating"}) {
    const ScenarioSpec spec = load_scenario(kestrel::scenario_path(name));
    const World a(spec), b(spec), c(spec, spec.seed + 1), d(spec, spec.seed + 1);
    EXPECT_EQ(a.seed(), spec.seed);
    EXPECT_EQ(c.seed(), spec.seed + 1);
    EXPECT_TRUE(same_obstacles(a, b)) << name;
    EXPECT_TRUE(same_motion(a, b)) << name;
    EXPECT_TRUE(same_obstacles(c, d)) << name;
    EXPECT_TRUE(same_motion(c, d)) << name;
    EXPECT_FALSE(same_motion(a, c)) << name;
    if (!spec.random_obstacles.empty()) {
      EXPECT_FALSE(same_obstacles(a, c)) << name;
    }
  }
}

TEST(World, DrawnObstaclesKeepTheirGapsAndClearOfStartGoalAndPatrols) {
  const World w = load_world("crossing");
  const auto& obstacles = w.static_obstacles();
  ASSERT_EQ(obstacles.size(), 40u);
  for (const auto& o : obstacles) {
    const Aabb b = o.bounds();
    EXPECT_GE(b.min.x(), 3.0 - 1e-9);  // inside the region
    EXPECT_LE(b.max.x(), 27.0 + 1e-9);
    EXPECT_DOUBLE_EQ(b.min.z(), 0.0);  // standing on the floor
    // The person's lane at x = 15 (radius 0.3) stays 0.8 m clear: footprint distance >= 1.1.
    for (double y = -7.0; y <= 7.0; y += 0.1) EXPECT_GE(o.signed_distance(Vector3d(15.0, y, b.min.z() + 0.01)), 1.1 - 1e-9);
    EXPECT_GE(o.signed_distance(Vector3d(w.start().x(), w.start().y(), 0.5)), 0.8 - 1e-9);
  }
  // Pairwise gaps of at least min_gap_m = 1 m (checked by sampling each pair's distance).
  for (std::size_t i = 0; i < obstacles.size(); ++i)
    for (std::size_t j = i + 1; j < obstacles.size(); ++j) {
      const Aabb bi = obstacles[i].bounds();
      if (obstacles[j].bounds().distance(0.5 * (bi.min + bi.max)) > 6.0) continue;
      double gap = 1e9;
      for (double x = bi.min.x(); x <= bi.max.x(); x += 0.02)
        for (double y = bi.min.y(); y <= bi.max.y(); y += 0.02) {
          const Vector3d p(x, y, 0.5);
          if (obstacles[i].signed_distance(p) <= 0.0) gap = std::min(gap, obstacles[j].signed_distance(p));
        }
      EXPECT_GE(gap, 1.0 - 0.03) << obstacles[i].key << " / " << obstacles[j].key;
    }
}

TEST(World, DrawnAgentsStartClearOfObstaclesStartAndGoal) {
  const World w = load_world("dense_env1");
  for (std::size_t i = 0; i < w.agent_count(); ++i) {
    const AgentState s = w.agent(i).state(0.0);
    const double r = w.agent(i).spec().footprint_radius();
    EXPECT_GE((s.position.head<2>() - w.start().head<2>()).norm() - r, 2.0 - 1e-9);
    EXPECT_GE((s.position.head<2>() - w.goal().head<2>()).norm() - r, 2.0 - 1e-9);
    EXPECT_GE(w.static_signed_distance(Vector3d(s.position.x(), s.position.y(), 0.5)), r + 0.05 - 1e-9);
    const double speed = s.velocity.norm();
    EXPECT_GE(speed, 0.5 - 1e-9);
    EXPECT_LE(speed, 3.0 + 1e-9);
  }
}

TEST(World, ExplicitObstaclesAndWallsAreWhereTheFileSays) {
  const World w = load_world("corridor_person");
  ASSERT_EQ(w.static_obstacles().size(), 5u);
  const auto& wall = w.static_obstacles()[3];  // walls follow boxes and cylinders
  EXPECT_EQ(wall.key, "static_obstacles.walls[0]");
  EXPECT_NEAR(wall.signed_distance(Vector3d(10, 0, 1)), 1.4, 1e-12);
  EXPECT_NEAR(wall.signed_distance(Vector3d(10, 1.45, 1)), -0.05, 1e-12);
  EXPECT_EQ(w.static_obstacles()[0].key, "static_obstacles.boxes[0]");
  EXPECT_NEAR(w.static_signed_distance(Vector3d(6.0, 0.0, 0.6)), 0.7, 1e-12);  // the cabinet's face at y = 0.7
  EXPECT_TRUE(w.floor());
}
