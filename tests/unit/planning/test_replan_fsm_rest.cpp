// The replan state machine with the vehicle's state (kestrel-fc-bridge's vehicle/status): a flight
// that lands puts it at rest (trajectory and goal dropped, WAITING_FOR_GOAL "vehicle landing",
// then "vehicle on the ground"; nothing counted while the map and the obstacles stop); a goal
// given on the ground is kept until the vehicle is airborne, then planned; one that is not finite
// is refused at once; a cancel drops a kept goal.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "fsm_test_config.hpp"
#include "kestrel/planning/replan_fsm.hpp"

namespace kestrel::planning {
namespace {

using Eigen::Vector3d;

struct Flight {
  mapping::LocalGrid grid{Vector3d(-5, -5, 0), 0.1, Eigen::Vector3i(200, 100, 30), 0.3};
  std::vector<MovingEllipsoid> obstacles;
  ReplanFsm fsm{test::planner_config_in_band(0.5, 2.0), test::replan_config_in_room()};
  double t = 50.0;
  Vector3d position = Vector3d(0, 0, 1);
  VehicleState vehicle{t, true, FlightPhase::kAirborne};

  // 0.1 s on: fresh inputs, the vehicle as `vehicle` says -- or, on_the_floor, the map and the
  // obstacles stopped 5 s ago, as when the camera sees the floor.
  FsmInputs inputs(bool on_the_floor = false) {
    t += 0.1;
    FsmInputs in;
    in.now_s = t;
    in.odometry = Odometry{t, position, Vector3d::Zero(), 0.0};
    in.grid = &grid;
    in.grid_stamp_s = on_the_floor ? t - 5.0 : t;
    in.obstacles = &obstacles;
    if (on_the_floor) in.obstacles_stamp_s = t - 5.0;
    vehicle.stamp_s = t;
    in.vehicle = vehicle;
    return in;
  }
  StepOutput step(bool on_the_floor = false) { return fsm.step(inputs(on_the_floor)); }
  void set(bool armed, FlightPhase phase) { vehicle = VehicleState{t, armed, phase}; }
};

TEST(PlannerFsmRest, ALandingVehicleRestsWithoutStaleInputWarnings) {
  Flight f;
  f.fsm.set_goal(f.position + Vector3d(0.1, 0, 0));  // a goal where it hovers: held at once
  ASSERT_EQ(f.step().status.state, PlannerState::kGoalReached);
  ASSERT_TRUE(f.fsm.current_trajectory());
  const PlannerStatusReport before = f.fsm.status();
  // Landing: at rest, though the map and the obstacles stop.
  f.set(true, FlightPhase::kLanding);
  StepOutput out = f.step(true);
  EXPECT_EQ(out.status.state, PlannerState::kWaitingForGoal);
  EXPECT_EQ(out.status.state_reason, "vehicle landing");
  ASSERT_EQ(out.transitions.size(), 1u);
  EXPECT_EQ(out.transitions[0].from, PlannerState::kGoalReached);
  EXPECT_EQ(out.transitions[0].to, PlannerState::kWaitingForGoal);
  EXPECT_EQ(out.transitions[0].why, "vehicle landing");
  EXPECT_FALSE(out.trajectory);
  EXPECT_FALSE(f.fsm.current_trajectory());
  EXPECT_TRUE(out.inputs.vehicle_rests());
  // Landed (armed, then disarmed), 5 s on the ground: still at rest, nothing counted.
  f.set(true, FlightPhase::kGround);
  out = f.step(true);
  EXPECT_EQ(out.status.state_reason, "vehicle on the ground");
  EXPECT_TRUE(out.transitions.empty());  // the reason changed, not the state
  f.set(false, FlightPhase::kGround);
  for (int k = 0; k < 50; ++k) {
    out = f.step(true);
    EXPECT_FALSE(out.trajectory);
    EXPECT_TRUE(out.transitions.empty());
  }
  EXPECT_EQ(out.status.state, PlannerState::kWaitingForGoal);
  EXPECT_EQ(out.status.state_reason, "vehicle on the ground");
  EXPECT_EQ(out.status.stale_map, before.stale_map);
  EXPECT_EQ(out.status.stale_obstacles, before.stale_obstacles);
  EXPECT_EQ(out.status.emergency_stops, before.emergency_stops);
  EXPECT_EQ(out.status.transitions, before.transitions + 1);
}

TEST(PlannerFsmRest, DisarmedCountsAsOnTheGroundWhateverThePhase) {
  Flight f;
  f.set(false, FlightPhase::kAirborne);  // a phase lagging the disarm
  f.fsm.set_goal(Vector3d(8, 0, 1));
  const StepOutput out = f.step(true);
  EXPECT_TRUE(out.inputs.vehicle_on_ground);
  EXPECT_FALSE(out.inputs.vehicle_airborne);
  EXPECT_FALSE(out.trajectory);
  EXPECT_EQ(out.status.state_reason, "vehicle on the ground: goal kept until it is airborne");
  EXPECT_EQ(out.status.stale_map, 0u);
}

TEST(PlannerFsmRest, AGoalGivenOnTheGroundIsPlannedOnceAirborne) {
  Flight f;
  f.set(false, FlightPhase::kGround);
  const Vector3d goal(8, 0, 1);
  f.fsm.set_goal(goal);
  StepOutput out = f.step();
  EXPECT_EQ(out.status.state, PlannerState::kWaitingForGoal);
  EXPECT_EQ(out.status.state_reason, "vehicle on the ground: goal kept until it is airborne");
  EXPECT_EQ(out.status.goal, goal);
  EXPECT_FALSE(out.trajectory);
  // Armed, then taking off: still kept (a plan from below the band would fail).
  for (FlightPhase phase : {FlightPhase::kGround, FlightPhase::kTakingOff}) {
    f.set(true, phase);
    out = f.step();
    EXPECT_FALSE(out.trajectory);
    EXPECT_FALSE(out.replanned);
    EXPECT_EQ(out.status.state, PlannerState::kWaitingForGoal);
    EXPECT_EQ(out.status.goal, goal);
  }
  // Airborne: planned as a new goal.
  f.set(true, FlightPhase::kAirborne);
  out = f.step();
  ASSERT_TRUE(out.trajectory) << out.status.last_failure;
  EXPECT_EQ(out.reason, "goal");
  EXPECT_EQ(out.status.state, PlannerState::kExecuting);
  ASSERT_EQ(out.transitions.size(), 2u);
  EXPECT_EQ(out.transitions[0].to, PlannerState::kPlanning);
  EXPECT_EQ(out.transitions[1].to, PlannerState::kExecuting);
  const UniformBspline s = out.trajectory->position_spline();
  EXPECT_LT((s.position(s.end_time()) - goal).norm(), (f.position - goal).norm() - 1.0);
}

TEST(PlannerFsmRest, OnTheGroundABadGoalIsRefusedAtOnceAndACancelDropsAKeptOne) {
  Flight f;
  f.set(false, FlightPhase::kGround);
  f.fsm.set_goal(Vector3d(std::numeric_limits<double>::quiet_NaN(), 0, 1));
  StepOutput out = f.step();
  EXPECT_EQ(out.status.state, PlannerState::kFailed);
  EXPECT_EQ(out.status.last_failure, "goal refused: not finite");
  EXPECT_EQ(out.status.state_reason, "goal refused: not finite");
  EXPECT_EQ(out.status.rejected_goals, 1u);
  out = f.step();
  EXPECT_EQ(out.status.state, PlannerState::kFailed);  // the answer stays until the next goal
  f.fsm.set_goal(Vector3d(50, 0, 1));  // outside the room: needs no map to refuse
  EXPECT_EQ(f.step().status.last_failure, "goal refused: outside the map bounds");

  f.fsm.set_goal(Vector3d(8, 0, 1));
  out = f.step();
  EXPECT_EQ(out.status.state, PlannerState::kWaitingForGoal);
  f.fsm.cancel_goal();
  out = f.step();
  EXPECT_EQ(out.status.state_reason, "vehicle on the ground");
  f.set(true, FlightPhase::kAirborne);
  for (int k = 0; k < 5; ++k) {
    out = f.step();
    EXPECT_FALSE(out.trajectory);
    EXPECT_EQ(out.status.state, PlannerState::kWaitingForGoal);
  }
}

TEST(PlannerFsmRest, WithoutAVehicleStateNothingRests) {
  Flight f;
  f.fsm.set_goal(Vector3d(8, 0, 1));
  FsmInputs in = f.inputs();
  in.vehicle.reset();
  ASSERT_TRUE(f.fsm.step(in).trajectory);
  // 0.4 s on the map has stopped: counted and (moving) braked, as it always was.
  in.now_s = in.odometry->stamp_s = f.t + 0.4;
  in.grid_stamp_s = f.t - 5.0;
  const StepOutput out = f.fsm.step(in);
  EXPECT_EQ(out.status.state, PlannerState::kEmergencyStop);
  EXPECT_EQ(out.status.last_failure, "local map missing or stale");
  EXPECT_FALSE(out.inputs.vehicle_known);
}

}  // namespace
}  // namespace kestrel::planning
