// The mission sequencer against hand-made vehicle/status, odometry and acks: each step's command
// and goal worked out from the sequence ARM -> TAKEOFF -> START_FOLLOWING -> goal -> LAND.
#include <gtest/gtest.h>

#include "kestrel/mission/sequencer.hpp"

namespace kestrel::mission {
namespace {

using Eigen::Vector3d;

// A vehicle as the bridge reports it, driven by the test.
struct Vehicle {
  SequencerInputs in;
  Vehicle() {
    in.vehicle = VehicleState{true, false, FlightPhase::kGround, "AUTO.LOITER"};
    at(Vector3d(0, 0, 0));
  }
  void at(const Vector3d& p) { in.odometry = VehicleOdometry{in.now_s, p, Vector3d::Zero()}; }
  void answer(const CommandRequest& c, AckResult r, const std::string& msg = "") { in.ack = CommandAck{c.request_id, r, msg}; }
  void later(double dt) {
    in.now_s += dt;
    if (in.odometry) in.odometry->stamp_s = in.now_s;  // odometry keeps coming
  }
};

FlightPlan to_goal() {
  FlightPlan p;
  p.takeoff_altitude_m = 1.5;
  p.goal = Vector3d(10, 2, 1.5);
  p.goal_timeout_s = 60.0;
  return p;
}

// Steps until the sequencer sends a command, or fails the test after max_steps.
CommandRequest expect_command(MissionSequencer& s, Vehicle& v, VehicleCommandKind kind, int max_steps = 1) {
  for (int i = 0; i < max_steps; ++i) {
    const SequencerStep out = s.step(v.in);
    if (out.command) {
      EXPECT_EQ(out.command->command, kind) << to_string(out.command->command);
      return *out.command;
    }
    v.later(0.05);
  }
  ADD_FAILURE() << "no " << to_string(kind) << " within " << max_steps << " steps";
  return {};
}

// Takes the sequencer from start to the flight phase; returns the goal it sent.
Vector3d fly_to_the_flight_phase(MissionSequencer& s, Vehicle& v, const FlightPlan& plan) {
  s.start(plan);
  const CommandRequest arm = expect_command(s, v, VehicleCommandKind::kArm);
  v.later(0.05);
  v.in.vehicle->armed = true;
  v.answer(arm, AckResult::kAccepted);
  const CommandRequest takeoff = expect_command(s, v, VehicleCommandKind::kTakeoff);
  EXPECT_FLOAT_EQ(takeoff.altitude_m, 1.5f);
  v.answer(takeoff, AckResult::kAccepted);
  v.in.vehicle->phase = FlightPhase::kAirborne;
  v.at(Vector3d(0, 0, 1.45));
  v.later(0.05);
  const CommandRequest follow = expect_command(s, v, VehicleCommandKind::kStartFollowing);
  v.answer(follow, AckResult::kAccepted);
  v.later(0.05);
  const SequencerStep out = s.step(v.in);
  EXPECT_TRUE(out.flight_started);
  EXPECT_EQ(s.phase(), SequencePhase::kFly);
  return out.goal.value_or(Vector3d::Constant(-1));
}

TEST(MissionSequencer, FliesTheWholeSequenceFromStatusAndOdometry) {
  MissionSequencer s{SequencerConfig{}};
  Vehicle v;
  EXPECT_EQ(fly_to_the_flight_phase(s, v, to_goal()), Vector3d(10, 2, 1.5));
  EXPECT_EQ(s.flight_start_s().value(), v.in.now_s);

  // Flying until told: nothing is sent.
  v.later(5.0);
  EXPECT_FALSE(s.step(v.in).command);
  s.end_flight("goal reached");
  v.later(0.05);
  const SequencerStep end = s.step(v.in);
  ASSERT_TRUE(end.command);
  EXPECT_EQ(end.command->command, VehicleCommandKind::kLand);
  EXPECT_TRUE(end.flight_ended);
  EXPECT_EQ(s.outcome(), "goal reached");

  // Down but still armed: not landed yet; disarmed on the ground: done.
  v.in.vehicle->phase = FlightPhase::kGround;
  v.at(Vector3d(10, 2, 0));
  v.later(2.0);
  s.step(v.in);
  EXPECT_EQ(s.phase(), SequencePhase::kLand);
  v.in.vehicle->armed = false;
  v.later(0.5);
  s.step(v.in);
  EXPECT_TRUE(s.done());
  EXPECT_TRUE(s.landed());
  EXPECT_EQ(s.outcome(), "goal reached");
}

TEST(MissionSequencer, AirborneNeedsTheBridgesPhaseAndFreshOdometryAtAltitude) {
  MissionSequencer s{SequencerConfig{}};
  Vehicle v;
  s.start(to_goal());
  const CommandRequest arm = expect_command(s, v, VehicleCommandKind::kArm);
  v.answer(arm, AckResult::kAccepted);
  const CommandRequest takeoff = expect_command(s, v, VehicleCommandKind::kTakeoff);
  v.answer(takeoff, AckResult::kAccepted);

  // At 1.45 m (1.5 - 0.15 = 1.35 is the line) but the bridge still says taking off.
  v.in.vehicle->phase = FlightPhase::kTakingOff;
  v.at(Vector3d(0, 0, 1.45));
  v.later(0.05);
  EXPECT_FALSE(s.step(v.in).command);
  // Airborne by the bridge, but 1.30 m: below the line.
  v.in.vehicle->phase = FlightPhase::kAirborne;
  v.at(Vector3d(0, 0, 1.30));
  v.later(0.05);
  EXPECT_FALSE(s.step(v.in).command);
  // At 1.40 m, but that odometry is 0.6 s old (timeout 0.5 s).
  v.at(Vector3d(0, 0, 1.40));
  v.in.now_s += 0.6;
  EXPECT_FALSE(s.step(v.in).command);
  // Fresh.
  v.later(0.05);
  EXPECT_EQ(expect_command(s, v, VehicleCommandKind::kStartFollowing).command, VehicleCommandKind::kStartFollowing);
}

TEST(MissionSequencer, ARefusedArmEndsTheSequenceWithTheBridgesReason) {
  MissionSequencer s{SequencerConfig{}};
  Vehicle v;
  s.start(to_goal());
  const CommandRequest arm = expect_command(s, v, VehicleCommandKind::kArm);
  v.answer(arm, AckResult::kInProgress);  // not final
  v.later(0.05);
  EXPECT_FALSE(s.done() || s.step(v.in).command);
  v.answer(CommandRequest{arm.request_id + 7}, AckResult::kDenied, "someone else's");  // not ours
  v.later(0.05);
  s.step(v.in);
  EXPECT_FALSE(s.done());
  v.answer(arm, AckResult::kTemporarilyRejected, "Arming denied: Resolve system health failures first");
  v.later(0.05);
  EXPECT_FALSE(s.step(v.in).command);
  EXPECT_TRUE(s.done());
  EXPECT_FALSE(s.landed());
  EXPECT_EQ(s.outcome(), "aborted: ARM refused: Arming denied: Resolve system health failures first");
  v.later(1.0);
  EXPECT_FALSE(s.step(v.in).command);  // nothing more
}

TEST(MissionSequencer, ACommandWithoutAnswerFailsAfterCommandTimeout) {
  SequencerConfig c;
  c.command_timeout_s = 2.0;
  MissionSequencer s{c};
  Vehicle v;
  s.start(to_goal());
  expect_command(s, v, VehicleCommandKind::kArm);
  v.later(1.9);
  s.step(v.in);
  EXPECT_FALSE(s.done());
  v.later(0.2);
  s.step(v.in);
  EXPECT_TRUE(s.done());
  EXPECT_EQ(s.outcome(), "aborted: ARM refused: no answer from the flight-controller bridge within 2 s");
}

TEST(MissionSequencer, TakeoffRefusedOrNeverAirborne) {
  {
    MissionSequencer s{SequencerConfig{}};
    Vehicle v;
    s.start(to_goal());
    v.answer(expect_command(s, v, VehicleCommandKind::kArm), AckResult::kAccepted);
    v.answer(expect_command(s, v, VehicleCommandKind::kTakeoff), AckResult::kDenied, "altitude above the geofence");
    v.later(0.05);
    s.step(v.in);
    EXPECT_EQ(s.outcome(), "aborted: TAKEOFF refused: altitude above the geofence");
  }
  {
    SequencerConfig c;
    c.takeoff_timeout_s = 10.0;
    MissionSequencer s{c};
    Vehicle v;
    s.start(to_goal());
    v.answer(expect_command(s, v, VehicleCommandKind::kArm), AckResult::kAccepted);
    v.answer(expect_command(s, v, VehicleCommandKind::kTakeoff), AckResult::kAccepted);
    v.at(Vector3d(0, 0, 0.4));  // stuck low
    v.later(9.9);
    s.step(v.in);
    EXPECT_FALSE(s.done());
    v.later(0.2);
    s.step(v.in);
    EXPECT_EQ(s.outcome(), "aborted: not airborne within 10 s");
  }
}

TEST(MissionSequencer, AHoldPlanHoldsWhereTheClimbEndedForItsTime) {
  MissionSequencer s{SequencerConfig{}};
  Vehicle v;
  FlightPlan hold;
  hold.takeoff_altitude_m = 1.5;
  hold.hold_s = 30.0;
  const Vector3d goal = fly_to_the_flight_phase(s, v, hold);
  EXPECT_EQ(goal, Vector3d(0, 0, 1.45));  // the odometry when START_FOLLOWING was accepted
  v.later(29.9);
  EXPECT_FALSE(s.step(v.in).command);
  v.later(0.2);
  const SequencerStep out = s.step(v.in);
  ASSERT_TRUE(out.command);
  EXPECT_EQ(out.command->command, VehicleCommandKind::kLand);
  EXPECT_EQ(s.outcome(), "held position for 30 s");
}

TEST(MissionSequencer, TheGoalTimeoutEndsTheFlight) {
  MissionSequencer s{SequencerConfig{}};
  Vehicle v;
  fly_to_the_flight_phase(s, v, to_goal());
  v.later(60.1);
  const SequencerStep out = s.step(v.in);
  ASSERT_TRUE(out.command);
  EXPECT_EQ(out.command->command, VehicleCommandKind::kLand);
  EXPECT_EQ(s.outcome(), "goal not reached within 60 s");
}

TEST(MissionSequencer, AbortSendsNothingAndEndBeforeTheFlightAborts) {
  {
    MissionSequencer s{SequencerConfig{}};
    Vehicle v;
    fly_to_the_flight_phase(s, v, to_goal());
    s.abort("aborted: lost planner (silent on system/health for 3.0 s)");
    v.later(0.05);
    EXPECT_FALSE(s.step(v.in).command);
    EXPECT_TRUE(s.done());
    EXPECT_EQ(s.outcome(), "aborted: lost planner (silent on system/health for 3.0 s)");
  }
  {
    MissionSequencer s{SequencerConfig{}};
    Vehicle v;
    s.start(to_goal());
    v.answer(expect_command(s, v, VehicleCommandKind::kArm), AckResult::kAccepted);
    expect_command(s, v, VehicleCommandKind::kTakeoff);
    s.end_flight("operator stop");
    v.later(0.05);
    EXPECT_FALSE(s.step(v.in).command);
    EXPECT_EQ(s.outcome(), "aborted: operator stop");
  }
}

TEST(MissionSequencer, NotLandedInTimeKeepsTheOutcomeAndSaysSo) {
  SequencerConfig c;
  c.land_timeout_s = 20.0;
  MissionSequencer s{c};
  Vehicle v;
  fly_to_the_flight_phase(s, v, to_goal());
  s.end_flight("goal reached");
  s.step(v.in);
  v.later(20.1);
  const SequencerStep out = s.step(v.in);
  EXPECT_TRUE(s.done());
  EXPECT_FALSE(s.landed());
  EXPECT_EQ(s.outcome(), "goal reached");
  ASSERT_EQ(out.events.size(), 1u);
  EXPECT_EQ(out.events[0], "not landed and disarmed within 20 s");
}

TEST(MissionSequencer, BadPlansAndConfigsAreRefused) {
  SequencerConfig bad;
  bad.command_timeout_s = 0.0;
  EXPECT_THROW(MissionSequencer{bad}, std::invalid_argument);
  MissionSequencer s{SequencerConfig{}};
  FlightPlan p = to_goal();
  p.goal = Vector3d(std::nan(""), 0, 1);
  EXPECT_THROW(s.start(p), std::invalid_argument);
  s.start(to_goal());
  EXPECT_THROW(s.start(to_goal()), std::logic_error);
}

}  // namespace
}  // namespace kestrel::mission
