// kestrel-planner's logic below DDS, with hand-worked values: the message conversions
// (process/planner_messages.hpp), which setpoints sample the planner's own trajectories
// (process/published_trajectories.hpp), what the process adds to the state machine —
// required obstacles going stale, plans that join the bridge's commanded state, the period
// slack of a timer-driven caller —, brakes the bridge accepts, and the parameter file's
// process keys.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

#include "kestrel/planning/brake.hpp"
#include "kestrel/planning/planner_parameters.hpp"
#include "kestrel/planning/replan_fsm.hpp"
#include "kestrel/runtime/convert.hpp"
#include "planner_messages.hpp"
#include "published_trajectories.hpp"

namespace kestrel::planning {
namespace {

using Eigen::Vector3d;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
const double kHalfSqrt2 = std::sqrt(0.5);

// ------------------------------------------------------------------------------------------
// Messages

nav_msgs::msg::Odometry odometry_msg() {
  nav_msgs::msg::Odometry m;
  m.header().frame_id("world");
  m.header().stamp(runtime::to_time_msg(100.25));
  m.pose().pose().position(runtime::to_point(Vector3d(1, 2, 3)));
  // Yaw +90 degrees: body x (forward) points along world +y.
  m.pose().pose().orientation().w(kHalfSqrt2);
  m.pose().pose().orientation().z(kHalfSqrt2);
  m.twist().twist().linear(runtime::to_vector3(Vector3d(1.0, 0.5, 0.2)));  // body FLU
  return m;
}

TEST(PlannerMessages, OdometryVelocityIsRotatedFromTheBodyIntoTheWorld) {
  Odometry o;
  ASSERT_EQ(msgs::from_msg(odometry_msg(), &o), "");
  EXPECT_DOUBLE_EQ(o.stamp_s, 100.25);
  EXPECT_EQ(o.position, Vector3d(1, 2, 3));
  // R_z(90°) (1, 0.5, 0.2) = (-0.5, 1, 0.2).
  EXPECT_LT((o.velocity - Vector3d(-0.5, 1.0, 0.2)).norm(), 1e-12);
  EXPECT_NEAR(o.yaw_rad, M_PI / 2, 1e-12);
}

TEST(PlannerMessages, BadOdometryIsRefusedWithAReason) {
  Odometry o;
  auto m = odometry_msg();
  m.pose().pose().position().x(kNaN);
  EXPECT_NE(msgs::from_msg(m, &o).find("position"), std::string::npos);
  m = odometry_msg();
  m.pose().pose().orientation().w(2.0);  // norm 2.12
  EXPECT_NE(msgs::from_msg(m, &o).find("quaternion"), std::string::npos);
  m = odometry_msg();
  m.twist().twist().linear().y(std::numeric_limits<double>::infinity());
  EXPECT_NE(msgs::from_msg(m, &o).find("velocity"), std::string::npos);
  m = odometry_msg();
  m.header().frame_id("odom");
  EXPECT_NE(msgs::from_msg(m, &o).find("frame"), std::string::npos);
}

kestrel_msgs::msg::LocalMap map_msg() {
  // 4 x 3 x 2 voxels of 0.5 m = 24 bits = 3 bytes; voxel (1, 2, 1) occupied and inflated:
  // bit 1 + 4 * (2 + 3 * 1) = 21 = byte 2, bit 5.
  kestrel_msgs::msg::LocalMap m;
  m.header().frame_id("world");
  m.header().stamp(runtime::to_time_msg(50.5));
  m.origin(runtime::to_point(Vector3d(-1, -1, 0)));
  m.resolution_m(0.5f);
  m.size_x(4);
  m.size_y(3);
  m.size_z(2);
  m.inflation_m(0.25f);
  m.occupied({0, 0, 1 << 5});
  m.inflated({0, 0, 1 << 5});
  m.unknown({0xFF, 0xFF, 0xFF});
  return m;
}

TEST(PlannerMessages, LocalMapBecomesTheMappingLibrarysGrid) {
  std::shared_ptr<const mapping::LocalGrid> grid;
  double stamp = 0;
  ASSERT_EQ(msgs::from_msg(map_msg(), 1000, &grid, &stamp), "");
  ASSERT_TRUE(grid);
  EXPECT_DOUBLE_EQ(stamp, 50.5);
  // Voxel (1, 2, 1) spans [-0.5, 0) x [0, 0.5) x [0.5, 1).
  EXPECT_TRUE(grid->occupied(Vector3d(-0.25, 0.25, 0.75)));
  EXPECT_TRUE(grid->inflated(Vector3d(-0.25, 0.25, 0.75)));
  EXPECT_FALSE(grid->inflated(Vector3d(0.25, 0.25, 0.75)));  // voxel (2, 2, 1)
  EXPECT_FALSE(grid->inflated(Vector3d(-0.25, 0.25, 0.25)));  // voxel (1, 2, 0)
}

TEST(PlannerMessages, MalformedLocalMapsAreRefusedBeforeAllocating) {
  std::shared_ptr<const mapping::LocalGrid> grid;
  double stamp = 0;
  auto m = map_msg();
  m.inflated({0, 0});
  EXPECT_NE(msgs::from_msg(m, 1000, &grid, &stamp).find("expected 3"), std::string::npos);
  m = map_msg();
  m.size_z(0);
  EXPECT_NE(msgs::from_msg(m, 1000, &grid, &stamp).find("empty"), std::string::npos);
  m = map_msg();
  m.size_x(1u << 31);  // 2^31 x 3 x 2: refused by the count, nothing allocated
  m.size_y(1u << 31);
  EXPECT_NE(msgs::from_msg(m, 1000, &grid, &stamp).find("exceed"), std::string::npos);
  m = map_msg();
  m.resolution_m(0.0f);
  EXPECT_NE(msgs::from_msg(m, 1000, &grid, &stamp).find("resolution"), std::string::npos);
  m = map_msg();
  m.origin().y(kNaN);
  EXPECT_NE(msgs::from_msg(m, 1000, &grid, &stamp).find("origin"), std::string::npos);
  m = map_msg();
  EXPECT_NE(msgs::from_msg(m, 23, &grid, &stamp).find("exceed"), std::string::npos);  // 24 > 23
  EXPECT_FALSE(grid);
}

kestrel_msgs::msg::Obstacle obstacle(uint8_t classification, double inflation) {
  kestrel_msgs::msg::Obstacle o;
  o.classification(classification);
  o.position(runtime::to_point(Vector3d(3, 4, 0.9)));
  o.velocity(runtime::to_vector3(Vector3d(-1, 0, 0)));
  o.semi_axes(runtime::to_vector3(Vector3d(0.3, 0.2, 0.9)));
  o.inflation_m(static_cast<float>(inflation));
  o.orientation().w(kHalfSqrt2);
  o.orientation().z(kHalfSqrt2);
  return o;
}

TEST(PlannerMessages, ObstaclesBecomeInflatedMovingEllipsoidsAtTheListsStamp) {
  namespace C = kestrel_msgs::msg::Obstacle_Constants;
  kestrel_msgs::msg::ObstacleArray m;
  m.header().frame_id("world");
  m.header().stamp(runtime::to_time_msg(20.125));
  m.obstacles({obstacle(C::CLASS_DYNAMIC, 0.2), obstacle(C::CLASS_STATIC, 0.2), obstacle(C::CLASS_UNKNOWN, 0.5)});
  msgs::ObstacleList list;
  ASSERT_EQ(msgs::from_msg(m, 0.35, &list), "");
  EXPECT_DOUBLE_EQ(list.stamp_s, 20.125);
  EXPECT_EQ(list.skipped_static, 1);
  ASSERT_EQ(list.ellipsoids.size(), 2u);
  const MovingEllipsoid& a = list.ellipsoids[0];
  EXPECT_DOUBLE_EQ(a.stamp, 20.125);
  EXPECT_EQ(a.position, Vector3d(3, 4, 0.9));
  EXPECT_EQ(a.velocity, Vector3d(-1, 0, 0));
  // max(0.2, 0.35) = 0.35 on every axis (float inflation_m, so not exactly).
  EXPECT_LT((a.semi_axes - Vector3d(0.65, 0.55, 1.25)).norm(), 1e-12);
  EXPECT_LT((list.ellipsoids[1].semi_axes - Vector3d(0.8, 0.7, 1.4)).norm(), 1e-7);  // its own 0.5 wins
  // Yaw 90°: the ellipsoid's x axis along world y.
  EXPECT_LT((a.rotation.col(0) - Vector3d(0, 1, 0)).norm(), 1e-12);
  // Centre at t: position + (t - stamp) v.
  EXPECT_LT((a.center_at(21.125) - Vector3d(2, 4, 0.9)).norm(), 1e-12);
}

TEST(PlannerMessages, DegenerateObstaclesPassForRepairButBadListsAreRefused) {
  namespace C = kestrel_msgs::msg::Obstacle_Constants;
  kestrel_msgs::msg::ObstacleArray m;
  m.header().stamp(runtime::to_time_msg(20.0));  // empty frame: world
  auto o = obstacle(C::CLASS_DYNAMIC, kNaN);
  o.orientation().w(0.0);
  o.orientation().z(0.0);  // zero quaternion
  m.obstacles({o});
  msgs::ObstacleList list;
  ASSERT_EQ(msgs::from_msg(m, 0.35, &list), "");
  ASSERT_EQ(list.ellipsoids.size(), 1u);
  EXPECT_FALSE(list.ellipsoids[0].rotation.allFinite());              // sanitize_obstacles repairs it
  EXPECT_LT((list.ellipsoids[0].semi_axes - Vector3d(0.65, 0.55, 1.25)).norm(), 1e-12);  // NaN inflation: 0
  ObstacleSanitizeReport report;
  const auto repaired = sanitize_obstacles(list.ellipsoids, ObstacleSanitizeConfig{}, &report);
  EXPECT_EQ(report.repaired_rotation, 1);
  ASSERT_EQ(repaired.size(), 1u);
  EXPECT_NEAR(repaired[0].semi_axes.minCoeff(), 1.25, 1e-12);  // the enclosing sphere

  m.header().frame_id("camera_depth_optical_frame");
  EXPECT_NE(msgs::from_msg(m, 0.35, &list).find("frame"), std::string::npos);
  m.header().frame_id("world");
  m.header().stamp(builtin_interfaces::msg::Time{});
  EXPECT_NE(msgs::from_msg(m, 0.35, &list).find("zero stamp"), std::string::npos);
}

TEST(PlannerMessages, GoalsInTheWorldFrameOnly) {
  geometry_msgs::msg::PoseStamped g;
  g.pose().position(runtime::to_point(Vector3d(5, -2, 1.5)));
  Vector3d goal;
  ASSERT_EQ(msgs::from_msg(g, &goal), "");
  EXPECT_EQ(goal, Vector3d(5, -2, 1.5));
  g.pose().position().x(kNaN);  // passed on: the state machine refuses it by name
  EXPECT_EQ(msgs::from_msg(g, &goal), "");
  EXPECT_TRUE(std::isnan(goal.x()));
  g.header().frame_id("base_link");
  EXPECT_NE(msgs::from_msg(g, &goal).find("frame"), std::string::npos);
}

TEST(PlannerMessages, Setpoints) {
  namespace C = kestrel_msgs::msg::PositionSetpoint_Constants;
  kestrel_msgs::msg::PositionSetpoint m;
  m.header().frame_id("world");
  m.header().stamp(runtime::to_time_msg(7.5));
  m.position(runtime::to_point(Vector3d(1, 1, 1)));
  m.velocity(runtime::to_vector3(Vector3d(0.5, 0, 0)));
  m.acceleration(runtime::to_vector3(Vector3d(0, 0, -1)));
  m.yaw(0.3);
  m.yaw_rate(0.1);
  m.trajectory_id(12);
  m.source(C::SOURCE_TRAJECTORY);
  msgs::Setpoint s;
  ASSERT_EQ(msgs::from_msg(m, &s), "");
  EXPECT_TRUE(s.from_trajectory);
  EXPECT_EQ(s.trajectory_id, 12u);
  EXPECT_DOUBLE_EQ(s.state.stamp_s, 7.5);
  EXPECT_EQ(s.state.acceleration, Vector3d(0, 0, -1));
  EXPECT_FALSE(s.state.from_planner);
  m.source(C::SOURCE_HOLD);
  ASSERT_EQ(msgs::from_msg(m, &s), "");
  EXPECT_FALSE(s.from_trajectory);
  m.source(9);
  EXPECT_NE(msgs::from_msg(m, &s).find("source"), std::string::npos);
  m.source(C::SOURCE_HOLD);
  m.yaw(kNaN);
  EXPECT_NE(msgs::from_msg(m, &s).find("non-finite"), std::string::npos);
}

TEST(PlannerMessages, TrajectoryAndStatusOut) {
  Trajectory t;
  t.trajectory_id = 42;
  t.start_time_s = 1700000000.125;
  t.knot_span_s = 0.1;
  t.control_points = {Vector3d(0, 0, 1), Vector3d(1, 0, 1), Vector3d(2, 0, 1), Vector3d(3, 0, 1)};
  t.yaw_control_points = {0, 0, 0, 0};
  kestrel_msgs::msg::BsplineTrajectory m;
  msgs::to_msg(t, 0.0, &m);
  EXPECT_EQ(m.header().stamp().sec(), 0);  // no obstacles used
  EXPECT_EQ(m.header().stamp().nanosec(), 0u);
  EXPECT_EQ(m.header().frame_id(), "world");
  // Seconds since the epoch as a double carry about 0.24 us of resolution.
  EXPECT_NEAR(static_cast<double>(runtime::to_ns(m.start_time()) - 1700000000125000000LL), 0.0, 1000.0);
  EXPECT_EQ(m.trajectory_id(), 42u);
  EXPECT_EQ(m.degree(), 3);
  ASSERT_EQ(m.control_points().size(), 4u);
  EXPECT_EQ(m.control_points()[3].x(), 3.0);
  EXPECT_EQ(m.yaw_control_points().size(), 4u);
  msgs::to_msg(t, 1700000000.0625, &m);
  // The obstacles' depth stamp.
  EXPECT_NEAR(static_cast<double>(runtime::to_ns(m.header().stamp()) - 1700000000062500000LL), 0.0, 1000.0);

  PlannerStatusReport s;
  s.state = PlannerState::kEmergencyStop;
  s.goal = Vector3d(1, 2, 3);
  s.replans = 7;
  s.failures = 2;
  s.total_ms = 1.5;
  s.last_failure = "no safe plan in time";
  kestrel_msgs::msg::PlannerStatus st;
  msgs::to_msg(s, 10.0, &st);
  EXPECT_EQ(st.state(), kestrel_msgs::msg::PlannerStatus_Constants::EMERGENCY_STOP);
  EXPECT_EQ(st.goal().z(), 3.0);
  EXPECT_EQ(st.replans(), 7u);
  EXPECT_EQ(st.failures(), 2u);
  EXPECT_EQ(st.total_ms(), 1.5);
  EXPECT_EQ(st.last_failure(), "no safe plan in time");
  EXPECT_EQ(st.header().stamp().sec(), 10);
}

// ------------------------------------------------------------------------------------------
// Which setpoints fly our trajectories

TEST(PublishedTrajectories, TheNewestOrAnOlderOneUntilTheNewestWasDue) {
  PublishedTrajectories p(0.05);
  EXPECT_FALSE(p.flies_ours(true, 1, 0.0));  // nothing published
  p.add(1, 10.0);
  // A hold commanded before trajectory 1 was due says nothing (the bridge may have switched since).
  EXPECT_TRUE(p.flies_ours(false, 0, 9.98));
  // ... commanded after it was due: the bridge is not flying ours (not following, a failsafe).
  EXPECT_FALSE(p.flies_ours(false, 0, 10.06));
  p.add(2, 10.1);
  EXPECT_TRUE(p.flies_ours(true, 2, 10.5));
  EXPECT_TRUE(p.flies_ours(true, 1, 10.12));   // 2 started 0.02 s ago: the bridge may not have switched
  EXPECT_FALSE(p.flies_ours(true, 1, 10.16));  // 0.06 s after: 2 was refused
  EXPECT_FALSE(p.flies_ours(true, 7, 10.12));  // another source's trajectory, after ours were due
  EXPECT_FALSE(p.flies_ours(false, 2, 10.5));  // a hold or brake of the bridge's own
}

// ------------------------------------------------------------------------------------------
// The state machine with the process's inputs

PlannerConfig planner_config() {
  PlannerConfig c;
  c.search.min_altitude_m = c.check.min_altitude_m = 0.5;
  c.search.max_altitude_m = c.check.max_altitude_m = 2.0;
  return c;
}

ReplanConfig replan_config() {
  ReplanConfig r;
  r.bounds_min_m = Vector3d(-10, -10, 0);
  r.bounds_max_m = Vector3d(20, 10, 3);
  return r;
}

struct World {
  mapping::LocalGrid grid{Vector3d(-5, -5, 0), 0.1, Eigen::Vector3i(200, 100, 30), 0.3};
  std::vector<MovingEllipsoid> obstacles;
  double t = 100.0;
  Odometry odom;
  World() {
    odom.position = Vector3d(0, 0, 1);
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
  w.t += 1.0;
  w.odom.position = spline.position(w.t);
  w.odom.velocity = spline.velocity(w.t);
  w.odom.stamp_s = w.t;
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
  w.t += 0.5;
  w.odom.position = s.position(w.t);
  w.odom.velocity = s.velocity(w.t);
  w.odom.stamp_s = w.t;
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
  w.t += 0.1;
  w.odom.position = s2.position(w.t);
  w.odom.velocity = s2.velocity(w.t);
  w.odom.stamp_s = w.t;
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
    w.t = t0 + dt;
    w.odom.position = s.position(w.t);
    w.odom.velocity = s.velocity(w.t);
    w.odom.stamp_s = w.t;
    return w.inputs();
  };
  out = fsm.step(at(0.08));  // 0.1 - 0.0167 = 0.0833 s not yet reached
  EXPECT_FALSE(out.replanned);
  out = fsm.step(at(0.085));
  EXPECT_TRUE(out.replanned);
  EXPECT_EQ(out.reason, "period");
}

}  // namespace
}  // namespace kestrel::planning

namespace kestrel::planning {
namespace {

TEST(Brakes, FromACruiseTheRampCostsAFewCentimetres) {
  BoundaryState s;
  s.position = Vector3d(0, 0, 1.2);
  s.velocity = Vector3d(2, 0, 0);
  // Unlimited: the constant-deceleration reference itself, v^2 / (2 a) = 4 / 8 = 0.5 m ahead --
  // but its fit reaches 8 m/s^2 at the stop, above the bridge's 6.
  const Trajectory raw = brake_trajectory(s, 10.0, 4.0, 100.0);
  const UniformBspline r = raw.position_spline();
  EXPECT_LT((r.position(r.end_time()) - Vector3d(0.5, 0, 1.2)).norm(), 1e-6);
  EXPECT_GT(max_control_acceleration(raw), 6.0);
  // Within 5.5 m/s^2: a ramp (0.1 s here) adds about v * ramp / 2 = 0.1 m.
  const Trajectory b = brake_trajectory(s, 10.0, 4.0, 5.5);
  const UniformBspline sp = b.position_spline();
  EXPECT_LE(max_control_acceleration(b), 5.5);
  EXPECT_GT(sp.position(sp.end_time()).x(), 0.5);
  EXPECT_LT(sp.position(sp.end_time()).x(), 0.65);
  EXPECT_LT(sp.velocity(sp.end_time()).norm(), 1e-9);
}

TEST(Brakes, StayWithinTheBridgesAccelerationLimitFromAnAcceleratingState) {
  const TrajectoryCheckConfig box;  // no map, default band 0.5-2.0 m
  for (const Vector3d& a0 : {Vector3d(3, 0, 0), Vector3d(0, 3, 0), Vector3d(-3, 0, 0), Vector3d(2, 2, 0)}) {
    BoundaryState s;
    s.position = Vector3d(0, 0, 1.2);
    s.velocity = Vector3d(2.5, 0, 0);
    s.acceleration = a0;
    const Trajectory b = brake_trajectory(s, 10.0, 4.0);
    const UniformBspline sp = b.position_spline();
    EXPECT_LT((sp.position(10.0) - s.position).norm(), 1e-9);
    EXPECT_LT((sp.acceleration(10.0) - a0).norm(), 1e-9);
    EXPECT_LT(sp.velocity(sp.end_time()).norm(), 1e-9);
    EXPECT_LE(max_control_acceleration(b), 5.5) << a0.transpose();
    // A walker ahead: the evasive brake swerves, within the same limit.
    MovingEllipsoid w;
    w.position = Vector3d(2.0, 0.2, 0.9);
    w.velocity = Vector3d(-1, 0, 0);
    w.semi_axes = Vector3d(0.6, 0.6, 1.25);
    w.stamp = 10.0;
    const PredictedObstacles obs({w}, 0.05);
    const Trajectory e = evasive_brake_trajectory(s, 10.0, 4.0, nullptr, obs, box, 2.5);
    EXPECT_LE(max_control_acceleration(e), 5.5) << a0.transpose();
    EXPECT_LT((e.position_spline().position(10.0) - s.position).norm(), 1e-9);
  }
}

}  // namespace
}  // namespace kestrel::planning

// ------------------------------------------------------------------------------------------
// The parameter file's process keys

namespace kestrel::planning {
namespace {

std::string planner_yaml() {
  std::ifstream in(std::string(KESTREL_SOURCE_DIR) + "/config/planner.yaml");
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(PlannerProcessParameters, TheShippedFileRequiresObstaclesAndGivesTheTimerSlack) {
  Config cfg = Config::from_string(planner_yaml(), "config/planner.yaml");
  const PlannerParameters p = load_planner_parameters(cfg);
  EXPECT_NO_THROW(cfg.finish());
  EXPECT_EQ(p.process.step_rate_hz, 30.0);
  EXPECT_EQ(p.process.status_rate_hz, 5.0);
  EXPECT_TRUE(p.process.plan_from_setpoints);
  EXPECT_TRUE(p.process.obstacles_required);
  EXPECT_EQ(p.replan.obstacles_timeout_s, 0.3);
  // In-process callers (the Table II harness) keep the library's behaviour ...
  EXPECT_FALSE(p.replan.obstacles_required);
  EXPECT_EQ(p.replan.period_slack_s, 0.0);
  // ... the process's state machine gets the file's requirement and half a 30 Hz step of slack.
  const ReplanConfig r = process_replan_config(p);
  EXPECT_TRUE(r.obstacles_required);
  EXPECT_DOUBLE_EQ(r.period_slack_s, 1.0 / 60.0);
  // The flight band keeps the vehicle below the walkers' inflated heads (1.8 m + 0.35 m).
  EXPECT_EQ(p.planner.search.max_altitude_m, 2.0);
  EXPECT_EQ(p.planner.check.max_altitude_m, 2.0);
  EXPECT_EQ(p.planner.search.min_altitude_m, 0.5);
}

TEST(PlannerProcessParameters, BadProcessKeysStopStartUpNamingTheKey) {
  auto fails_naming = [](const std::string& override_kv, const std::string& key) {
    Config cfg = Config::from_string(planner_yaml(), "config/planner.yaml");
    cfg.apply_override(override_kv);
    try {
      load_planner_parameters(cfg);
    } catch (const ConfigError& e) {
      return std::string(e.what()).find(key) != std::string::npos;
    }
    return false;
  };
  EXPECT_TRUE(fails_naming("process.step_rate_hz=5", "process.step_rate_hz"));  // < 1 / 0.1 s
  EXPECT_TRUE(fails_naming("process.status_rate_hz=1", "process.status_rate_hz"));  // < 2 Hz
  EXPECT_TRUE(fails_naming("process.obstacles_required=maybe", "process.obstacles_required"));
  EXPECT_TRUE(fails_naming("process.obstacles_source=lidar", "process.obstacles_source"));
  // Map only, yet obstacles required: it could never plan.
  EXPECT_TRUE(fails_naming("process.obstacles_source=none", "process.obstacles_source"));
  EXPECT_TRUE(fails_naming("obstacles.timeout_s=0", "obstacles.timeout_s"));
}

}  // namespace
}  // namespace kestrel::planning

// ------------------------------------------------------------------------------------------
// Turning to face the goal first; tracking errors while the commanded stream is known

namespace kestrel::planning {
namespace {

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

TEST(PlannerFsmTurnFirst, OffByDefaultAndNotWhileMoving) {
  ReplanFsm fsm(planner_config(), replan_config());  // turn_first_rad 0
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
