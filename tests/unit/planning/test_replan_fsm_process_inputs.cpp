// What kestrel-planner adds to the replan state machine, driven with scripted inputs: required
// obstacles going stale, plans that join the bridge's commanded state (its hold, its extrapolated
// setpoints, our own trajectory while it flies it), no brake while the bridge flies its own rule,
// the period slack of a timer-driven caller, turning to face the goal first, and tracking errors
// while the commanded stream is known.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "kestrel/planning/replan_fsm.hpp"
#include "fsm_test_config.hpp"

namespace kestrel::planning {
namespace {

using Eigen::Vector3d;

// ------------------------------------------------------------------------------------------
// The state machine with the process's inputs

PlannerConfig planner_config() { return test::planner_config_in_band(0.5, 2.0); }
ReplanConfig replan_config() { return test::replan_config_in_room(); }

struct World {
  mapping::LocalGrid grid{Vector3d(-5, -5, 0), 0.1, Eigen::Vector3i(200, 100, 30), 0.3};
  std::vector<MovingEllipsoid> obstacles;
  double t = 100.0;
  Odometry odom;
  World() {
    odom.position = Vector3d(0, 0, 1);
    odom.stamp_s = t;
  }
  // The clock at t_s and the vehicle exactly on spline there, as if it flew it.
  void fly_along(const UniformBspline& spline, double t_s) {
    t = t_s;
    odom.position = spline.position(t);
    odom.velocity = spline.velocity(t);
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
};

TEST(PlannerFsmInputs, RequiredObstaclesMissingOrStaleStopPlanningAndBrake) {
  ReplanConfig rc = replan_config();
  rc.obstacles_required = true;
  rc.obstacles_timeout_s = 0.3;
  ReplanFsm fsm(planner_config(), rc);
  World w;
  fsm.set_goal(Vector3d(8, 0, 1));
  FsmInputs in = w.inputs();  // no obstacle list yet
  StepOutput out = fsm.step(in);
  EXPECT_FALSE(out.trajectory);
  EXPECT_EQ(out.status.last_failure, "moving obstacles missing or stale");
  EXPECT_EQ(out.status.stale_obstacles, 1u);
  EXPECT_EQ(out.status.state, PlannerState::kPlanning);

  in.obstacles_stamp_s = w.t - 0.05;  // fresh
  out = fsm.step(in);
  ASSERT_TRUE(out.trajectory) << out.status.last_failure;
  EXPECT_EQ(out.status.state, PlannerState::kExecuting);

  // 1 s into the flight the list stops coming: 0.31 s after its stamp the vehicle brakes.
  const Trajectory flying = *out.trajectory;
  const UniformBspline spline = flying.position_spline();
  w.fly_along(spline, w.t + 1.0);
  in = w.inputs();
  in.obstacles_stamp_s = w.t - 0.31;
  out = fsm.step(in);
  ASSERT_TRUE(out.trajectory);
  EXPECT_EQ(out.status.state, PlannerState::kEmergencyStop);
  EXPECT_EQ(out.status.last_failure, "moving obstacles missing or stale");
  EXPECT_EQ(out.status.stale_obstacles, 2u);
  const UniformBspline brake = out.trajectory->position_spline();
  // Continuous with what was flown at its start, and at rest at its end.
  EXPECT_LT((brake.position(brake.start_time()) - spline.position(brake.start_time())).norm(), 1e-9);
  EXPECT_LT((brake.velocity(brake.start_time()) - spline.velocity(brake.start_time())).norm(), 1e-9);
  EXPECT_LT(brake.velocity(brake.end_time()).norm(), 1e-9);
}

TEST(PlannerFsmInputs, ObstaclesNotRequiredByDefault) {
  ReplanFsm fsm(planner_config(), replan_config());
  World w;
  fsm.set_goal(Vector3d(8, 0, 1));
  const StepOutput out = fsm.step(w.inputs());  // no obstacle stamp at all
  ASSERT_TRUE(out.trajectory) << out.status.last_failure;
  EXPECT_EQ(out.status.stale_obstacles, 0u);
}

// Not required, a list that is stamped and stale is not used (kestrel-planner hands every list
// over with its stamp; the state machine judges its age): a walker standing on the straight line
// is avoided while his list is fresh and planned through once it is 0.31 s old (timeout 0.3 s).
TEST(PlannerFsmInputs, AStaleObstacleListThatIsNotRequiredIsNotUsed) {
  for (double age_s : {0.05, 0.31}) {
    ReplanFsm fsm(planner_config(), replan_config());
    World w;
    MovingEllipsoid walker;
    walker.position = Vector3d(2, 0, 1);
    walker.semi_axes = Vector3d(0.6, 0.6, 1.5);
    walker.stamp = w.t - age_s;
    w.obstacles = {walker};
    fsm.set_goal(Vector3d(4, 0, 1));
    FsmInputs in = w.inputs();
    in.obstacles_stamp_s = w.t - age_s;
    const StepOutput out = fsm.step(in);
    ASSERT_TRUE(out.trajectory) << out.status.last_failure;
    EXPECT_EQ(out.inputs.obstacles_usable(), age_s < 0.3);
    const UniformBspline s = out.trajectory->position_spline();
    double closest = 1e9;
    for (double t = s.start_time(); t <= s.end_time(); t += 0.01)
      closest = std::min(closest, (s.position(t) - walker.position).head<2>().norm());
    if (age_s < 0.3) {
      EXPECT_GT(closest, 0.6) << "around him";
    } else {
      EXPECT_LT(closest, 0.1) << "straight through where he stood";
    }
  }
}

// Position and velocity at the trajectory's start.
std::pair<Vector3d, Vector3d> start_state(const Trajectory& t) {
  const UniformBspline s = t.position_spline();
  return {s.position(t.start_time_s), s.velocity(t.start_time_s)};
}

TEST(PlannerFsmInputs, PlansStartFromTheBridgesHoldNotFromOdometry) {
  ReplanFsm fsm(planner_config(), replan_config());
  World w;
  w.odom.position = Vector3d(0.08, -0.05, 0.97);  // the vehicle a few cm off the hold point
  fsm.set_goal(Vector3d(8, 0, 1));
  FsmInputs in = w.inputs();
  CommandedState hold;
  hold.stamp_s = w.t - 0.01;
  hold.position = Vector3d(0, 0, 1);
  hold.yaw_rad = 0.5;
  in.commanded = hold;
  const StepOutput out = fsm.step(in);
  ASSERT_TRUE(out.trajectory) << out.status.last_failure;
  const auto [p, v] = start_state(*out.trajectory);
  EXPECT_LT((p - Vector3d(0, 0, 1)).norm(), 1e-9);
  EXPECT_LT(v.norm(), 1e-9);
  ASSERT_FALSE(out.trajectory->yaw_control_points.empty());
  EXPECT_NEAR(out.trajectory->yaw_spline()->evaluate(out.trajectory->start_time_s), 0.5, 1e-9);
}

TEST(PlannerFsmInputs, CommandedStatesAreExtrapolatedToTheStartTime) {
  World w;
  const double latency = ReplanConfig{}.latency_s;  // 0.05 s
  struct Case {
    Vector3d v, a;
    double age_s;
    Vector3d p_expected, v_expected;
  };
  // Take-off climb at 0.7 m/s, 0.02 s old: dt = 0.07 s.
  // Brake from 2 m/s at 4 m/s^2: dt = 0.05 s -> p + 2 * 0.05 - 2 * 0.05^2 = +0.095 m, v 1.8 m/s.
  // Brake from 0.1 m/s at 4 m/s^2: stops after 0.025 s at +0.1 * 0.025 - 2 * 0.025^2 = +0.00125 m.
  const Case cases[] = {
      {Vector3d(0, 0, 0.7), Vector3d::Zero(), 0.02, Vector3d(0, 0, 1.049), Vector3d(0, 0, 0.7)},
      {Vector3d(2, 0, 0), Vector3d(-4, 0, 0), 0.0, Vector3d(0.095, 0, 1), Vector3d(1.8, 0, 0)},
      {Vector3d(0.1, 0, 0), Vector3d(-4, 0, 0), 0.0, Vector3d(0.00125, 0, 1), Vector3d::Zero()},
  };
  for (const Case& c : cases) {
    ReplanFsm fsm(planner_config(), replan_config());
    fsm.set_goal(Vector3d(8, 0, 1));
    FsmInputs in = w.inputs();
    CommandedState cmd;
    cmd.stamp_s = w.t - c.age_s;
    cmd.position = Vector3d(0, 0, 1);
    cmd.velocity = c.v;
    cmd.acceleration = c.a;
    in.commanded = cmd;
    const StepOutput out = fsm.step(in);
    ASSERT_TRUE(out.trajectory) << out.status.last_failure;
    EXPECT_DOUBLE_EQ(out.trajectory->start_time_s, w.t + latency);
    const auto [p, v] = start_state(*out.trajectory);
    EXPECT_LT((p - c.p_expected).norm(), 1e-9) << p.transpose();
    EXPECT_LT((v - c.v_expected).norm(), 1e-9) << v.transpose();
  }
}

TEST(PlannerFsmInputs, OwnTrajectoryWinsWhileTheBridgeFliesItAndStaleCommandsAreIgnored) {
  ReplanFsm fsm(planner_config(), replan_config());
  World w;
  fsm.set_goal(Vector3d(8, 0, 1));
  StepOutput out = fsm.step(w.inputs());
  ASSERT_TRUE(out.trajectory);
  const Trajectory first = *out.trajectory;
  const UniformBspline s = first.position_spline();

  // 0.5 s on, the bridge samples our trajectory (from_planner) -- its numbers, 2 cm off, do not
  // matter: the plan continues our own curve exactly.
  w.fly_along(s, w.t + 0.5);
  FsmInputs in = w.inputs();
  CommandedState cmd;
  cmd.stamp_s = w.t;
  cmd.position = s.position(w.t) + Vector3d(0, 0.02, 0);
  cmd.velocity = s.velocity(w.t);
  cmd.from_planner = true;
  in.commanded = cmd;
  out = fsm.step(in);
  ASSERT_TRUE(out.trajectory) << out.status.last_failure;
  EXPECT_LT((start_state(*out.trajectory).first - s.position(w.t + 0.05)).norm(), 1e-9);
  const Trajectory second = *out.trajectory;

  // A bridge hold 0.3 s old (odometry timeout 0.2 s) is not trusted either.
  const UniformBspline s2 = second.position_spline();
  w.fly_along(s2, w.t + 0.1);
  in = w.inputs();
  cmd.from_planner = false;
  cmd.stamp_s = w.t - 0.3;
  cmd.position = Vector3d(0, 0, 1);
  cmd.velocity.setZero();
  in.commanded = cmd;
  out = fsm.step(in);
  ASSERT_TRUE(out.trajectory) << out.status.last_failure;
  EXPECT_LT((start_state(*out.trajectory).first - s2.position(w.t + 0.05)).norm(), 1e-9);
}

TEST(PlannerFsmInputs, NoBrakeIsPublishedWhileTheBridgeFliesItsOwnRule) {
  ReplanFsm fsm(planner_config(), replan_config());
  World w;
  fsm.set_goal(Vector3d(8, 0, 1));
  StepOutput out = fsm.step(w.inputs());
  ASSERT_TRUE(out.trajectory);
  const UniformBspline s = out.trajectory->position_spline();
  w.t += 0.5;
  // Odometry goes stale while the bridge holds on its own (it never started following).
  FsmInputs in = w.inputs();
  CommandedState hold;
  hold.stamp_s = w.t;
  hold.position = Vector3d(0, 0, 1);
  in.commanded = hold;
  out = fsm.step(in);
  EXPECT_FALSE(out.trajectory);
  EXPECT_EQ(out.status.state, PlannerState::kEmergencyStop);
  EXPECT_EQ(out.status.last_failure, "odometry invalid or stale");
  // The same while the bridge flies our trajectory: a brake joining it is published.
  ReplanFsm fsm2(planner_config(), replan_config());
  World w2;
  fsm2.set_goal(Vector3d(8, 0, 1));
  ASSERT_TRUE(fsm2.step(w2.inputs()).trajectory);
  w2.t += 0.5;
  in = w2.inputs();
  hold.stamp_s = w2.t;
  hold.position = s.position(w2.t);
  hold.velocity = s.velocity(w2.t);
  hold.from_planner = true;
  in.commanded = hold;
  out = fsm2.step(in);
  ASSERT_TRUE(out.trajectory);
  EXPECT_EQ(out.status.state, PlannerState::kEmergencyStop);
  const UniformBspline b = out.trajectory->position_spline();
  EXPECT_LT((b.position(b.start_time()) - s.position(b.start_time())).norm(), 1e-9);
}

TEST(PlannerFsmInputs, PeriodSlackLetsATimerDrivenReplanComeHalfAStepEarly) {
  ReplanConfig rc = replan_config();
  rc.period_slack_s = 0.5 / 30.0;  // kestrel-planner at 30 Hz steps
  ReplanFsm fsm(planner_config(), rc);
  World w;
  fsm.set_goal(Vector3d(8, 0, 1));
  StepOutput out = fsm.step(w.inputs());
  ASSERT_TRUE(out.trajectory);
  const UniformBspline s = out.trajectory->position_spline();
  const double t0 = w.t;
  auto at = [&](double dt) {
    w.fly_along(s, t0 + dt);
    return w.inputs();
  };
  out = fsm.step(at(0.08));  // 0.1 - 0.0167 = 0.0833 s not yet reached
  EXPECT_FALSE(out.replanned);
  out = fsm.step(at(0.085));
  EXPECT_TRUE(out.replanned);
  EXPECT_EQ(out.reason, "period");
}

TEST(PlannerFsmInputs, APeriodicReplanWaitsForTheNextObstacleListUpToTheWait) {
  ReplanConfig rc = replan_config();
  rc.obstacles_required = true;
  rc.fresh_obstacles_wait_s = 0.05;
  ReplanFsm fsm(planner_config(), rc);
  World w;
  fsm.set_goal(Vector3d(8, 0, 1));
  FsmInputs first = w.inputs();
  first.obstacles_stamp_s = w.t - 0.01;
  StepOutput out = fsm.step(first);  // the goal's first plan does not wait
  ASSERT_TRUE(out.trajectory) << out.status.last_failure;
  const UniformBspline s = out.trajectory->position_spline();
  const double t0 = w.t;
  auto at = [&](double dt, double list_stamp_dt) {
    w.fly_along(s, t0 + dt);
    FsmInputs in = w.inputs();
    in.obstacles_stamp_s = t0 + list_stamp_dt;
    return in;
  };
  // Due at 0.1 s, but the newest list is the one the last plan used: wait.
  out = fsm.step(at(0.10, -0.01));
  EXPECT_FALSE(out.replanned);
  // A list arrives (stamped 0.11 s): replan on it at once.
  out = fsm.step(at(0.12, 0.11));
  EXPECT_TRUE(out.replanned);
  EXPECT_EQ(out.reason, "period");
  // Due again at 0.22 s; no new list through 0.2699 s (0.1499 s after the attempt)...
  out = fsm.step(at(0.22, 0.11));
  EXPECT_FALSE(out.replanned);
  out = fsm.step(at(0.2699, 0.11));
  EXPECT_FALSE(out.replanned);
  // ... and at period + wait it replans on the list it has.
  out = fsm.step(at(0.2701, 0.11));
  EXPECT_TRUE(out.replanned);
  EXPECT_EQ(out.reason, "period");
}

TEST(PlannerFsmInputs, WithoutRequiredObstaclesAPeriodicReplanDoesNotWait) {
  ReplanConfig rc = replan_config();
  rc.fresh_obstacles_wait_s = 0.05;  // read only when obstacles are required
  ReplanFsm fsm(planner_config(), rc);
  World w;
  fsm.set_goal(Vector3d(8, 0, 1));
  StepOutput out = fsm.step(w.inputs());
  ASSERT_TRUE(out.trajectory);
  const UniformBspline s = out.trajectory->position_spline();
  w.fly_along(s, w.t + 0.1);
  out = fsm.step(w.inputs());
  EXPECT_TRUE(out.replanned);
  EXPECT_EQ(out.reason, "period");
}

// ------------------------------------------------------------------------------------------
// Turning to face the goal first; tracking errors while the commanded stream is known

TEST(PlannerFsmTurnFirst, AtRestAGoalBehindIsFacedBeforeFlying) {
  ReplanConfig rc = replan_config();
  rc.yaw.turn_first_rad = 40.0 * M_PI / 180.0;
  ReplanFsm fsm(planner_config(), rc);
  World w;
  const Vector3d goal(-5, 1, 1);  // 168.7 degrees off the heading (yaw 0)
  const double heading = std::atan2(1.0, -5.0);
  fsm.set_goal(goal);
  StepOutput out = fsm.step(w.inputs());
  ASSERT_TRUE(out.trajectory);
  EXPECT_EQ(out.status.state, PlannerState::kPlanning);
  EXPECT_EQ(out.status.last_failure.rfind("turning toward the goal first", 0), 0u) << out.status.last_failure;
  const Trajectory turn = *out.trajectory;
  const UniformBspline s = turn.position_spline();
  EXPECT_LT((s.position(s.end_time()) - Vector3d(0, 0, 1)).norm(), 1e-12);  // in place
  const auto yaw = turn.yaw_spline();
  ASSERT_TRUE(yaw);
  EXPECT_NEAR(yaw->evaluate(turn.start_time_s), 0.0, 1e-12);
  EXPECT_NEAR(yaw->evaluate(s.end_time()), heading, 1e-9);  // the shorter way: +168.7 degrees
  for (std::size_t i = 1; i < turn.yaw_control_points.size(); ++i)
    EXPECT_LE(std::abs(turn.yaw_control_points[i] - turn.yaw_control_points[i - 1]),
              rc.yaw.max_rate_radps * turn.knot_span_s + 1e-12);
  // While the heading is still off, nothing flies.
  w.t += 0.5;
  w.odom.stamp_s = w.t;
  w.odom.yaw_rad = 1.5;  // 78.7 degrees off
  out = fsm.step(w.inputs());
  EXPECT_EQ(out.status.state, PlannerState::kPlanning);
  if (out.trajectory) {
    EXPECT_LT((out.trajectory->control_points.back() - Vector3d(0, 0, 1)).norm(), 1e-12);
  }
  // Within 40 degrees: the plan, its yaw continuing the turn's.
  w.t += 1.0;
  w.odom.stamp_s = w.t;
  w.odom.yaw_rad = heading - 0.5;  // 28.6 degrees off
  const Trajectory last_turn = fsm.current_trajectory().value();
  out = fsm.step(w.inputs());
  ASSERT_TRUE(out.trajectory) << out.status.last_failure;
  EXPECT_EQ(out.status.state, PlannerState::kExecuting);
  const UniformBspline p = out.trajectory->position_spline();
  EXPECT_LT((p.position(p.end_time()) - goal).norm(), (Vector3d(0, 0, 1) - goal).norm() - 1.0);
  EXPECT_NEAR(out.trajectory->yaw_spline()->evaluate(out.trajectory->start_time_s),
              last_turn.yaw_spline()->evaluate(out.trajectory->start_time_s), 1e-9);
}

TEST(PlannerFsmTurnFirst, ASlowVehicleStopsExactlyFromItsStateWhileTurning) {
  ReplanConfig rc = replan_config();
  rc.yaw.turn_first_rad = 40.0 * M_PI / 180.0;
  ReplanFsm fsm(planner_config(), rc);
  World w;
  fsm.set_goal(Vector3d(-5, 0.5, 1));
  FsmInputs in = w.inputs();
  CommandedState c;  // the bridge still finishing a stop: 0.2 m/s along +x, braking at 1 m/s^2
  c.stamp_s = w.t;
  c.position = Vector3d(0, 0, 1);
  c.velocity = Vector3d(0.2, 0, 0);
  c.acceleration = Vector3d(-1, 0, 0);
  in.commanded = c;
  const StepOutput out = fsm.step(in);
  ASSERT_TRUE(out.trajectory);
  EXPECT_EQ(out.status.state, PlannerState::kPlanning);
  const UniformBspline s = out.trajectory->position_spline();
  const double t0 = out.trajectory->start_time_s;
  // Commanded state 0.05 s on: v = 0.2 - 0.05 = 0.15 m/s, p = 0.2 * 0.05 - 0.5 * 0.05^2 = 0.00875 m.
  EXPECT_LT((s.position(t0) - Vector3d(0.00875, 0, 1)).norm(), 1e-9);
  EXPECT_LT((s.velocity(t0) - Vector3d(0.15, 0, 0)).norm(), 1e-9);
  EXPECT_LT(s.velocity(s.end_time()).norm(), 1e-9);
  EXPECT_LT(s.position(s.end_time()).x(), 0.05);  // stops within a few centimetres
  EXPECT_EQ(out.trajectory->yaw_control_points.size(), out.trajectory->control_points.size());
  // Facing the goal from where the plan starts.
  EXPECT_NEAR(out.trajectory->yaw_spline()->evaluate(s.end_time()), std::atan2(0.5, -5.0 - 0.00875), 1e-9);
}

TEST(PlannerFsmTurnFirst, OffAtZeroAndNotWhileMoving) {
  ReplanConfig r = replan_config();
  r.yaw.turn_first_rad = 0.0;  // off (the shipped default is 40 degrees)
  ReplanFsm fsm(planner_config(), r);
  World w;
  fsm.set_goal(Vector3d(-5, 1, 1));
  const StepOutput out = fsm.step(w.inputs());
  ASSERT_TRUE(out.trajectory);
  EXPECT_EQ(out.status.state, PlannerState::kExecuting);
  EXPECT_GT((out.trajectory->control_points.back() - Vector3d(0, 0, 1)).norm(), 1.0);
}

TEST(PlannerFsmInputs, ATrackingErrorDoesNotRestartFromOdometryWhileTheCommandsAreKnown) {
  for (bool with_commands : {false, true}) {
    ReplanFsm fsm(planner_config(), replan_config());
    World w;
    fsm.set_goal(Vector3d(8, 0, 1));
    StepOutput out = fsm.step(w.inputs());
    ASSERT_TRUE(out.trajectory);
    const UniformBspline s = out.trajectory->position_spline();
    w.t += 0.5;
    w.odom.position = s.position(w.t) + Vector3d(0, 0.8, 0);  // 0.8 m off (limit 0.5 m)
    w.odom.velocity = s.velocity(w.t);
    w.odom.stamp_s = w.t;
    FsmInputs in = w.inputs();
    if (with_commands) {
      CommandedState c;
      c.stamp_s = w.t;
      c.position = s.position(w.t);
      c.velocity = s.velocity(w.t);
      c.from_planner = true;
      in.commanded = c;
    }
    out = fsm.step(in);
    ASSERT_TRUE(out.trajectory) << out.status.last_failure;
    const Vector3d p0 = start_state(*out.trajectory).first;
    if (with_commands) {
      EXPECT_EQ(out.reason, "period");
      EXPECT_LT((p0 - s.position(w.t + 0.05)).norm(), 1e-9);  // joins the commanded stream
    } else {
      EXPECT_EQ(out.reason, "tracking error");
      EXPECT_LT((p0 - (w.odom.position + w.odom.velocity * 0.05)).norm(), 1e-9);  // the library's rule
    }
  }
}
}  // namespace
}  // namespace kestrel::planning
