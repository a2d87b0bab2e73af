// The replan state machine driven by scripted inputs: goal -> plan -> execute -> periodic replan ->
// replan at once on a predicted collision -> emergency stop when nothing is safe -> recovery ->
// goal reached; and bad input (goal in an obstacle or outside the map, NaN odometry, missing or
// stale map, degenerate ellipsoids): a clear status, hold or brake, never a trajectory through
// an obstacle, never a crash.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "kestrel/planning/replan_fsm.hpp"
#include "kestrel/planning/trajectory_checker.hpp"
#include "fsm_test_config.hpp"
#include "moving_sphere.hpp"
#include "wall_grid.hpp"

namespace kestrel::planning {
namespace {

using Eigen::Vector3d;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

using test::sphere;

PlannerConfig planner_config() { return test::planner_config_in_band(0.3, 2.7); }
ReplanConfig replan_config() { return test::replan_config_in_room(); }

// A scripted world: a free grid (optionally with boxes), obstacles set by the test, and a vehicle
// that follows the published trajectories perfectly (each takes over at its start time).
struct Script {
  mapping::LocalGrid grid{Vector3d(-5, -5, 0), 0.1, Eigen::Vector3i(200, 100, 30), 0.3};
  std::vector<MovingEllipsoid> obstacles;
  std::vector<Trajectory> published;
  ReplanFsm fsm{planner_config(), replan_config()};
  double t = 0.0;
  Odometry odom;

  Script() { odom.position = Vector3d(0, 0, 1); }

  void follow() {
    const Trajectory* cur = nullptr;
    for (const Trajectory& tr : published)
      if (tr.start_time_s <= t + 1e-12) cur = &tr;
    if (!cur && !published.empty()) cur = &published.front();
    if (cur) {
      const UniformBspline s = cur->position_spline();
      odom.position = s.position(t);
      odom.velocity = s.velocity(t);
    }
    odom.stamp_s = t;
  }
  FsmInputs inputs() const {
    FsmInputs in;
    in.now_s = t;
    in.odometry = odom;
    in.grid = &grid;
    in.grid_stamp_s = t;
    in.obstacles = &obstacles;
    return in;
  }
  StepOutput step() { return step_with(inputs()); }
  StepOutput step_with(const FsmInputs& in) {
    StepOutput out = fsm.step(in);
    if (out.trajectory) published.push_back(*out.trajectory);
    return out;
  }
  void advance(double dt) {
    t += dt;
    follow();
  }
};

// A walker of radius 0.3 m starting 6 m ahead of the vehicle (+x) at 1.5 m/s straight at it,
// sent as perception sends him (inflated by vehicle radius + margin, 0.35 m), stepped for 10 s at
// 50 Hz. Returns the smallest distance from the vehicle's centre to his surface.
double walk_at_vehicle(Script& s) {
  const Vector3d walker_start = s.odom.position + Vector3d(6.0, 0.0, 0.0);
  const Vector3d walker_v(-1.5, 0.0, 0.0);
  const double walker_t0 = s.t;
  double min_gap = 1e9;
  for (int k = 0; k < 500; ++k) {
    const Vector3d walker = walker_start + (s.t - walker_t0) * walker_v;
    s.obstacles = {sphere(walker, walker_v, 0.3 + 0.35, s.t)};
    s.step();
    s.advance(0.02);
    const Vector3d now_walker = walker_start + (s.t - walker_t0) * walker_v;
    min_gap = std::min(min_gap, (s.odom.position - now_walker).norm() - 0.3);
  }
  return min_gap;
}

void expect_continuous(const Trajectory& old_t, const Trajectory& new_t) {
  const UniformBspline a = old_t.position_spline(), b = new_t.position_spline();
  const double t = new_t.start_time_s;
  EXPECT_LT((a.position(t) - b.position(t)).norm(), 1e-9);
  EXPECT_LT((a.velocity(t) - b.velocity(t)).norm(), 1e-9);
  EXPECT_LT((a.acceleration(t) - b.acceleration(t)).norm(), 1e-7);
}

TEST(ReplanFsm, GoalPlanExecuteReplanPeriodicallyAndReachTheGoal) {
  Script s;
  StepOutput out = s.step();
  EXPECT_EQ(out.status.state, PlannerState::kWaitingForGoal);
  EXPECT_FALSE(out.trajectory);

  const Vector3d goal(9, 1, 1.5);
  s.fsm.set_goal(goal);
  out = s.step();
  ASSERT_TRUE(out.trajectory) << out.status.last_failure;
  EXPECT_EQ(out.reason, "goal");
  EXPECT_EQ(out.status.state, PlannerState::kExecuting);
  EXPECT_EQ(out.trajectory->trajectory_id, 1u);
  EXPECT_DOUBLE_EQ(out.trajectory->start_time_s, 0.05);  // now + latency
  EXPECT_LT((out.trajectory->position_spline().position(0.05) - Vector3d(0, 0, 1)).norm(), 1e-9);
  // Farther than the local-target distance: the first plan aims at a local target on the way.
  EXPECT_GT((out.status.local_target - goal).norm(), 1.0);
  EXPECT_NEAR((out.status.local_target - Vector3d(0, 0, 1)).norm(), 4.0, 1e-6);
  EXPECT_FALSE(out.trajectory->yaw_control_points.empty());

  int periodic = 0;
  bool reached = false;
  for (int k = 0; k < 1000 && !reached; ++k) {
    s.advance(0.02);
    const Trajectory before = s.published.back();
    out = s.step();
    if (out.replanned) {
      EXPECT_EQ(out.reason, "period");
      ASSERT_TRUE(out.trajectory) << out.status.last_failure;
      expect_continuous(before, *out.trajectory);
      EXPECT_EQ(out.trajectory->trajectory_id, before.trajectory_id + 1);
      ++periodic;
    }
    reached = out.status.state == PlannerState::kGoalReached;
  }
  ASSERT_TRUE(reached);
  EXPECT_LT((s.odom.position - goal).norm(), 0.3);
  EXPECT_GT(periodic, 20);
  // Replans come at 10 Hz: about one per 0.1 s of flight until near the goal.
  EXPECT_LE(periodic, static_cast<int>(s.t / 0.1) + 1);
  EXPECT_FALSE(s.step().trajectory);  // reached: nothing more to do
}

TEST(ReplanFsm, ReplansAtOnceWhenTheTrajectoryIsPredictedToCollide) {
  Script s;
  s.fsm.set_goal(Vector3d(9, 0, 1));
  ASSERT_TRUE(s.step().trajectory);
  for (int k = 0; k < 25; ++k) {
    s.advance(0.02);
    s.step();
  }
  // Just after a periodic replan, a walker appears that will cross the current trajectory 1 s ahead.
  const UniformBspline cur = s.published.back().position_spline();
  const double meet_t = s.t + 1.0;
  const Vector3d meet = cur.position(meet_t);
  s.obstacles = {sphere(meet - Vector3d(0, 1.2, 0), Vector3d(0, 1.2, 0), 0.5, s.t)};
  s.advance(0.02);
  const StepOutput out = s.step();
  ASSERT_TRUE(out.replanned);
  EXPECT_EQ(out.reason.rfind("collision predicted", 0), 0u) << out.reason;
  ASSERT_TRUE(out.trajectory) << out.status.last_failure;
  const PredictedObstacles obs(s.obstacles, 0.0);
  const UniformBspline fresh = out.trajectory->position_spline();
  EXPECT_TRUE(check_trajectory(fresh, fresh.start_time(), fresh.end_time(), &s.grid, &obs, TrajectoryCheckConfig{})
                  .collision_free());
}

// Long after arriving, a walker comes straight at the hovering vehicle: the hold becomes unsafe,
// the vehicle gets out of his way without being touched, and it returns to the goal after.
TEST(ReplanFsm, AHeldGoalIsGuardedAndTheVehicleDodgesAWalkerThenReturns) {
  Script s;
  const Vector3d goal(2, 0, 1);
  s.fsm.set_goal(goal);
  ASSERT_TRUE(s.step().trajectory);
  for (int k = 0; k < 500 && s.fsm.state() != PlannerState::kGoalReached; ++k) {
    s.advance(0.02);
    s.step();
  }
  ASSERT_EQ(s.fsm.state(), PlannerState::kGoalReached);
  // Hover 5 s (well past the 1 s the hold used to be checked after arrival): nothing to do.
  for (int k = 0; k < 250; ++k) {
    s.advance(0.02);
    EXPECT_FALSE(s.step().trajectory);
  }
  const std::size_t published_before = s.published.size();
  // A walker of radius 0.3 m 6 m ahead at 1.5 m/s, straight at the vehicle (reaching it in ~4 s),
  // sent as perception sends him: inflated by vehicle radius + margin (0.35 m).
  // 10 s: he walks through the goal and 9 m past it.
  const double min_gap = walk_at_vehicle(s);
  EXPECT_GT(s.published.size(), published_before);  // it moved
  // His body never touched a vehicle of radius 0.2 m (escapes may give up 0.15 m of the margin).
  EXPECT_GT(min_gap, 0.2) << "the walker's surface came within " << min_gap << " m of the vehicle's centre";
  // He is gone: back at the goal.
  s.obstacles.clear();
  for (int k = 0; k < 500 && s.fsm.state() != PlannerState::kGoalReached; ++k) {
    s.advance(0.02);
    s.step();
  }
  EXPECT_EQ(s.fsm.state(), PlannerState::kGoalReached);
  EXPECT_LT((s.odom.position - goal).norm(), 0.3);
}

// A hold command: the goal is where the vehicle already hovers, so there is nothing to plan. The
// hold must still be commanded and guarded; before, no trajectory was ever published and a walker
// walked through the vehicle (kestrel-bench-planner --hold: 2 collisions in every corridor_person
// seed).
TEST(ReplanFsm, AGoalWhereTheVehicleHoversIsCommandedAndGuarded) {
  Script s;
  const Vector3d here = s.odom.position;
  s.fsm.set_goal(here);
  const StepOutput first = s.step();
  ASSERT_TRUE(first.trajectory) << "the hold is commanded";
  EXPECT_EQ(s.fsm.state(), PlannerState::kGoalReached);
  const UniformBspline hold = first.trajectory->position_spline();
  EXPECT_LT((hold.position(hold.end_time()) - here).norm(), 1e-9);
  EXPECT_LT(hold.velocity(hold.end_time()).norm(), 1e-9);
  // The same walker as above: 6 m ahead at 1.5 m/s, straight at the vehicle.
  const double min_gap = walk_at_vehicle(s);
  EXPECT_GT(s.published.size(), 1u) << "it got out of the way";
  EXPECT_GT(min_gap, 0.2) << "the walker's surface came within " << min_gap << " m of the vehicle's centre";
}

TEST(ReplanFsm, EmergencyStopWhenNothingIsSafeThenRecovers) {
  Script s;
  s.fsm.set_goal(Vector3d(12, 0, 1));
  ASSERT_TRUE(s.step().trajectory);
  for (int k = 0; k < 60; ++k) {
    s.advance(0.02);
    s.step();
  }
  ASSERT_GT(s.odom.velocity.norm(), 1.0);
  // A 10 m ball whose surface is 0.6 m ahead, closing in at 1 m/s: no trajectory escapes it.
  const Vector3d dir = s.odom.velocity.normalized();
  s.obstacles = {sphere(s.odom.position + dir * 5.6, -dir, 5.0, s.t)};
  StepOutput out;
  const uint32_t stops_before = s.fsm.status().emergency_stops;
  double braked_at = -1.0;
  for (int k = 0; k < 40; ++k) {
    s.advance(0.02);
    const Trajectory before = s.published.back();
    out = s.step();
    if (out.status.state == PlannerState::kEmergencyStop) {
      ASSERT_TRUE(out.trajectory);
      expect_continuous(before, *out.trajectory);
      braked_at = s.t;
      break;
    }
    EXPECT_FALSE(out.trajectory) << "nothing safe exists, so nothing but a brake may be published";
  }
  ASSERT_GT(braked_at, 0.0) << out.status.last_failure;
  EXPECT_EQ(s.fsm.status().emergency_stops, stops_before + 1);
  EXPECT_FALSE(out.status.last_failure.empty());
  // The brake trajectory comes to rest.
  const UniformBspline brake = s.published.back().position_spline();
  EXPECT_LT(brake.velocity(brake.end_time()).norm(), 1e-9);
  EXPECT_LT(brake.velocity(brake.start_time() + 0.3).norm(), brake.velocity(brake.start_time()).norm());
  // The ball goes away: the machine recovers (within the brake manoeuvre's time).
  s.obstacles.clear();
  bool recovered = false;
  for (int k = 0; k < 60 && !recovered; ++k) {
    s.advance(0.02);
    out = s.step();
    recovered = out.status.state == PlannerState::kExecuting;
  }
  EXPECT_TRUE(recovered) << out.status.last_failure << " state " << to_string(out.status.state) << " replanned "
                         << out.replanned;
  EXPECT_EQ(out.reason, "recover");
}

TEST(ReplanFsm, GoalInsideAnObstacleIsRefused) {
  Script s;
  test::add_wall(s.grid, 90, 100, 45, 55);
  s.fsm.set_goal(Vector3d(4.5, 0, 1));
  const StepOutput out = s.step();
  EXPECT_FALSE(out.trajectory);
  EXPECT_EQ(out.status.state, PlannerState::kFailed);
  EXPECT_NE(out.status.last_failure.find("inside an obstacle"), std::string::npos) << out.status.last_failure;
  EXPECT_EQ(out.status.rejected_goals, 1u);
}

TEST(ReplanFsm, GoalOutsideTheMapOrNotFiniteIsRefused) {
  for (const Vector3d& goal : {Vector3d(50, 0, 1), Vector3d(1, 0, 2.95), Vector3d(kNaN, 0, 1)}) {
    Script s;
    s.fsm.set_goal(goal);
    const StepOutput out = s.step();
    EXPECT_FALSE(out.trajectory);
    EXPECT_EQ(out.status.state, PlannerState::kFailed);
    EXPECT_EQ(out.status.last_failure.rfind("goal refused", 0), 0u) << out.status.last_failure;
  }
}

TEST(ReplanFsm, RefusedGoalWhileFlyingBrakes) {
  Script s;
  s.fsm.set_goal(Vector3d(9, 0, 1));
  ASSERT_TRUE(s.step().trajectory);
  for (int k = 0; k < 40; ++k) {
    s.advance(0.02);
    s.step();
  }
  s.fsm.set_goal(Vector3d(500, 0, 1));
  s.advance(0.02);
  const Trajectory before = s.published.back();
  const StepOutput out = s.step();
  ASSERT_TRUE(out.trajectory);  // the brake
  expect_continuous(before, *out.trajectory);
  EXPECT_EQ(out.status.state, PlannerState::kFailed);
  const UniformBspline b = out.trajectory->position_spline();
  EXPECT_LT(b.velocity(b.end_time()).norm(), 1e-9);
}

TEST(ReplanFsm, BadOdometryHoldsOrBrakes) {
  Script s;
  s.fsm.set_goal(Vector3d(9, 0, 1));
  FsmInputs in = s.inputs();
  in.odometry->position.x() = kNaN;
  StepOutput out = s.step_with(in);
  EXPECT_FALSE(out.trajectory);  // idle: hold (the flight controller keeps its position)
  EXPECT_NE(out.status.last_failure.find("odometry"), std::string::npos);
  EXPECT_EQ(out.status.bad_odometry, 1u);
  // No odometry at all, then stale odometry.
  in = s.inputs();
  in.odometry.reset();
  EXPECT_FALSE(s.step_with(in).trajectory);
  s.advance(0.0);
  ASSERT_TRUE(s.step().trajectory);  // good odometry: it plans
  for (int k = 0; k < 30; ++k) {
    s.advance(0.02);
    s.step();
  }
  // NaN velocity while flying: brake from the commanded state.
  s.advance(0.02);
  in = s.inputs();
  in.odometry->velocity.y() = kNaN;
  const Trajectory before = s.published.back();
  out = s.step_with(in);
  ASSERT_TRUE(out.trajectory);
  EXPECT_EQ(out.status.state, PlannerState::kEmergencyStop);
  expect_continuous(before, *out.trajectory);
  // Stale odometry keeps it braking, without new trajectories.
  s.advance(0.5);
  in = s.inputs();
  in.odometry->stamp_s = s.t - 1.0;
  out = s.step_with(in);
  EXPECT_FALSE(out.trajectory);
  EXPECT_NE(out.status.last_failure.find("stale"), std::string::npos);
}

TEST(ReplanFsm, MissingOrStaleMapStopsPlanning) {
  Script s;
  s.fsm.set_goal(Vector3d(9, 0, 1));
  FsmInputs in = s.inputs();
  in.grid = nullptr;
  StepOutput out = s.step_with(in);
  EXPECT_FALSE(out.trajectory);
  EXPECT_NE(out.status.last_failure.find("local map"), std::string::npos);
  in = s.inputs();
  in.grid_stamp_s = s.t - 10.0;
  EXPECT_FALSE(s.step_with(in).trajectory);
  EXPECT_EQ(s.fsm.status().stale_map, 2u);
  ASSERT_TRUE(s.step().trajectory);
  for (int k = 0; k < 30; ++k) {
    s.advance(0.02);
    s.step();
  }
  s.advance(0.02);
  in = s.inputs();
  in.grid = nullptr;
  out = s.step_with(in);
  ASSERT_TRUE(out.trajectory);  // brake: it cannot vouch for the way ahead any more
  EXPECT_EQ(out.status.state, PlannerState::kEmergencyStop);
}

TEST(ReplanFsm, DegenerateEllipsoidsAreRepairedAndAvoided) {
  Script s;
  s.fsm.set_goal(Vector3d(4, 0, 1));
  MovingEllipsoid flat = sphere(Vector3d(2, 0, 1), Vector3d::Zero(), 0.0, 0.0);  // all axes zero
  flat.semi_axes = Vector3d(0.0, -1.0, kNaN);
  MovingEllipsoid bad_rot = sphere(Vector3d(-3, 3, 1), Vector3d(kNaN, 0, 0), 0.4, 0.0);
  bad_rot.rotation(0, 0) = kNaN;
  MovingEllipsoid nowhere = sphere(Vector3d(kNaN, 0, 0), Vector3d::Zero(), 0.5, 0.0);
  s.obstacles = {flat, bad_rot, nowhere};
  const StepOutput out = s.step();
  ASSERT_TRUE(out.trajectory) << out.status.last_failure;
  EXPECT_EQ(out.status.repaired_obstacles, 4u);  // flat axes, bad rotation, bad velocity, dropped
  // The flat one became a 0.2 m ball on the straight line; the trajectory goes around it.
  ObstacleSanitizeReport report;
  const auto repaired = sanitize_obstacles(s.obstacles, ReplanConfig{}.obstacles, &report);
  ASSERT_EQ(repaired.size(), 2u);
  const PredictedObstacles obs(repaired, 0.0);
  const UniformBspline b = out.trajectory->position_spline();
  EXPECT_TRUE(check_trajectory(b, b.start_time(), b.end_time(), &s.grid, &obs, TrajectoryCheckConfig{})
                  .collision_free());
}

TEST(InputChecks, SanitizeRepairsConservatively) {
  MovingEllipsoid thin = sphere(Vector3d(1, 2, 3), Vector3d(1, 0, 0), 0.5, 7.0);
  thin.semi_axes = Vector3d(0.5, 0.05, kNaN);
  MovingEllipsoid skew = sphere(Vector3d(0, 0, 0), Vector3d::Zero(), 0.3, 0.0);
  skew.semi_axes = Vector3d(0.3, 0.4, 1.0);
  skew.rotation << 1, 0.5, 0, 0, 1, 0, 0, 0, 1;  // not a rotation
  MovingEllipsoid fast = sphere(Vector3d(0, 0, 0), Vector3d(100, 0, 0), 0.3, 0.0);
  ObstacleSanitizeReport r;
  const auto out = sanitize_obstacles({thin, skew, fast}, ObstacleSanitizeConfig{}, &r);
  ASSERT_EQ(out.size(), 3u);
  EXPECT_EQ(out[0].semi_axes, Vector3d(0.5, 0.2, 0.5));  // tiny -> min, NaN -> largest valid
  EXPECT_EQ(out[1].semi_axes, Vector3d(1.0, 1.0, 1.0));  // sphere of the largest axis
  EXPECT_TRUE(out[1].rotation.isIdentity());
  EXPECT_EQ(out[2].velocity, Vector3d::Zero());
  EXPECT_EQ(r.repaired_axes, 1);
  EXPECT_EQ(r.repaired_rotation, 1);
  EXPECT_EQ(r.unknown_velocity, 1);
  EXPECT_FALSE(r.describe().empty());
}

}  // namespace
}  // namespace kestrel::planning
