// Constant-velocity prediction of moving ellipsoids, with the map-bounds rules (a walker stops at
// the walls, keeping its body radius, and may turn there at its speed; or turns back there,
// mirrored), the growth term, the candidate filter and the evasive brake that uses them.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "kestrel/planning/brake.hpp"
#include "kestrel/planning/predicted_obstacles.hpp"
#include "moving_sphere.hpp"

namespace kestrel::planning {
namespace {

using Eigen::Vector3d;

using test::sphere;

TEST(PredictedObstacles, ConstantVelocityAndTheEllipsoidMetric) {
  MovingEllipsoid e = sphere(Vector3d(1, 2, 1), Vector3d(1, 0, 0), 0.5, 10.0);
  e.semi_axes = Vector3d(1.0, 0.5, 2.0);
  const PredictedObstacles obs({e}, 0.0);
  EXPECT_LT((obs[0].center_at(12.0) - Vector3d(3, 2, 1)).norm(), 1e-12);
  // (0.5/1)^2 + (0.25/0.5)^2 = 0.5 at t = 12 s from the centre (3, 2, 1).
  EXPECT_NEAR(obs.mahalanobis_sq(0, Vector3d(3.5, 2.25, 1), 12.0), 0.5, 1e-12);
  EXPECT_TRUE(obs.collides(Vector3d(3.5, 2.25, 1), 12.0));
  EXPECT_FALSE(obs.collides(Vector3d(3.5, 2.25, 1), 10.0));
  // Extra clearance on every axis: 0.5 / 1.5 along x alone.
  const PredictedObstacles grown({e}, 0.5);
  EXPECT_NEAR(grown.mahalanobis_sq(0, Vector3d(3.75, 2, 1), 12.0), 0.25, 1e-12);
  // Beyond the horizon nothing collides.
  const PredictedObstacles short_horizon({e}, 0.0, 11.0);
  EXPECT_FALSE(short_horizon.collides(Vector3d(3, 2, 1), 12.0));
  // Linear growth of the semi-axes with prediction time.
  const PredictedObstacles uncertain({e}, 0.0, 1e9, 0.25);
  EXPECT_NEAR(uncertain[0].axes_at(12.0).x(), 1.5, 1e-12);
}

TEST(PredictedObstacles, WalkersStopAtTheBoundsKeepingTheirBodyRadiusAndMayTurnThere) {
  // A walker of body radius 0.3 (inflated by 0.35 to 0.65) heads for the wall x = 10 at 2 m/s.
  const std::vector<MovingEllipsoid> walker = {sphere(Vector3d(8, 0, 0.9), Vector3d(2, 0, 0), 0.65, 0.0)};
  const PredictedObstacles obs(walker, 0.0, 1e9, 0.0, PredictionBounds{Vector3d(-10, -10, 0), Vector3d(10, 10, 3), 0.35});
  // Its centre reaches x = 9.7 at t = 0.85 s and stays there.
  EXPECT_NEAR(obs[0].bound_time, 0.85, 1e-12);
  EXPECT_NEAR(obs[0].center_at(0.5).x(), 9.0, 1e-12);
  EXPECT_NEAR(obs[0].center_at(3.0).x(), 9.7, 1e-12);
  // From then on it may come back at its speed: the semi-axes grow by 2 m per second.
  EXPECT_NEAR(obs[0].radius_at(0.5), 0.65, 1e-12);
  EXPECT_NEAR(obs[0].radius_at(1.35), 0.65 + 1.0, 1e-12);
  // So a point 1.2 m beside the wall spot is unsafe 0.5 s after the walker arrives, not before
  // (when the walker passes it at 1.39 m).
  EXPECT_FALSE(obs.collides(Vector3d(9.7, 1.2, 0.9), 0.5));
  EXPECT_TRUE(obs.collides(Vector3d(9.7, 1.2, 0.9), 1.35));
  // Without bounds the prediction walks through the wall.
  const PredictedObstacles free_walk(walker, 0.0);
  EXPECT_NEAR(free_walk[0].center_at(3.0).x(), 14.0, 1e-12);
  EXPECT_FALSE(free_walk.collides(Vector3d(9.7, 1.2, 0.9), 1.35));
}

TEST(PredictedObstacles, GrowthAtTheBoundsIsCapped) {
  // The walker above, its growth at the wall capped at 0.5 m: 2 m/s for 0.15 s is 0.3 m, then 0.5.
  const std::vector<MovingEllipsoid> walker = {sphere(Vector3d(8, 0, 0.9), Vector3d(2, 0, 0), 0.65, 0.0)};
  const PredictedObstacles obs(walker, 0.0, 1e9, 0.0, PredictionBounds{Vector3d(-10, -10, 0), Vector3d(10, 10, 3), 0.35, 0.5});
  EXPECT_NEAR(obs[0].radius_at(0.5), 0.65, 1e-12);
  EXPECT_NEAR(obs[0].radius_at(1.0), 0.65 + 0.3, 1e-12);
  EXPECT_NEAR(obs[0].radius_at(1.35), 0.65 + 0.5, 1e-12);
  EXPECT_NEAR(obs[0].radius_at(30.0), 0.65 + 0.5, 1e-12);
  // 1.2 m beside the wall spot stays outside (1.15 m) however long the walker stands there.
  EXPECT_FALSE(obs.collides(Vector3d(9.7, 1.2, 0.9), 30.0));
  EXPECT_TRUE(obs.collides(Vector3d(9.7, 1.1, 0.9), 30.0));
}

TEST(PredictedObstacles, ReflectedWalkersTurnBackAtTheBoundsMirrored) {
  // The walker above (body 0.3: centre within x in [-9.7, 9.7]) turning back instead of stopping,
  // no growth at the wall: at x = 9.7 at t = 0.85 s, then back at 2 m/s.
  const std::vector<MovingEllipsoid> walker = {sphere(Vector3d(8, 0, 0.9), Vector3d(2, 0, 0), 0.65, 0.0)};
  const PredictionBounds room{Vector3d(-10, -10, 0), Vector3d(10, 10, 3), 0.35, 0.0, true};
  const PredictedObstacles obs(walker, 0.0, 1e9, 0.0, room);
  EXPECT_NEAR(obs[0].bound_time, 0.85, 1e-12);
  EXPECT_NEAR(obs[0].center_at(0.5).x(), 9.0, 1e-12);
  EXPECT_NEAR(obs[0].center_at(1.35).x(), 8.7, 1e-12);  // unbounded 10.7, 1 m past 9.7: 8.7
  EXPECT_NEAR(obs[0].center_at(3.0).x(), 5.4, 1e-12);   // unbounded 14.0, 4.3 m past: 5.4
  // The whole room, 19.4 m, back to the other wall (t = 10.55 s) and out again: at t = 11.55 s
  // unbounded 31.1 = 9.7 + 19.4 + 2.0 -> -9.7 + 2.0 = -7.7, going the original way.
  Eigen::Vector3d mirror;
  EXPECT_NEAR(obs[0].center_at(11.55, &mirror).x(), -7.7, 1e-9);
  EXPECT_EQ(mirror, Vector3d(1, 1, 1));
  obs[0].center_at(3.0, &mirror);
  EXPECT_EQ(mirror, Vector3d(-1, 1, 1));
  // So a vehicle at x = 8.7, 1 m in front of the wall spot, is hit on the way back at 1.35 s:
  EXPECT_TRUE(obs.collides(Vector3d(8.7, 0, 0.9), 1.35));
  const PredictedObstacles stop(walker, 0.0, 1e9, 0.0, PredictionBounds{room.min, room.max, 0.35, 0.0, false});
  EXPECT_FALSE(stop.collides(Vector3d(8.7, 0, 0.9), 1.35));  // stopped at 9.7, 1 m away
  EXPECT_FALSE(obs.collides(Vector3d(9.7, 0, 0.9), 1.35));   // and the wall spot is left

  // An ellipsoid is mirrored with its line: semi-axes 1.0 along (1, 1)/sqrt(2), 0.5 across,
  // heading (+1, +1) for the wall x = 9.5 from (9, 0) at t = 0. At t = 1 s it is at (9, 1),
  // heading (-1, +1): its long axis now lies along (-1, 1).
  MovingEllipsoid e = sphere(Vector3d(9, 0, 0.9), Vector3d(1, 1, 0), 0.5, 0.0);
  e.semi_axes = Vector3d(1.0, 0.5, 0.5);
  const double c = std::sqrt(0.5);
  e.rotation << c, -c, 0, c, c, 0, 0, 0, 1;
  const PredictedObstacles wall({e}, 0.0, 1e9, 0.0, PredictionBounds{room.min, room.max, 0.0, 0.0, true});
  // body = min(1.0, 0.5) = 0.5: the centre stays in [-9.5, 9.5]; unbounded (10, 1) -> (9, 1).
  EXPECT_NEAR((wall[0].center_at(1.0) - Vector3d(9, 1, 0.9)).norm(), 0.0, 1e-12);
  wall[0].center_at(1.0, &mirror);
  EXPECT_EQ(mirror, Vector3d(-1, 1, 1));
  // 0.8 m from the centre along (-1, 1): (0.8 / 1.0)^2 = 0.64; along (1, 1): (0.8 / 0.5)^2 = 2.56.
  EXPECT_NEAR(wall.mahalanobis_sq(0, Vector3d(9 - 0.8 * c, 1 + 0.8 * c, 0.9), 1.0), 0.64, 1e-12);
  EXPECT_NEAR(wall.mahalanobis_sq(0, Vector3d(9 + 0.8 * c, 1 + 0.8 * c, 0.9), 1.0), 2.56, 1e-12);
  const Eigen::Matrix3d theta = wall[0].theta_at(1.0);
  const Vector3d d(-0.8 * c, 0.8 * c, 0.0);
  EXPECT_NEAR(d.dot(theta * d), 0.64, 1e-12);

  // near() sees the walker on its way back: a vehicle at (7, 0) with a 0.5 m reach over [1, 2] s
  // (centre 9.4 -> 7.4, 0.4 m away) is a candidate; with 0.3 m over [0, 0.5] s (8 -> 9, 1 m away)
  // it is not (reach 0.3 + 0.65) ...
  std::vector<int> found;
  obs.near(Vector3d(7, 0, 0.9), 0.5, 1.0, 2.0, &found);
  EXPECT_EQ(found, std::vector<int>{0});
  obs.near(Vector3d(7, 0, 0.9), 0.3, 0.0, 0.5, &found);
  EXPECT_TRUE(found.empty());
  // ... nor over [0.5, 1.35] s, 9 -> 9.7 -> 8.7 (the turn between: 1.7 m away).
  obs.near(Vector3d(7, 0, 0.9), 0.3, 0.5, 1.35, &found);
  EXPECT_TRUE(found.empty());
}

TEST(PredictedObstacles, AnUncertainVelocityGrowsThePredictionUpToACap) {
  // A walker (0.65) whose velocity is known to 0.4 m/s (1 sigma): with 1.5 sigmas and the
  // configured 0.1 m/s, his semi-axes grow by 0.7 m per second, up to 1 m.
  MovingEllipsoid young = sphere(Vector3d(0, 0, 0.9), Vector3d(1, 0, 0), 0.65, 10.0);
  young.velocity_sigma_mps = 0.4;
  const double inf = std::numeric_limits<double>::infinity();
  const UncertaintyGrowth growth{1.5, inf, 1.0};
  const PredictedObstacles obs({young}, 0.0, 1e9, 0.1, PredictionBounds{}, growth);
  EXPECT_NEAR(obs[0].radius_at(10.0), 0.65, 1e-12);
  EXPECT_NEAR(obs[0].radius_at(11.0), 0.65 + 0.7, 1e-12);
  EXPECT_NEAR(obs[0].radius_at(13.0), 0.65 + 1.0, 1e-12);
  // The simulator's truth (sigma 0) grows only by the configured rate; a NaN sigma counts as 0.
  MovingEllipsoid exact = young;
  exact.velocity_sigma_mps = std::numeric_limits<double>::quiet_NaN();
  const PredictedObstacles truth({exact}, 0.0, 1e9, 0.1, PredictionBounds{}, growth);
  EXPECT_NEAR(truth[0].radius_at(11.0), 0.65 + 0.1, 1e-12);
}

TEST(PredictedObstacles, TheSigmaPartGrowsOnlyForItsHorizonSoAWellTrackedWalkerStaysSlim) {
  // 1 sigma for at most 1 s, up to 1 m: a track one frame old (sigma 1 m/s) reaches the cap at
  // 1 s; a walker tracked long (sigma 0.25 m/s) grows by 0.125 m at 0.5 s and stops at 0.25 m.
  MovingEllipsoid young = sphere(Vector3d(0, 0, 0.9), Vector3d(1, 0, 0), 0.65, 10.0);
  young.velocity_sigma_mps = 1.0;
  MovingEllipsoid tracked = young;
  tracked.velocity_sigma_mps = 0.25;
  const PredictedObstacles obs({young, tracked}, 0.0, 1e9, 0.0, PredictionBounds{}, UncertaintyGrowth{1.0, 1.0, 1.0});
  EXPECT_NEAR(obs[0].radius_at(10.5), 0.65 + 0.5, 1e-12);
  EXPECT_NEAR(obs[0].radius_at(11.0), 0.65 + 1.0, 1e-12);
  EXPECT_NEAR(obs[0].radius_at(13.0), 0.65 + 1.0, 1e-12);
  EXPECT_NEAR(obs[1].radius_at(10.5), 0.65 + 0.125, 1e-12);
  EXPECT_NEAR(obs[1].radius_at(11.0), 0.65 + 0.25, 1e-12);
  EXPECT_NEAR(obs[1].radius_at(13.0), 0.65 + 0.25, 1e-12);
  // The configured rate keeps growing after T (0.1 m/s: 0.25 + 0.3 at 3 s), still capped.
  const PredictedObstacles with_rate({tracked}, 0.0, 1e9, 0.1, PredictionBounds{}, UncertaintyGrowth{1.0, 1.0, 0.5});
  EXPECT_NEAR(with_rate[0].radius_at(13.0), 0.65 + 0.5, 1e-12);
  EXPECT_NEAR(with_rate[0].radius_at(11.0), 0.65 + 0.35, 1e-12);
}

TEST(PredictedObstacles, AnObstacleStartedInsideDoesNotBlockWhileItIsBeingLeft) {
  // A still ball of radius 1 at the origin, and another at (3, 0, 0).
  const PredictedObstacles obs({sphere(Vector3d(0, 0, 0), Vector3d::Zero(), 1.0, 0.0),
                                sphere(Vector3d(3, 0, 0), Vector3d::Zero(), 1.0, 0.0)},
                               0.0);
  // Started 0.5 m from the centre (depth 0.25): no nearer than that, for up to 0.8 s.
  const PredictedObstacles::StartInside inside = obs.start_inside(Vector3d(0.5, 0, 0), 10.0);
  ASSERT_EQ(inside.index, std::vector<int>{0});
  EXPECT_NEAR(inside.start_depth[0], 0.25, 1e-12);
  EXPECT_TRUE(obs.start_inside(Vector3d(1.5, 0, 0), 10.0).index.empty());
  const PredictedObstacles::StartInside none;
  EXPECT_FALSE(obs.blocks(Vector3d(0.6, 0, 0), 10.1, inside));
  EXPECT_TRUE(obs.blocks(Vector3d(0.6, 0, 0), 10.1, none));  // a motion that started outside
  EXPECT_FALSE(obs.blocks(Vector3d(0.5, 0, 0), 10.1, inside));
  EXPECT_TRUE(obs.blocks(Vector3d(0.49, 0, 0), 10.1, inside));   // deeper than at the start
  EXPECT_FALSE(obs.blocks(Vector3d(0.9, 0, 0), 10.79, inside));
  EXPECT_TRUE(obs.blocks(Vector3d(0.9, 0, 0), 10.81, inside));   // still inside after 0.8 s
  EXPECT_FALSE(obs.blocks(Vector3d(1.1, 0, 0), 12.0, inside));   // out
  // Once out, it is out: leave_if_outside drops the ball, and coming back in is blocked.
  PredictedObstacles::StartInside walked = inside;
  obs.leave_if_outside(Vector3d(0.9, 0, 0), 10.2, &walked);
  EXPECT_EQ(walked.index.size(), 1u);  // still inside
  obs.leave_if_outside(Vector3d(1.1, 0, 0), 10.3, &walked);
  EXPECT_TRUE(walked.index.empty());
  EXPECT_TRUE(obs.blocks(Vector3d(0.9, 0, 0), 10.4, walked));
  // The other ball blocks as usual, and is named.
  int which = -1;
  EXPECT_TRUE(obs.blocks(Vector3d(2.2, 0, 0), 10.1, inside, nullptr, &which));
  EXPECT_EQ(which, 1);
  // Depth is judged against the obstacle's motion: a ball of radius 1 walking +x at 1 m/s
  // toward a vehicle 0.5 m ahead of its centre. Holding still, at t = 0.1 s it is 0.4 m from
  // the centre: blocked. Fleeing at 2 m/s it is 0.6 m away: allowed.
  const PredictedObstacles walker({sphere(Vector3d(0, 0, 0), Vector3d(1, 0, 0), 1.0, 0.0)}, 0.0);
  const PredictedObstacles::StartInside in_walker = walker.start_inside(Vector3d(0.5, 0, 0), 0.0);
  ASSERT_EQ(in_walker.index, std::vector<int>{0});
  EXPECT_TRUE(walker.blocks(Vector3d(0.5, 0, 0), 0.1, in_walker));
  EXPECT_FALSE(walker.blocks(Vector3d(0.7, 0, 0), 0.1, in_walker));
}

TEST(PredictedObstacles, CandidateFilterNeverMissesACollision) {
  // Every obstacle that collides with some point of a ball during a window is among near(): with
  // predictions stopped at the bounds, and turned back there over a short window and over one long
  // enough to cross the box and turn again.
  struct Case {
    bool reflect;
    double t1, step;
    int trials;
  };
  for (const Case& cs : {Case{false, 1.3, 0.02, 100}, Case{true, 1.3, 0.02, 100}, Case{true, 6.0, 0.05, 40}}) {
    SCOPED_TRACE(testing::Message() << "reflect " << cs.reflect << ", window [0.5, " << cs.t1 << "]");
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u(-6.0, 6.0), uv(-2.0, 2.0), ur(0.3, 1.0);
    std::vector<MovingEllipsoid> raw;
    for (int i = 0; i < 60; ++i)
      raw.push_back(sphere(Vector3d(u(rng), u(rng), 1.0), Vector3d(uv(rng), uv(rng), 0.0), ur(rng), 0.0));
    const PredictionBounds box{Vector3d(-5, -5, -10), Vector3d(5, 5, 10), 0.2, 1.0, cs.reflect};
    const PredictedObstacles obs(raw, 0.1, 1e9, 0.1, box);
    std::vector<int> near;
    int hits = 0;
    for (int trial = 0; trial < cs.trials; ++trial) {
      const Vector3d c(u(rng) * 0.8, u(rng) * 0.8, 1.0);
      const double radius = 1.0, t0 = 0.5;
      obs.near(c, radius, t0, cs.t1, &near);
      for (std::size_t j = 0; j < obs.size(); ++j) {
        bool hit = false;
        for (double t = t0; t <= cs.t1 && !hit; t += cs.step)
          for (int k = 0; k < 50 && !hit; ++k) {
            const double a = 2 * M_PI * k / 50;
            hit = obs.collides(j, c + radius * Vector3d(std::cos(a), std::sin(a), 0.0) * (k % 2 ? 1.0 : 0.5), t);
          }
        if (hit) {
          ++hits;
          EXPECT_NE(std::find(near.begin(), near.end(), static_cast<int>(j)), near.end()) << j;
        }
      }
    }
    EXPECT_GT(hits, 0);  // the check had something to check
  }
}

// A 4 m/s^2 brake within 5.5 m/s^2 of control-point acceleration, pushes up to 2.5 m/s, no map.
BrakeOptions evasive_options(const PredictedObstacles* obstacles, const TrajectoryCheckConfig& box) {
  BrakeOptions o;
  o.limits = {4.0, 5.5};
  o.obstacles = obstacles;
  o.band = box;
  o.max_speed_mps = 2.5;
  return o;
}

TEST(EvasiveBrake, StepsAsideFromAWalkerInsteadOfStoppingInItsWay) {
  // Hovering vehicle; a walker 2.5 m away on the -y side comes straight at it at 1.5 m/s.
  BoundaryState s;
  s.position = Vector3d(0, 0, 1.2);
  const std::vector<MovingEllipsoid> walker = {sphere(Vector3d(0, -2.5, 1.2), Vector3d(0, 1.5, 0), 0.65, 0.0)};
  const PredictedObstacles obs(walker, 0.05);
  TrajectoryCheckConfig box;
  box.min_altitude_m = 0.5;
  box.max_altitude_m = 2.0;
  const Trajectory t = evasive_brake_trajectory(s, 0.0, evasive_options(&obs, box));
  const UniformBspline b = t.position_spline();
  double worst = 1e9;
  for (double ts = 0.0; ts <= 2.5; ts += 0.02) worst = std::min(worst, obs.mahalanobis_sq(0, b.position(ts), ts));
  EXPECT_GT(worst, 1.0);  // it gets out of the way
  EXPECT_LT(b.velocity(b.end_time()).norm(), 1e-9);  // and ends at rest
  EXPECT_LT((b.position(0.0) - s.position).norm(), 1e-12);
  // A plain brake would have stayed in the walker's path.
  const UniformBspline stay = brake_trajectory(s, 0.0, evasive_options(&obs, box).limits).position_spline();
  double stay_worst = 1e9;
  for (double ts = 0.0; ts <= 2.5; ts += 0.02)
    stay_worst = std::min(stay_worst, obs.mahalanobis_sq(0, stay.position(ts), ts));
  EXPECT_LT(stay_worst, 1.0);
}

TEST(EvasiveBrake, KeepsTheStartStateAndComesToRest) {
  BoundaryState s;
  s.position = Vector3d(1, 2, 1.2);
  s.velocity = Vector3d(2.0, 0.5, 0.0);
  s.acceleration = Vector3d(-1.0, 0.5, 0.0);
  const PredictedObstacles none;
  TrajectoryCheckConfig box;
  const Trajectory t = evasive_brake_trajectory(s, 5.0, evasive_options(&none, box));
  const UniformBspline b = t.position_spline();
  EXPECT_LT((b.position(5.0) - s.position).norm(), 1e-12);
  EXPECT_LT((b.velocity(5.0) - s.velocity).norm(), 1e-9);
  EXPECT_LT((b.acceleration(5.0) - s.acceleration).norm(), 1e-7);
  EXPECT_LT(b.velocity(b.end_time()).norm(), 1e-9);
  // Nothing around: the straight brake, along the velocity.
  const Vector3d stop = b.position(b.end_time()) - s.position;
  EXPECT_GT(stop.normalized().dot(s.velocity.normalized()), 0.95);
}

}  // namespace
}  // namespace kestrel::planning
