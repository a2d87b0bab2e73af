// Kinodynamic search (paper §IV-A): moving-ellipsoid checks at the same time, static grid checks,
// analytic expansion, time origin.
#include <gtest/gtest.h>

#include "kestrel/planning/kinodynamic_search.hpp"
#include "kestrel/planning/static_start.hpp"
#include "moving_sphere.hpp"
#include "wall_grid.hpp"

namespace kestrel::planning {
namespace {

using Eigen::Vector3d;

using test::sphere;

KinodynamicSearchConfig config() {
  KinodynamicSearchConfig c;
  c.min_altitude_m = 0.2;
  c.max_altitude_m = 3.0;
  return c;
}

// Samples the path every 10 ms and reports whether any sample is inside an obstacle at its time.
bool path_collides(const KinodynamicPath& path, double t0, const PredictedObstacles& obs) {
  for (double t = 0.0; t <= path.duration(); t += 0.01)
    if (obs.collides(path.position_at(t), t0 + t)) return true;
  return false;
}

TEST(KinodynamicSearch, PrimitiveCrossingAPredictedPathIsRejectedThenAcceptedASecondLater) {
  // A ball of radius 0.5 m starts at (2, -2, 1) at t = 100 s and walks +y at 1 m/s: it is at
  // (2, 0, 1) at t = 102 s. The primitive from (0, 0, 1) at 1 m/s along +x for 3 s is at x = 2 at
  // s = 2 s: starting at t = 100 s both meet there. Started a second later, at its s the ball is at
  // y = s - 1: squared distance (s - 2)^2 + (s - 1)^2 >= 0.5, i.e. 0.71 m > 0.5 m: free.
  const std::vector<MovingEllipsoid> raw = {sphere(Vector3d(2, -2, 1), Vector3d(0, 1, 0), 0.5, 100.0)};
  const PredictedObstacles obs(raw, 0.0);
  KinodynamicSearch search(config());
  SearchRequest req;
  req.start_time_s = 100.0;
  req.obstacles = &obs;
  const Vector3d p(0, 0, 1), v(1, 0, 0), a = Vector3d::Zero();
  bool dynamic_hit = false;
  EXPECT_FALSE(search.primitive_free(req, 0.0, p, v, a, 3.0, &dynamic_hit));
  EXPECT_TRUE(dynamic_hit);
  EXPECT_TRUE(search.primitive_free(req, 1.0, p, v, a, 3.0, &dynamic_hit));
  // The same question asked through the start time rather than the node time.
  req.start_time_s = 101.0;
  EXPECT_TRUE(search.primitive_free(req, 0.0, p, v, a, 3.0));
  // And the ball's static position alone (no motion) would not block the primitive at all.
  const std::vector<MovingEllipsoid> still = {sphere(Vector3d(2, -2, 1), Vector3d::Zero(), 0.5, 100.0)};
  const PredictedObstacles still_obs(still, 0.0);
  req.start_time_s = 100.0;
  req.obstacles = &still_obs;
  EXPECT_TRUE(search.primitive_free(req, 0.0, p, v, a, 3.0));
}

TEST(KinodynamicSearch, AStartInsideAMovingEllipsoidLeavesIt) {
  // A walker of radius 1 stands at (-0.7, 0, 1), drifting +y at 0.2 m/s; the vehicle hovers at
  // (0, 0, 1), 0.3 m inside him, and its goal is 4 m ahead. Every path starts inside. Flat out
  // (3 m/s^2) it is out after 0.45 s (0.7 + 1.5 s^2 = 1), within the 0.8 s allowed. Without the
  // rule no path exists; with it the path leaves him, never deeper than at the start, and stays out.
  const std::vector<MovingEllipsoid> raw = {sphere(Vector3d(-0.7, 0, 1), Vector3d(0, 0.2, 0), 1.0, 100.0)};
  const PredictedObstacles obs(raw, 0.0);
  KinodynamicSearch search(config());
  SearchRequest req;
  req.start_time_s = 100.0;
  req.start_position = Vector3d(0, 0, 1);
  req.goal_position = Vector3d(4, 0, 1);
  req.obstacles = &obs;
  const SearchResult r = search.search(req);
  ASSERT_NE(r.status, SearchStatus::kNoPath);
  const double m0 = obs.mahalanobis_sq(0, req.start_position, 100.0);
  EXPECT_NEAR(m0, 0.49, 1e-12);
  double left_at = -1.0;
  for (double t = 0.01; t <= r.path.duration(); t += 0.01) {
    const double m = obs.mahalanobis_sq(0, r.path.position_at(t), 100.0 + t);
    if (m > 1.0 && left_at < 0.0) left_at = t;
    if (left_at >= 0.0) EXPECT_GT(m, 1.0) << t;
    else EXPECT_GE(m, m0 - 1e-9) << t;
  }
  EXPECT_GT(left_at, 0.4);
  EXPECT_LE(left_at, PredictedObstacles::kLeaveWithinS + 0.1);  // samples 0.1 m apart
  // From the centre of a still ball of radius 1.2 the vehicle cannot be out within 0.8 s (flat
  // out from rest it needs sqrt(1.2 / 1.5) = 0.89 s): no path.
  const std::vector<MovingEllipsoid> deep = {sphere(Vector3d(0, 0, 1), Vector3d::Zero(), 1.2, 100.0)};
  const PredictedObstacles deep_obs(deep, 0.0);
  req.obstacles = &deep_obs;
  req.max_expansions = 50;
  EXPECT_EQ(search.search(req).status, SearchStatus::kNoPath);
}

TEST(KinodynamicSearch, OpenSpaceEndsWithTheAnalyticExpansion) {
  KinodynamicSearch search(config());
  SearchRequest req;
  req.start_position = Vector3d(0, 0, 1);
  req.goal_position = Vector3d(4, 1, 1.5);
  const SearchResult r = search.search(req);
  ASSERT_EQ(r.status, SearchStatus::kReachedGoal);
  EXPECT_TRUE(r.path.shot.has_value());
  // The shot from the start node is free; the refinement expands a few more nodes for a cheaper path.
  EXPECT_LE(r.expansions, 1 + config().shot_refinement_expansions + 1);
  EXPECT_LT((r.path.position_at(r.path.duration()) - req.goal_position).norm(), 1e-9);
  for (double t = 0.0; t <= r.path.duration(); t += 0.01) {
    Vector3d p, v, a;
    r.path.state_at(t, &p, &v, &a);
    EXPECT_LE(v.norm(), 2.5 * 1.05 + 1e-9);
  }
}

TEST(KinodynamicSearch, AvoidsAnEllipsoidCrossingTheStraightLine) {
  // The ball crosses the straight line x in [0, 4] at x = 2 when a 2 m/s flight would be there.
  const std::vector<MovingEllipsoid> raw = {sphere(Vector3d(2, -1.2, 1), Vector3d(0, 1.2, 0), 0.6, 0.0)};
  const PredictedObstacles obs(raw, 0.0);
  SearchRequest req;
  req.start_position = Vector3d(0, 0, 1);
  req.start_velocity = Vector3d(2, 0, 0);
  req.goal_position = Vector3d(5, 0, 1);
  req.goal_velocity = Vector3d(2, 0, 0);
  req.obstacles = &obs;

  KinodynamicSearchConfig blind_cfg = config();
  blind_cfg.check_dynamic = false;
  KinodynamicSearch blind(blind_cfg);
  const SearchResult straight = blind.search(req);
  ASSERT_NE(straight.status, SearchStatus::kNoPath);
  EXPECT_TRUE(path_collides(straight.path, 0.0, obs)) << "the scenario must block the obvious path";

  KinodynamicSearch search(config());
  const SearchResult r = search.search(req);
  ASSERT_NE(r.status, SearchStatus::kNoPath);
  EXPECT_GT(r.rejected_dynamic, 0);
  EXPECT_FALSE(path_collides(r.path, 0.0, obs));
}

TEST(KinodynamicSearch, GoesAroundAWallInTheGrid) {
  // 8 x 8 x 3 m grid at 0.1 m; a wall at x in [2, 2.3], y in [-1.5, 1.5], all heights.
  const mapping::LocalGrid grid = test::wall_grid(Vector3d(-2, -4, 0), Eigen::Vector3i(80, 80, 30), 0.2, 40, 43, 25, 55);
  KinodynamicSearch search(config());
  SearchRequest req;
  req.start_position = Vector3d(0, 0, 1);
  req.goal_position = Vector3d(4, 0, 1);
  req.grid = &grid;
  const SearchResult r = search.search(req);
  ASSERT_EQ(r.status, SearchStatus::kReachedGoal);
  EXPECT_GT(r.rejected_static, 0);
  for (double t = 0.0; t <= r.path.duration(); t += 0.01) EXPECT_FALSE(grid.inflated(r.path.position_at(t)));
}

TEST(KinodynamicSearch, AStartInsideTheMapsInflationLeavesIt) {
  // The wall of GoesAroundAWallInTheGrid, inflation 0.25: the vehicle hovers at x = 1.85, 0.2 m
  // from the wall's nearest centre, inside its inflation; the goal is 3 m behind it. Every
  // primitive starts in inflated voxels: without the rule no path. With it the path never gets
  // nearer the wall than at the start, is never in it, and once out of the inflation stays out.
  const mapping::LocalGrid grid = test::wall_grid(Vector3d(-2, -4, 0), Eigen::Vector3i(80, 80, 30), 0.25, 40, 43, 25, 55);
  KinodynamicSearch search(config());
  SearchRequest req;
  req.start_position = Vector3d(1.85, 0.05, 1.05);
  req.goal_position = Vector3d(-1.0, 0.05, 1.05);
  req.grid = &grid;
  ASSERT_TRUE(grid.inflated(req.start_position));
  const SearchResult r = search.search(req);
  ASSERT_EQ(r.status, SearchStatus::kReachedGoal);
  double left_at = -1.0;
  for (double t = 0.0; t <= r.path.duration(); t += 0.01) {
    const Vector3d p = r.path.position_at(t);
    EXPECT_FALSE(grid.occupied(p)) << t;
    if (!grid.inflated(p) && left_at < 0.0) left_at = t;
    if (left_at >= 0.0) EXPECT_FALSE(grid.inflated(p)) << t;
    else EXPECT_GE(occupied_clearance(grid, p, 1.0), 0.2 - 1e-9) << t;
  }
  EXPECT_GT(left_at, 0.0);
  EXPECT_LE(left_at, StaticStart::kLeaveWithinS);
}

TEST(KinodynamicSearch, StopsAtTheHorizonOrReportsNoPath) {
  KinodynamicSearchConfig cfg = config();
  cfg.horizon_m = 2.0;
  cfg.max_altitude_m = 2.0;  // so that the free column of the boxed-in case below is shorter than the horizon
  KinodynamicSearch search(cfg);
  // The goal sits inside a static ball: the shot always fails, the search runs to the horizon.
  const std::vector<MovingEllipsoid> raw = {sphere(Vector3d(6, 0, 1), Vector3d::Zero(), 1.0, 0.0)};
  const PredictedObstacles obs(raw, 0.0);
  SearchRequest req;
  req.start_position = Vector3d(0, 0, 1);
  req.goal_position = Vector3d(6, 0, 1);
  req.obstacles = &obs;
  const SearchResult r = search.search(req);
  ASSERT_EQ(r.status, SearchStatus::kReachedHorizon);
  const Vector3d end = r.path.position_at(r.path.duration());
  EXPECT_GE((end - req.start_position).norm(), 2.0);
  EXPECT_LT(end.x(), 4.0);
  // Boxed in by the altitude band and a grid the start fills: no path.
  mapping::LocalGrid full(Vector3d(-2, -2, 0), 0.1, Eigen::Vector3i(40, 40, 30), 0.0);
  for (int ix = 0; ix < 40; ++ix)
    for (int iy = 0; iy < 40; ++iy)
      for (int iz = 0; iz < 30; ++iz)
        if (std::abs(ix - 20) > 3 || std::abs(iy - 20) > 3) full.set_occupied(Eigen::Vector3i(ix, iy, iz), true);
  full.update_inflation();
  req.grid = &full;
  req.obstacles = nullptr;
  EXPECT_EQ(search.search(req).status, SearchStatus::kNoPath);
}

TEST(KinodynamicSearch, TimeOriginIsTheStartTimeForEverySearch) {
  // The same scene shifted by 1000 s in time (start and obstacle stamps) gives the same path.
  auto run = [](double t0) {
    const std::vector<MovingEllipsoid> raw = {sphere(Vector3d(2, -1.2, 1), Vector3d(0, 1.2, 0), 0.6, t0)};
    const PredictedObstacles obs(raw, 0.0);
    KinodynamicSearch search(config());
    SearchRequest req;
    req.start_time_s = t0;
    req.start_position = Vector3d(0, 0, 1);
    req.start_velocity = Vector3d(2, 0, 0);
    req.goal_position = Vector3d(5, 0, 1);
    req.obstacles = &obs;
    return search.search(req);
  };
  const SearchResult a = run(0.0), b = run(1000.0);
  ASSERT_EQ(a.status, b.status);
  ASSERT_EQ(a.expansions, b.expansions);
  for (double t = 0.0; t <= a.path.duration(); t += 0.05)
    EXPECT_LT((a.path.position_at(t) - b.path.position_at(t)).norm(), 1e-9);
  // A search reusing the instance after a dynamic one starts from t = 0 again.
  KinodynamicSearch search(config());
  SearchRequest req;
  req.start_position = Vector3d(0, 0, 1);
  req.goal_position = Vector3d(3, 0, 1);
  const SearchResult first = search.search(req);
  const std::vector<MovingEllipsoid> raw = {sphere(Vector3d(2, -1.2, 1), Vector3d(0, 1.2, 0), 0.6, 0.0)};
  const PredictedObstacles obs(raw, 0.0);
  SearchRequest dyn = req;
  dyn.obstacles = &obs;
  search.search(dyn);
  const SearchResult again = search.search(req);
  EXPECT_EQ(first.expansions, again.expansions);
  EXPECT_NEAR(first.path.duration(), again.path.duration(), 1e-12);
}

}  // namespace
}  // namespace kestrel::planning

namespace kestrel::planning {
namespace {

TEST(KinodynamicSearch, RefinementFindsAFasterStartThanTheFirstCubic) {
  // From rest to a local target 4 m ahead (any arrival velocity): the first complete path is the
  // single free-end cubic, whose end speed 3 d / (2 T) must stay under v_max = 2.5 m/s, so
  // T = 2.4 s; accelerating hard with a primitive first and then closing with a cubic is cheaper
  // in ∫|u|^2 + ρT and faster.
  KinodynamicSearchConfig cfg;
  cfg.max_acceleration_mps2 = 4.0;
  cfg.min_altitude_m = 0.2;
  cfg.max_altitude_m = 3.0;
  SearchRequest req;
  req.start_position = Eigen::Vector3d(0, 0, 1);
  req.goal_position = Eigen::Vector3d(4, 0, 1);
  req.free_end_velocity = true;
  cfg.shot_refinement_expansions = 0;
  KinodynamicSearch first(cfg);
  const SearchResult single = first.search(req);
  ASSERT_EQ(single.status, SearchStatus::kReachedGoal);
  EXPECT_TRUE(single.path.primitives.empty());
  EXPECT_NEAR(single.path.duration(), 2.4, 0.05);  // end speed 3 d / (2 T) = 2.5 m/s
  cfg.shot_refinement_expansions = 20;
  KinodynamicSearch refined_search(cfg);
  const SearchResult refined = refined_search.search(req);
  ASSERT_EQ(refined.status, SearchStatus::kReachedGoal);
  EXPECT_FALSE(refined.path.primitives.empty());
  EXPECT_LT(refined.path.duration(), single.path.duration() - 0.05);
  EXPECT_LT((refined.path.position_at(refined.path.duration()) - req.goal_position).norm(), 1e-9);
}

}  // namespace
}  // namespace kestrel::planning
