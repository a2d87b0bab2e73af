// B-spline optimisation (paper §IV-B, Fig. 6) and the final checker.
#include <gtest/gtest.h>

#include "kestrel/planning/bspline_fit.hpp"
#include "kestrel/planning/bspline_optimizer.hpp"
#include "kestrel/planning/static_start.hpp"
#include "kestrel/planning/trajectory_checker.hpp"
#include "moving_sphere.hpp"
#include "wall_grid.hpp"

namespace kestrel::planning {
namespace {

using Eigen::Vector3d;

using test::sphere;

// Control points of the straight flight p(t) = from + v t (t in [0, duration]) with N points.
FittedBspline straight(const Vector3d& from, const Vector3d& v, double duration, int n) {
  KinodynamicPath path;
  path.primitives.push_back({from, v, Vector3d::Zero(), duration});
  BoundaryState start;
  start.position = from;
  start.velocity = v;
  return fit_path(path, start, n, 0.01);
}

TrajectoryCheckConfig check_config() {
  TrajectoryCheckConfig c;
  c.min_altitude_m = 0.2;
  c.max_altitude_m = 3.0;
  return c;
}

TEST(BsplineFit, StraightFlightIsReproducedExactly) {
  const FittedBspline fit = straight(Vector3d(0, 0, 1), Vector3d(2, 0, 0), 2.0, 20);
  EXPECT_NEAR(fit.knot_span_s, 2.0 / 17, 1e-12);
  const UniformBspline b(fit.control_points, 3, fit.knot_span_s, 5.0);
  for (double t = 5.0; t <= 7.0; t += 0.05) {
    EXPECT_LT((b.position(t) - Vector3d(2 * (t - 5.0), 0, 1)).norm(), 1e-9);
    EXPECT_LT((b.velocity(t) - Vector3d(2, 0, 0)).norm(), 1e-9);
  }
}

TEST(BsplineFit, BoundaryStatesAreExact) {
  // A curved path with a non-zero start acceleration the path itself does not have.
  KinodynamicPath path;
  path.primitives.push_back({Vector3d(0, 0, 1), Vector3d(1, 0, 0), Vector3d(0, 1.0, 0), 1.0});
  path.primitives.push_back({Vector3d(1, 0.5, 1), Vector3d(1, 1, 0), Vector3d(-1.0, 0, 0.5), 1.0});
  BoundaryState start;
  start.position = Vector3d(0, 0, 1);
  start.velocity = Vector3d(1, 0, 0);
  start.acceleration = Vector3d(0.3, -0.2, 0.1);
  const FittedBspline fit = fit_path(path, start, 12, 0.01);
  const UniformBspline b(fit.control_points, 3, fit.knot_span_s, 0.0);
  EXPECT_LT((b.position(0) - start.position).norm(), 1e-12);
  EXPECT_LT((b.velocity(0) - start.velocity).norm(), 1e-12);
  EXPECT_LT((b.acceleration(0) - start.acceleration).norm(), 1e-9);
  Vector3d p, v, a;
  path.state_at(2.0, &p, &v, &a);
  EXPECT_LT((b.position(2.0) - p).norm(), 1e-9);
  EXPECT_LT((b.velocity(2.0) - v).norm(), 1e-9);
  EXPECT_LT((b.acceleration(2.0) - a).norm(), 1e-9);
  // And the curve follows the path in between (least squares on the knots).
  for (double t = 0; t <= 2.0; t += 0.1) EXPECT_LT((b.position(t) - path.position_at(t)).norm(), 0.05);
}

TEST(BsplineFit, ShortPathsGetFewerControlPoints) {
  const FittedBspline fit = straight(Vector3d(0, 0, 1), Vector3d(1, 0, 0), 0.4, 20);
  EXPECT_GE(fit.knot_span_s, 0.01 - 1e-12);
  const FittedBspline coarse = [&] {
    KinodynamicPath path;
    path.primitives.push_back({Vector3d(0, 0, 1), Vector3d(1, 0, 0), Vector3d::Zero(), 0.4});
    return fit_path(path, BoundaryState{Vector3d(0, 0, 1), Vector3d(1, 0, 0), Vector3d::Zero()}, 20, 0.05);
  }();
  EXPECT_EQ(coarse.control_points.size(), 11u);  // floor(0.4 / 0.05) + 3
  EXPECT_NEAR(coarse.knot_span_s, 0.05, 1e-12);
}

TEST(TrajectoryChecker, RefusesATrajectoryThroughAWall) {
  // Wall x in [2.0, 2.3), inflation 0.2: the first inflated voxel is [1.8, 1.9) (its centre is
  // 0.2 m from the occupied centre 2.05). At 2 m/s from x = 0 the curve enters it at t = 0.9 s.
  const mapping::LocalGrid grid = test::wall_grid(Vector3d(-1, -3, 0), Eigen::Vector3i(60, 60, 30), 0.2, 30, 33, 0, 60);
  const FittedBspline fit = straight(Vector3d(0, 0.05, 1.05), Vector3d(2, 0, 0), 2.0, 20);
  const UniformBspline b(fit.control_points, 3, fit.knot_span_s, 0.0);
  const CheckResult r = check_trajectory(b, 0.0, b.end_time(), &grid, nullptr, check_config());
  ASSERT_EQ(r.hit, CheckResult::Hit::kStatic);
  EXPECT_NEAR(r.time_s, 0.9, 0.02 + 1e-9);
  EXPECT_FALSE(r.describe().empty());
  // Stopping short of the wall is fine.
  const CheckResult early = check_trajectory(b, 0.0, 0.85, &grid, nullptr, check_config());
  EXPECT_TRUE(early.collision_free());
}

TEST(TrajectoryChecker, ATrajectoryStartingInsideAMovingEllipsoidMayLeaveIt) {
  // A walker of radius 0.5 stands at (-0.2, 0, 1): the flight along +x from (0, 0, 1) starts
  // 0.2 m inside it and leaves it.
  const std::vector<MovingEllipsoid> behind = {sphere(Vector3d(-0.2, 0, 1), Vector3d::Zero(), 0.5, 10.0)};
  const PredictedObstacles obs(behind, 0.0);
  const FittedBspline away = straight(Vector3d(0, 0, 1), Vector3d(2, 0, 0), 2.0, 20);
  const UniformBspline b(away.control_points, 3, away.knot_span_s, 10.0);
  EXPECT_TRUE(check_trajectory(b, 10.0, b.end_time(), nullptr, &obs, check_config()).collision_free());
  // Flown the other way it goes deeper in: a hit at once.
  const FittedBspline toward = straight(Vector3d(0, 0, 1), Vector3d(-2, 0, 0), 2.0, 20);
  const UniformBspline c(toward.control_points, 3, toward.knot_span_s, 10.0);
  const CheckResult r = check_trajectory(c, 10.0, c.end_time(), nullptr, &obs, check_config());
  ASSERT_EQ(r.hit, CheckResult::Hit::kDynamic);
  EXPECT_LT(r.time_s, 10.0 + 0.02 + 1e-9);
  // Leaving one walker does not excuse another met later (at x = 3, reached at t = 11.5 s).
  const std::vector<MovingEllipsoid> two = {behind[0], sphere(Vector3d(3, 0, 1), Vector3d::Zero(), 0.5, 10.0)};
  const PredictedObstacles obs2(two, 0.0);
  const CheckResult r2 = check_trajectory(b, 10.0, b.end_time(), nullptr, &obs2, check_config());
  ASSERT_EQ(r2.hit, CheckResult::Hit::kDynamic);
  EXPECT_EQ(r2.obstacle, 1);
  EXPECT_NEAR(r2.time_s, 11.25, 0.02 + 1e-9);  // x = 2.5, the ball's surface
}

TEST(TrajectoryChecker, ATrajectoryStartingInsideTheMapsInflationMayLeaveIt) {
  // Wall x in [2.0, 2.3), inflation 0.25: voxels [1.8, 2.0) are inflated. The start (1.85, 0.05,
  // 1.05) is 0.2 m from the wall's nearest centre, in the inflation but clear of the wall.
  const mapping::LocalGrid grid = test::wall_grid(Vector3d(-1, -3, 0), Eigen::Vector3i(60, 60, 30), 0.25, 30, 33, 0, 60);
  const Vector3d start(1.85, 0.05, 1.05);
  auto check = [&](const Vector3d& v, double duration) {
    const FittedBspline f = straight(start, v, duration, 20);
    const UniformBspline b(f.control_points, 3, f.knot_span_s, 10.0);
    return check_trajectory(b, 10.0, b.end_time(), &grid, nullptr, check_config());
  };
  // Away from the wall: out of the inflation after 0.05 m, free.
  EXPECT_TRUE(check(Vector3d(-2, 0, 0), 1.0).collision_free());
  // Toward it: deeper at once.
  const CheckResult toward = check(Vector3d(1, 0, 0), 1.0);
  ASSERT_EQ(toward.hit, CheckResult::Hit::kStatic);
  EXPECT_LT(toward.time_s, 10.0 + 0.02 + 1e-9);
  // Along it, as far from it as at the start: allowed for 0.8 s, then a hit.
  const CheckResult along = check(Vector3d(0, 1, 0), 2.0);
  ASSERT_EQ(along.hit, CheckResult::Hit::kStatic);
  EXPECT_NEAR(along.time_s, 10.0 + StaticStart::kLeaveWithinS, 0.02 + 1e-9);
}

TEST(TrajectoryChecker, ChecksMovingEllipsoidsAtTheSameTime) {
  const FittedBspline fit = straight(Vector3d(0, 0, 1), Vector3d(2, 0, 0), 2.0, 20);
  const UniformBspline b(fit.control_points, 3, fit.knot_span_s, 10.0);
  // Crosses y = 0 at x = 2 at t = 11 s, exactly when the flight is there.
  const std::vector<MovingEllipsoid> meet = {sphere(Vector3d(2, -1, 1), Vector3d(0, 1, 0), 0.4, 10.0)};
  const PredictedObstacles obs(meet, 0.0);
  const CheckResult r = check_trajectory(b, 10.0, b.end_time(), nullptr, &obs, check_config());
  ASSERT_EQ(r.hit, CheckResult::Hit::kDynamic);
  EXPECT_EQ(r.obstacle, 0);
  EXPECT_NEAR(r.position.y(), 0.0, 1e-9);
  EXPECT_GT(r.time_s, 10.7);
  EXPECT_LT(r.time_s, 11.0);
  // The same walker a second and a half later crosses behind the vehicle: free.
  const std::vector<MovingEllipsoid> late = {sphere(Vector3d(2, -2.5, 1), Vector3d(0, 1, 0), 0.4, 10.0)};
  const PredictedObstacles late_obs(late, 0.0);
  EXPECT_TRUE(check_trajectory(b, 10.0, b.end_time(), nullptr, &late_obs, check_config()).collision_free());
  // Beyond the prediction horizon the meeting is not judged.
  const PredictedObstacles short_horizon(meet, 0.0, 10.5);
  EXPECT_TRUE(check_trajectory(b, 10.0, b.end_time(), nullptr, &short_horizon, check_config()).collision_free());
  // The flight box: the altitude band and the map bounds.
  TrajectoryCheckConfig low = check_config();
  low.max_altitude_m = 0.9;
  EXPECT_EQ(check_trajectory(b, 10.0, b.end_time(), nullptr, nullptr, low).hit, CheckResult::Hit::kOutOfBox);
  TrajectoryCheckConfig narrow = check_config();
  narrow.box_max_xy = Eigen::Vector2d(1.5, 10.0);  // the map ends at x = 1.5: left at t = 10.75 s
  const CheckResult out = check_trajectory(b, 10.0, b.end_time(), nullptr, nullptr, narrow);
  ASSERT_EQ(out.hit, CheckResult::Hit::kOutOfBox);
  EXPECT_NEAR(out.time_s, 10.75, 0.02 + 1e-9);
}

TEST(BsplineOptimizer, PushesControlPointsOutOfAPredictedEllipsoid) {
  // Paper Fig. 6: the initial straight curve (2 m/s along x) meets a walker crossing it: at
  // t = 1 s, when the flight is at x = 2, the walker's centre is at (2, -0.25). After optimisation
  // every control point is outside the ellipsoid at its own time (J_d works on a copy grown by its
  // clearance, whose penalty balances smoothness slightly inside it), and the curve passes the
  // final check (with the checker's clearance). (Dead centre would be the local minimum of Fig. 3 that the
  // kinodynamic search exists to avoid: the gradient there points along the path only.)
  const double r = 0.6;
  const std::vector<MovingEllipsoid> walker = {sphere(Vector3d(2, -0.75, 1.2), Vector3d(0, 0.5, 0), r, 0.0)};
  const PredictedObstacles raw(walker, 0.0), cost_obs(walker, 0.15), check_obs(walker, 0.05);
  const FittedBspline fit = straight(Vector3d(0, 0, 1.2), Vector3d(2, 0, 0), 2.0, 20);
  const UniformBspline initial(fit.control_points, 3, fit.knot_span_s, 0.0);
  int inside_before = 0;
  for (int i = 0; i < initial.num_control_points(); ++i)
    if (raw.mahalanobis_sq(0, fit.control_points[i], initial.control_point_time(i)) < 1.0) ++inside_before;
  ASSERT_GT(inside_before, 2);
  ASSERT_FALSE(check_trajectory(initial, 0.0, 2.0, nullptr, &check_obs, check_config()).collision_free());

  BsplineOptimizerConfig cfg;
  cfg.max_velocity_mps = 3.0;
  cfg.max_acceleration_mps2 = 6.0;
  BsplineOptimizer opt(cfg);
  OptimizerInput in;
  in.control_points = fit.control_points;
  in.knot_span_s = fit.knot_span_s;
  in.start_time_s = 0.0;
  in.cost_obstacles = &cost_obs;
  in.check_obstacles = &check_obs;
  in.check = check_config();
  const OptimizerResult res = opt.optimize(in);
  ASSERT_TRUE(res.success) << res.failure;
  const UniformBspline after(res.control_points, 3, fit.knot_span_s, 0.0);
  for (int i = 3; i < after.num_control_points() - 3; ++i)
    EXPECT_GE(raw.mahalanobis_sq(0, res.control_points[i], after.control_point_time(i)), 1.0) << i;
  EXPECT_GT(res.dynamic_pairs, 0);
  EXPECT_TRUE(check_trajectory(after, 0.0, 2.0, nullptr, &check_obs, check_config()).collision_free());
  // The ends are untouched (start state and end state).
  for (int i : {0, 1, 2, 17, 18, 19}) EXPECT_LT((res.control_points[i] - fit.control_points[i]).norm(), 1e-12);
  // Without J_d the optimiser cannot resolve it and says so.
  BsplineOptimizerConfig blind = cfg;
  blind.use_dynamic_cost = false;
  BsplineOptimizer blind_opt(blind);
  const OptimizerResult fail = blind_opt.optimize(in);
  EXPECT_FALSE(fail.success);
  EXPECT_NE(fail.failure.find("moving obstacle"), std::string::npos) << fail.failure;
}

TEST(BsplineOptimizer, BendsAroundAStaticBoxWithAnchors) {
  // A 0.6 x 0.6 m pillar on the straight line from (0,0,1) to (4,0,1).
  const mapping::LocalGrid grid = test::wall_grid(Vector3d(-1, -3, 0), Eigen::Vector3i(60, 60, 30), 0.2, 27, 33, 27, 33);
  const FittedBspline fit = straight(Vector3d(0, 0.02, 1.0), Vector3d(2, 0, 0), 2.0, 20);
  BsplineOptimizerConfig cfg;
  cfg.max_velocity_mps = 3.0;
  cfg.max_acceleration_mps2 = 8.0;
  BsplineOptimizer opt(cfg);
  OptimizerInput in;
  in.control_points = fit.control_points;
  in.knot_span_s = fit.knot_span_s;
  in.grid = &grid;
  in.check = check_config();
  ASSERT_FALSE(check_trajectory(UniformBspline(fit.control_points, 3, fit.knot_span_s, 0.0), 0.0, 2.0, &grid,
                                nullptr, in.check)
                   .collision_free());
  const OptimizerResult res = opt.optimize(in);
  ASSERT_TRUE(res.success) << res.failure;
  EXPECT_GT(res.anchors, 0);
  const UniformBspline after(res.control_points, 3, fit.knot_span_s, 0.0);
  for (double t = 0.0; t <= 2.0; t += 0.005) EXPECT_FALSE(grid.inflated(after.position(t))) << t;
}

TEST(BsplineOptimizer, ReportsFailureWhenTheEndIsInsideAnObstacle) {
  // The fixed end control points sit inside the walker's ellipsoid at the end time: no amount
  // of optimisation can fix that, and the result must say so rather than pass it on.
  const std::vector<MovingEllipsoid> at_goal = {sphere(Vector3d(4, 0, 1.2), Vector3d::Zero(), 0.5, 0.0)};
  const PredictedObstacles cost_obs(at_goal, 0.15), check_obs(at_goal, 0.05);
  const FittedBspline fit = straight(Vector3d(0, 0, 1.2), Vector3d(2, 0, 0), 2.0, 20);
  BsplineOptimizer opt(BsplineOptimizerConfig{});
  OptimizerInput in;
  in.control_points = fit.control_points;
  in.knot_span_s = fit.knot_span_s;
  in.cost_obstacles = &cost_obs;
  in.check_obstacles = &check_obs;
  in.check = check_config();
  const OptimizerResult res = opt.optimize(in);
  EXPECT_FALSE(res.success);
  EXPECT_EQ(res.check.hit, CheckResult::Hit::kDynamic);
  EXPECT_EQ(res.rounds, BsplineOptimizerConfig{}.max_rounds);
}

}  // namespace
}  // namespace kestrel::planning
