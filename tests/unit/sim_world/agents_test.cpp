// Agent motion against times and positions worked out by hand: bounces at the bounds and off
// obstacles, waypoint patrols, stop-and-go, random acceleration limits, determinism.
#include "kestrel/sim/agents.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "kestrel/sim/world.hpp"
#include "test_worlds.hpp"

using namespace kestrel::sim;
using Eigen::Vector2d;
using Eigen::Vector3d;

namespace {

// A 10 x 10 m arena from the origin, with the given obstacles.
AgentArena arena(const std::vector<StaticObstacle>& obstacles = {}) {
  return AgentArena(Vector2d(0, 0), Vector2d(10, 10), obstacles);
}

AgentSpec walker(Vector2d start, Motion motion, Vector3d size = Vector3d(0.6, 0.6, 1.8)) {
  AgentSpec s;
  s.shape = AgentShape::kEllipsoid;
  s.size_m = size;
  s.start_xy = start;
  s.motion = std::move(motion);
  return s;
}

void expect_state(const Agent& a, double t, Vector2d p, Vector2d v, double tol = 1e-9) {
  const AgentState s = a.state(t);
  EXPECT_NEAR(s.position.x(), p.x(), tol) << "t = " << t;
  EXPECT_NEAR(s.position.y(), p.y(), tol) << "t = " << t;
  EXPECT_NEAR(s.velocity.x(), v.x(), tol) << "t = " << t;
  EXPECT_NEAR(s.velocity.y(), v.y(), tol) << "t = " << t;
}

}  // namespace

TEST(Agents, ConstantVelocityReversesAtTheBoundsWhenItsFootprintTouches) {
  // Radius 0.3 from (5, 5) at +1 m/s in x: touches x = 9.7 at t = 4.7, back at 0.3 at t = 14.1.
  const Agent a(walker({5, 5}, ConstantVelocityMotion{{1, 0}}), arena());
  expect_state(a, 2.0, {7, 5}, {1, 0});
  expect_state(a, 6.0, {8.4, 5}, {-1, 0});
  expect_state(a, 15.0, {1.2, 5}, {1, 0});
  expect_state(a, 4.7 + 9.4 * 3 + 1.0, {1.3, 5}, {1, 0});  // three crossings later, outbound again
  EXPECT_NEAR(a.state(0.0).position.z(), 0.9, 1e-12);           // standing on the floor
  // Diagonal (1, 2): meets y = 9.7 at t = 2.35 (x = 7.35), then x = 9.7 at t = 4.7 (y = 5.0).
  const Agent d(walker({5, 5}, ConstantVelocityMotion{{1, 2}}), arena());
  expect_state(d, 2.35, {7.35, 9.7}, {1, -2});
  expect_state(d, 3.35, {8.35, 7.7}, {1, -2});
  expect_state(d, 5.7, {8.7, 3.0}, {-1, -2});
}

TEST(Agents, BouncesOffStaticFootprintsHeadOnAndObliquely) {
  // A post of radius 0.5 at (8, 5): the walker (radius 0.3) touches at x = 7.2, t = 2.2.
  const auto post = StaticObstacle::make_cylinder(Cylinder{{8, 5}, 0.5, 0.0, 3.0}, "post");
  const Agent head_on(walker({5, 5}, ConstantVelocityMotion{{1, 0}}), arena({post}));
  expect_state(head_on, 3.0, {6.4, 5}, {-1, 0});
  // A box with its face at x = 7.5 gives the same contact.
  const auto crate = StaticObstacle::make_box(Box{{8, 5, 1}, {0.5, 0.5, 1}, 0.0}, "crate");
  const Agent off_box(walker({5, 5}, ConstantVelocityMotion{{1, 0}}), arena({crate}));
  expect_state(off_box, 3.0, {6.4, 5}, {-1, 0});
  // Offset by 0.4: contact where |p - c| = 0.8, x = 8 - sqrt(0.48), t = 3 - sqrt(0.48); the normal
  // n = (-sqrt(0.48), 0.4) / 0.8 reflects (1, 0) into (1 - 2 n_x^2, -2 n_x n_y) = (-0.5, 0.866).
  const Agent oblique(walker({5, 5.4}, ConstantVelocityMotion{{1, 0}}), arena({post}));
  const double tc = 3.0 - std::sqrt(0.48);
  const Vector2d vc(1.0 - 2.0 * 0.48 / 0.64, 2.0 * std::sqrt(0.48) * 0.4 / 0.64);
  expect_state(oblique, 3.0, Vector2d(8 - std::sqrt(0.48), 5.4) + vc * (3.0 - tc), vc, 1e-9);
  EXPECT_NEAR(vc.norm(), 1.0, 1e-12);
  // An overhead box (from z = 2 m) does not stop a 1.8 m person walking under it.
  const auto beam = StaticObstacle::make_box(Box{{8, 5, 2.5}, {0.5, 0.5, 0.5}, 0.0}, "beam");
  const Agent under(walker({5, 5}, ConstantVelocityMotion{{1, 0}}), arena({beam}));
  expect_state(under, 3.0, {8, 5}, {1, 0});
}

TEST(Agents, WaypointPatrolTimingBackAndForthAndCyclic) {
  // (0.5, 0.5) -> (4.5, 0.5) -> (4.5, 3.5) at 2 m/s with 1 s dwell, back and forth:
  // leg 2 s, dwell to 3, leg 1.5 s to 4.5, dwell to 5.5, back to (4.5, 0.5) at 7, dwell to 8,
  // to (0.5, 0.5) at 10, dwell to 11, out again.
  WaypointMotion m;
  m.waypoints = {{0.5, 0.5}, {4.5, 0.5}, {4.5, 3.5}};
  m.speed_mps = 2.0;
  m.dwell_s = 1.0;
  const Agent a(walker({0, 0}, m), arena());
  expect_state(a, 1.0, {2.5, 0.5}, {2, 0});
  expect_state(a, 2.5, {4.5, 0.5}, {0, 0});
  expect_state(a, 3.75, {4.5, 2.0}, {0, 2});
  expect_state(a, 6.25, {4.5, 2.0}, {0, -2});
  expect_state(a, 9.0, {2.5, 0.5}, {-2, 0});
  expect_state(a, 12.0, {2.5, 0.5}, {2, 0});
  // Cyclic without dwell: the closing leg (4.5, 3.5) -> (0.5, 0.5) is 5 m, so a lap takes 6 s.
  m.cyclic = true;
  m.dwell_s = 0.0;
  const Agent c(walker({0, 0}, m), arena());
  expect_state(c, 4.75, {2.5, 2.0}, {-1.6, -1.2});
  expect_state(c, 6.0 + 1.0, {2.5, 0.5}, {2, 0});
}

TEST(Agents, StopAndGoWalksStandsAndResumesOnSchedule) {
  // Walk 3 s, stand 2 s, from (2, 5) at 1 m/s: walking [0, 3), [5, 8); standing [3, 5), [8, 10).
  StopAndGoMotion m;
  m.velocity_mps = {1, 0};
  m.go_s = 3.0;
  m.stop_s = 2.0;
  const Agent a(walker({2, 5}, m), arena());
  expect_state(a, 1.5, {3.5, 5}, {1, 0});
  expect_state(a, 4.0, {5, 5}, {0, 0});
  expect_state(a, 5.5, {5.5, 5}, {1, 0});
  expect_state(a, 9.0, {8, 5}, {0, 0});
  expect_state(a, 10.5, {8.5, 5}, {1, 0});
  // Phase 1 s: 2 s of walking left, standing [2, 4), walking [4, 7).
  m.phase_s = 1.0;
  const Agent b(walker({2, 5}, m), arena());
  expect_state(b, 3.0, {4, 5}, {0, 0});
  expect_state(b, 5.0, {5, 5}, {1, 0});
  // Phase inside the standstill (4 s): stands 1 s, then walks.
  m.phase_s = 4.0;
  const Agent c(walker({2, 5}, m), arena());
  expect_state(c, 0.5, {2, 5}, {0, 0});
  expect_state(c, 2.0, {3, 5}, {1, 0});
  // A bounce during a walk is kept through the standstill: from (9, 5) it reverses at t = 0.7.
  m.phase_s = 0.0;
  const Agent d(walker({9, 5}, m), arena());
  expect_state(d, 4.0, {7.4, 5}, {0, 0});
  expect_state(d, 6.0, {6.4, 5}, {-1, 0});
}

TEST(Agents, RandomAccelerationKeepsItsLimitsAndBounces) {
  RandomAccelerationMotion m;
  m.initial_velocity_mps = {1, 0};
  m.accel_min_mps2 = 1.0;
  m.accel_max_mps2 = 5.0;
  m.speed_min_mps = 0.3;
  m.speed_max_mps = 3.0;
  m.segment_s = 0.5;
  m.seed = 42;
  const Agent a(walker({5, 5}, m), arena());
  int accelerated = 0;
  for (int k = 0; k < 120; ++k) {  // 60 s of segments
    // Mid-segment acceleration from the exact velocity (central difference is exact for a
    // constant acceleration unless a bounce falls inside the window).
    const double t = 0.5 * k + 0.25, h = 0.01;
    const Vector3d dv = a.state(t + h).velocity - a.state(t - h).velocity;
    const double speed_before = a.state(t - h).velocity.norm(), speed_after = a.state(t + h).velocity.norm();
    if (std::abs(speed_before - speed_after) < 1.0 && dv.norm() / (2 * h) > 1e-9) {
      const double acc = dv.norm() / (2 * h);
      if (acc < 5.0 + 1e-6) {
        EXPECT_GE(acc, 1.0 - 1e-6) << t;
        ++accelerated;
      }
    }
    for (double s = 0.5 * k; s < 0.5 * (k + 1); s += 0.05) {
      const AgentState st = a.state(s);
      EXPECT_GE(st.velocity.norm(), 0.3 - 1e-9) << s;
      EXPECT_LE(st.velocity.norm(), 3.0 + 1e-9) << s;
      EXPECT_GE(st.position.x(), 0.3 - 1e-9);
      EXPECT_LE(st.position.x(), 9.7 + 1e-9);
      EXPECT_GE(st.position.y(), 0.3 - 1e-9);
      EXPECT_LE(st.position.y(), 9.7 + 1e-9);
    }
  }
  EXPECT_GT(accelerated + a.accel_fallbacks(), 100);
  EXPECT_GT(accelerated, 80);  // most segments found a feasible acceleration
  // The velocity is the derivative of the position.
  const double t = 17.3, h = 1e-6;
  const Vector3d fd = (a.state(t + h).position - a.state(t - h).position) / (2 * h);
  EXPECT_NEAR((fd - a.state(t).velocity).norm(), 0.0, 1e-6);
}

TEST(Agents, MotionDependsOnTheSpecAloneNotOnTheOrderOfQueries) {
  RandomAccelerationMotion m;
  m.initial_velocity_mps = {1, 0.5};
  m.seed = 9;
  const auto post = StaticObstacle::make_cylinder(Cylinder{{6, 6}, 1.0, 0.0, 3.0}, "post");
  const Agent jump(walker({2, 2}, m), arena({post}));
  const Agent walk(walker({2, 2}, m), arena({post}));
  const AgentState far = jump.state(80.0);  // first query far ahead
  for (double t = 0.0; t < 80.0; t += 0.37) walk.state(t);
  const AgentState same = walk.state(80.0);
  EXPECT_EQ(far.position, same.position);
  EXPECT_EQ(far.velocity, same.velocity);
  m.seed = 10;
  const Agent other(walker({2, 2}, m), arena({post}));
  EXPECT_GT((other.state(80.0).position - far.position).norm(), 1e-3);
}

TEST(Agents, NeverEnterObstaclesOrLeaveTheBoundsInTheDenseScenarios) {
  for (const char* name : {"dense_env1", "paper_table1", "dense_corridor"}) {
    const World world = load_world(name);
    const AgentArena plan(world.bounds().min.head<2>(), world.bounds().max.head<2>(), world.static_obstacles());
    double worst = 1e9;
    for (std::size_t i = 0; i < world.agent_count(); ++i) {
      const AgentSpec& s = world.agent(i).spec();
      for (double t = 0.0; t <= 30.0; t += 0.02) {
        const AgentState st = world.agent(i).state(t);
        worst = std::min(worst, plan.clearance(st.position.head<2>(), s.footprint_radius(), s.size_m.z()));
      }
    }
    // Contacts are found to ~1e-12 s; a graze missed between 2 cm samples is < 0.2 mm deep.
    EXPECT_GT(worst, -2e-4) << name;
  }
}

TEST(Agents, StateGivesExtentAndPlannerEllipsoid) {
  AgentSpec s = walker({5, 5}, ConstantVelocityMotion{{0.5, 0}}, Vector3d(0.5, 0.5, 1.7));
  s.shape = AgentShape::kCylinder;
  const Agent a(s, arena());
  const AgentState st = a.state(2.0);
  EXPECT_EQ(st.semi_axes, Vector3d(0.25, 0.25, 0.85));
  EXPECT_NEAR(st.signed_distance(Vector3d(7.0, 5.0, 0.85)), 0.75, 1e-12);  // centre (6, 5)
  const auto e = st.moving_ellipsoid(2.0);
  // The containing ellipsoid holds the cylinder's rim: r^2/A^2 + h^2/C^2 = 1/1.5 + 1/3 = 1.
  EXPECT_NEAR(e.mahalanobis_sq(Vector3d(6.25, 5.0, 1.7), 2.0), 1.0, 1e-12);
  EXPECT_NEAR((e.center_at(3.0) - Vector3d(6.5, 5.0, 0.85)).norm(), 0.0, 1e-12);
}
