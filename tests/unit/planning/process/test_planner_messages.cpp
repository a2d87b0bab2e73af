// kestrel-planner's message conversions (process/planner_messages.hpp) with hand-worked values,
// and which of the bridge's setpoints sample the planner's own trajectories
// (process/published_trajectories.hpp).
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <limits>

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
  std::array<double, 9> cv{};  // velocity variances 0.04, 0.09, 0.01 (m/s)^2
  cv[0] = 0.04;
  cv[4] = 0.09;
  cv[8] = 0.01;
  o.velocity_covariance(cv);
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
  // The velocity's worst 1-sigma: sqrt(0.09).
  EXPECT_NEAR(a.velocity_sigma_mps, 0.3, 1e-12);
  // A covariance that says nothing (NaN, or zero) gives no sigma.
  auto unknown = obstacle(C::CLASS_DYNAMIC, 0.2);
  std::array<double, 9> nan_cv{};
  nan_cv[4] = kNaN;
  unknown.velocity_covariance(nan_cv);
  m.obstacles({unknown, obstacle(C::CLASS_DYNAMIC, 0.2)});
  m.obstacles()[1].velocity_covariance(std::array<double, 9>{});
  ASSERT_EQ(msgs::from_msg(m, 0.35, &list), "");
  EXPECT_EQ(list.ellipsoids[0].velocity_sigma_mps, 0.0);
  EXPECT_EQ(list.ellipsoids[1].velocity_sigma_mps, 0.0);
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
  s.state_reason = "no safe plan in time (search: no path)";
  kestrel_msgs::msg::PlannerStatus st;
  msgs::to_msg(s, 10.0, &st);
  EXPECT_EQ(st.state(), kestrel_msgs::msg::PlannerStatus_Constants::EMERGENCY_STOP);
  EXPECT_EQ(st.goal().z(), 3.0);
  EXPECT_EQ(st.replans(), 7u);
  EXPECT_EQ(st.failures(), 2u);
  EXPECT_EQ(st.total_ms(), 1.5);
  EXPECT_EQ(st.last_failure(), "no safe plan in time");
  EXPECT_EQ(st.state_reason(), "no safe plan in time (search: no path)");
  EXPECT_EQ(st.header().stamp().sec(), 10);
}

TEST(PlannerMessages, VehicleStatus) {
  namespace C = kestrel_msgs::msg::VehicleStatus_Constants;
  kestrel_msgs::msg::VehicleStatus m;
  m.header().stamp(runtime::to_time_msg(12.25));
  m.armed(false);
  m.flight_phase(C::PHASE_GROUND);
  VehicleState v;
  v.armed = true;
  ASSERT_EQ(msgs::from_msg(m, &v), "");
  EXPECT_DOUBLE_EQ(v.stamp_s, 12.25);
  EXPECT_FALSE(v.armed);
  EXPECT_EQ(v.phase, FlightPhase::kGround);
  m.armed(true);
  m.flight_phase(C::PHASE_LANDING);
  ASSERT_EQ(msgs::from_msg(m, &v), "");
  EXPECT_TRUE(v.armed);
  EXPECT_EQ(v.phase, FlightPhase::kLanding);
  m.flight_phase(C::PHASE_AIRBORNE);
  ASSERT_EQ(msgs::from_msg(m, &v), "");
  EXPECT_EQ(v.phase, FlightPhase::kAirborne);
  m.flight_phase(4);
  EXPECT_EQ(msgs::from_msg(m, &v), "vehicle/status: unknown flight phase 4");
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
}  // namespace
}  // namespace kestrel::planning
