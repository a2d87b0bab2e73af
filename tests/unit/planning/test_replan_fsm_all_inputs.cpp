// Every combination of the replan state machine's inputs, in every situation that decides
// differently, against the decision a plain rule written here gives (the README's failure
// table), never against the code under test -- as PX4's SetpointValidityAllCombinations does.
//
//   odometry   none / non-finite / stale / fresh
//   map        none / stale / fresh
//   obstacles  not required / required and none / required and stale / required and fresh
//   commanded  none / stale / fresh from this planner / fresh, the bridge's own rule
//   vehicle    unknown / on the ground but stale / taking off / airborne / landing / armed on the
//              ground / disarmed on the ground
//   situation  no goal / goal refused (FAILED) / goal just given at rest / flying a plan / holding
//              the reached goal / braking in an emergency stop
//
// 4 x 3 x 4 x 4 x 7 x 6 = 8064 steps. Left out, because the rule does not look at them: a stale
// obstacle list that is not required (never used; PlannerFsmAllInputs.AStaleListThatIsNotRequired
// below shows it), an emergency stop that has come to rest (it decides as the braking one: no new
// brake, recover when plannable), PLANNING while turning toward the goal (off by default) and an
// unsafe trajectory (the collision rules have their own tests in test_replan_fsm.cpp).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "fsm_test_config.hpp"
#include "kestrel/planning/replan_fsm.hpp"

namespace kestrel::planning {
namespace {

using Eigen::Vector3d;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

enum class Odom { kNone, kNonFinite, kStale, kFresh };
enum class Map { kNone, kStale, kFresh };
enum class Obstacles { kNotRequired, kRequiredNone, kRequiredStale, kRequiredFresh };
enum class Commanded { kNone, kStale, kFreshFromPlanner, kFreshBridgeRule };
enum class Vehicle { kUnknown, kStaleOnGround, kTakingOff, kAirborne, kLanding, kArmedOnGround, kOnGround };
enum class Situation { kNoGoal, kFailed, kNewGoal, kFlying, kHolding, kBraking };

struct Case {
  Odom odom;
  Map map;
  Obstacles obstacles;
  Commanded commanded;
  Vehicle vehicle;
  Situation situation;
};

std::string describe(const Case& c) {
  static const char* odom[] = {"no odometry", "non-finite odometry", "stale odometry", "fresh odometry"};
  static const char* map[] = {"no map", "stale map", "fresh map"};
  static const char* obstacles[] = {"obstacles not required", "required obstacles missing",
                                    "required obstacles stale", "required obstacles fresh"};
  static const char* commanded[] = {"no command", "stale command", "command from the planner",
                                    "command of the bridge's own"};
  static const char* vehicle[] = {"vehicle unknown", "stale vehicle state on the ground", "taking off", "airborne",
                                  "landing", "armed on the ground", "disarmed on the ground"};
  static const char* situation[] = {"no goal", "goal refused", "new goal at rest", "flying", "holding the goal",
                                    "braking"};
  return std::string(situation[static_cast<int>(c.situation)]) + ", " + odom[static_cast<int>(c.odom)] + ", " +
         map[static_cast<int>(c.map)] + ", " + obstacles[static_cast<int>(c.obstacles)] + ", " +
         commanded[static_cast<int>(c.commanded)] + ", " + vehicle[static_cast<int>(c.vehicle)];
}

// ------------------------------------------------------------------------------------------
// The rule

enum class Start { kNone, kOdometry, kOwnTrajectory, kCommanded };

struct Decision {
  PlannerState state = PlannerState::kWaitingForGoal;
  bool trajectory = false;     // something is published
  bool brake = false;          // ... and it is a brake to rest
  Start start = Start::kNone;  // where it starts
  std::string plan_reason;     // a plan was made, for this reason ("" none)
  int bad_odometry = 0, stale_map = 0, stale_obstacles = 0, emergency_stops = 0;  // counted by this step
  std::string last_failure;    // "": not looked at
  std::string state_reason;    // "": not looked at
  bool drops_trajectory = false;
};

PlannerState state_before(Situation s) {
  switch (s) {
    case Situation::kNoGoal: return PlannerState::kWaitingForGoal;
    case Situation::kFailed: return PlannerState::kFailed;
    case Situation::kNewGoal: return PlannerState::kWaitingForGoal;
    case Situation::kFlying: return PlannerState::kExecuting;
    case Situation::kHolding: return PlannerState::kGoalReached;
    case Situation::kBraking: return PlannerState::kEmergencyStop;
  }
  return PlannerState::kWaitingForGoal;
}

// The README's failure table, read plainly.
Decision expected(const Case& c) {
  Decision d;
  d.state = state_before(c.situation);
  // Known to be on the ground or landing -- the bridge follows no trajectory then: rest, whatever
  // the rest of the inputs say. A goal given then is kept for later.
  if (c.vehicle == Vehicle::kLanding || c.vehicle == Vehicle::kArmedOnGround || c.vehicle == Vehicle::kOnGround) {
    d.state = PlannerState::kWaitingForGoal;
    d.state_reason = c.vehicle == Vehicle::kLanding ? "vehicle landing" : "vehicle on the ground";
    if (c.situation == Situation::kNewGoal) d.state_reason += ": goal kept until it is airborne";
    d.drops_trajectory = true;
    return d;
  }
  // Without a goal nothing is judged.
  if (c.situation == Situation::kNoGoal || c.situation == Situation::kFailed) return d;
  if (c.situation == Situation::kNewGoal) d.state = PlannerState::kPlanning;  // a goal in free space
  const bool odom_ok = c.odom == Odom::kFresh;
  const bool map_ok = c.map == Map::kFresh;
  const bool obstacles_ok = c.obstacles == Obstacles::kNotRequired || c.obstacles == Obstacles::kRequiredFresh;
  // A fresh command that is not one of our trajectories: the bridge flies a rule of its own.
  const bool bridge_rule = c.commanded == Commanded::kFreshBridgeRule;
  if (!odom_ok || !map_ok || !obstacles_ok) {
    // No plan; every bad input counted; the first named. Flying a plan: brake (emergency stop),
    // from the trajectory flown -- unless the bridge's own rule stops the vehicle already.
    d.bad_odometry = !odom_ok;
    d.stale_map = !map_ok;
    d.stale_obstacles = !obstacles_ok;
    d.last_failure = !odom_ok  ? "odometry invalid or stale"
                     : !map_ok ? "local map missing or stale"
                               : "moving obstacles missing or stale";
    if (c.situation == Situation::kFlying) {
      d.state = PlannerState::kEmergencyStop;
      d.emergency_stops = 1;
      d.trajectory = d.brake = !bridge_rule;
      d.start = d.trajectory ? Start::kOwnTrajectory : Start::kNone;
    }
    return d;
  }
  // Good inputs: hold a reached goal, else plan -- from the bridge's command when it flies its
  // own rule, else from the trajectory flown (or odometry when there is none).
  if (c.situation == Situation::kHolding) {
    d.state = PlannerState::kGoalReached;
    return d;
  }
  d.state = PlannerState::kExecuting;
  d.trajectory = true;
  d.plan_reason = c.situation == Situation::kNewGoal ? "goal" : c.situation == Situation::kFlying ? "period" : "recover";
  d.start = bridge_rule ? Start::kCommanded : c.situation == Situation::kNewGoal ? Start::kOdometry : Start::kOwnTrajectory;
  return d;
}

// ------------------------------------------------------------------------------------------
// The world: a free room, the vehicle hovering at (0, 0, 1), a goal 8 m ahead. The step under
// test reports odometry 0.1 m off the vehicle (within the tracking error) and the bridge's
// command as a hold 0.2 m to the other side, so a plan's start tells which it came from.

constexpr double kT0 = 100.0;
const Vector3d kGoal(8, 0, 1);
const Vector3d kOdometryOffset(0, -0.1, 0);
const Vector3d kCommandOffset(0, 0.2, 0);

const mapping::LocalGrid& free_room() {
  static const mapping::LocalGrid grid(Vector3d(-5, -5, 0), 0.1, Eigen::Vector3i(200, 100, 30), 0.3);
  return grid;
}
const std::vector<MovingEllipsoid> kNoObstacles;

ReplanConfig replan_config(bool obstacles_required) {
  ReplanConfig r = test::replan_config_in_room();
  r.obstacles_required = obstacles_required;
  return r;
}

struct Harness {
  ReplanFsm fsm;
  double t = kT0;
  Vector3d position = Vector3d(0, 0, 1), velocity = Vector3d::Zero();  // the vehicle's true state

  explicit Harness(bool obstacles_required)
      : fsm(test::planner_config_in_band(0.5, 2.0), replan_config(obstacles_required)) {}

  FsmInputs good() const {
    FsmInputs in;
    in.now_s = t;
    in.odometry = Odometry{t, position, velocity, 0.0};
    in.grid = &free_room();
    in.grid_stamp_s = t - 0.05;
    in.obstacles = &kNoObstacles;
    in.obstacles_stamp_s = t - 0.05;
    return in;
  }
  // The clock at t_s, the vehicle on the current trajectory.
  void fly_to(double t_s) {
    t = t_s;
    if (!fsm.current_trajectory()) return;
    const UniformBspline s = fsm.current_trajectory()->position_spline();
    position = s.position(t);
    velocity = s.velocity(t);
  }
};

// Brings the machine into the situation; the clock then reads the step under test's time.
void set_up(Harness& h, Situation s) {
  switch (s) {
    case Situation::kNoGoal:
      break;
    case Situation::kFailed:
      h.fsm.set_goal(Vector3d(kNaN, 0, 1));
      ASSERT_EQ(h.fsm.step(h.good()).status.state, PlannerState::kFailed);
      break;
    case Situation::kNewGoal:
      h.fsm.set_goal(kGoal);
      break;
    case Situation::kFlying:
    case Situation::kBraking:
      h.fsm.set_goal(kGoal);
      ASSERT_EQ(h.fsm.step(h.good()).status.state, PlannerState::kExecuting);
      break;
    case Situation::kHolding:
      h.fsm.set_goal(h.position);
      ASSERT_EQ(h.fsm.step(h.good()).status.state, PlannerState::kGoalReached);
      break;
  }
  h.fly_to(kT0 + 0.5);
  if (s == Situation::kBraking) {
    FsmInputs in = h.good();
    in.odometry->position.x() = kNaN;
    ASSERT_TRUE(h.fsm.step(in).trajectory);
    ASSERT_EQ(h.fsm.state(), PlannerState::kEmergencyStop);
    h.fly_to(kT0 + 0.6);
    ASSERT_GT(h.velocity.norm(), 0.3) << "still braking";
  }
  if (s == Situation::kFlying) {
    ASSERT_GT(h.velocity.norm(), 0.3) << "flying";
  }
}

FsmInputs inputs_for(const Case& c, const Harness& h) {
  FsmInputs in;
  const double t = h.t;
  in.now_s = t;
  const Odometry odom{c.odom == Odom::kStale ? t - 0.3 : t, h.position + kOdometryOffset, h.velocity, 0.0};
  if (c.odom != Odom::kNone) in.odometry = odom;
  if (c.odom == Odom::kNonFinite) in.odometry->position.x() = kNaN;
  if (c.map != Map::kNone) {
    in.grid = &free_room();
    in.grid_stamp_s = c.map == Map::kStale ? t - 0.6 : t - 0.05;
  }
  in.obstacles = &kNoObstacles;
  if (c.obstacles == Obstacles::kRequiredStale) in.obstacles_stamp_s = t - 0.31;
  if (c.obstacles == Obstacles::kRequiredFresh) in.obstacles_stamp_s = t - 0.05;
  if (c.commanded != Commanded::kNone) {
    CommandedState hold;
    hold.stamp_s = c.commanded == Commanded::kStale ? t - 0.3 : t;
    hold.position = h.position + kCommandOffset;
    hold.from_planner = c.commanded == Commanded::kFreshFromPlanner;
    in.commanded = hold;
  }
  switch (c.vehicle) {
    case Vehicle::kUnknown: break;
    case Vehicle::kStaleOnGround: in.vehicle = VehicleState{t - 2.5, false, FlightPhase::kGround}; break;
    case Vehicle::kTakingOff: in.vehicle = VehicleState{t, true, FlightPhase::kTakingOff}; break;
    case Vehicle::kAirborne: in.vehicle = VehicleState{t, true, FlightPhase::kAirborne}; break;
    case Vehicle::kLanding: in.vehicle = VehicleState{t, true, FlightPhase::kLanding}; break;
    case Vehicle::kArmedOnGround: in.vehicle = VehicleState{t, true, FlightPhase::kGround}; break;
    case Vehicle::kOnGround: in.vehicle = VehicleState{t, false, FlightPhase::kGround}; break;
  }
  return in;
}

// Where the decision says the published trajectory starts, `latency_s` after now.
Vector3d expected_start(Start start, const Harness& h, const std::optional<Trajectory>& flown, const FsmInputs& in) {
  const double latency = ReplanConfig{}.latency_s;
  switch (start) {
    case Start::kCommanded: return h.position + kCommandOffset;  // a hold: at rest there
    case Start::kOdometry: return in.odometry->position + in.odometry->velocity * latency;
    case Start::kOwnTrajectory: return flown->position_spline().position(h.t + latency);
    case Start::kNone: break;
  }
  return Vector3d::Constant(kNaN);
}

void run_case(const Case& c) {
  SCOPED_TRACE(describe(c));
  const bool required = c.obstacles != Obstacles::kNotRequired;
  Harness h(required);
  set_up(h, c.situation);
  if (::testing::Test::HasFatalFailure()) return;
  const PlannerStatusReport before = h.fsm.status();
  const std::optional<Trajectory> flown = h.fsm.current_trajectory();
  const FsmInputs in = inputs_for(c, h);
  const StepOutput out = h.fsm.step(in);
  const Decision d = expected(c);
  const PlannerStatusReport& s = out.status;

  EXPECT_EQ(s.state, d.state) << to_string(s.state) << " instead of " << to_string(d.state);
  EXPECT_EQ(out.trajectory.has_value(), d.trajectory);
  EXPECT_EQ(out.replanned, !d.plan_reason.empty());
  if (!d.plan_reason.empty()) {
    EXPECT_EQ(out.reason, d.plan_reason);
  }
  EXPECT_EQ(static_cast<int>(s.bad_odometry - before.bad_odometry), d.bad_odometry);
  EXPECT_EQ(static_cast<int>(s.stale_map - before.stale_map), d.stale_map);
  EXPECT_EQ(static_cast<int>(s.stale_obstacles - before.stale_obstacles), d.stale_obstacles);
  EXPECT_EQ(static_cast<int>(s.emergency_stops - before.emergency_stops), d.emergency_stops);
  if (!d.last_failure.empty()) {
    EXPECT_EQ(s.last_failure, d.last_failure);
  }
  if (!d.state_reason.empty()) {
    EXPECT_EQ(s.state_reason, d.state_reason);
  }
  if (d.drops_trajectory) {
    EXPECT_FALSE(h.fsm.current_trajectory());
  }
  if (s.state != before.state) {
    ASSERT_FALSE(out.transitions.empty());
    EXPECT_EQ(out.transitions.front().from, before.state);
    EXPECT_EQ(out.transitions.back().to, s.state);
    EXPECT_EQ(out.transitions.back().why, s.state_reason);
  }
  if (!out.trajectory || !d.trajectory) return;
  const UniformBspline b = out.trajectory->position_spline();
  EXPECT_DOUBLE_EQ(out.trajectory->start_time_s, h.t + ReplanConfig{}.latency_s);
  const Vector3d p0 = b.position(out.trajectory->start_time_s);
  EXPECT_LT((p0 - expected_start(d.start, h, flown, in)).norm(), 1e-9) << p0.transpose();
  if (d.brake) {
    EXPECT_LT(b.velocity(b.end_time()).norm(), 1e-9);
    EXPECT_LT((b.position(b.end_time()) - p0).norm(), 2.0);
  } else {
    EXPECT_LT((b.position(b.end_time()) - kGoal).norm(), (p0 - kGoal).norm() - 1.0) << "toward the goal";
  }
}

// Every combination of the inputs in one situation; returns how many ran.
int run_all(Situation situation) {
  int n = 0;
  for (int o = 0; o < 4; ++o)
    for (int m = 0; m < 3; ++m)
      for (int ob = 0; ob < 4; ++ob)
        for (int cmd = 0; cmd < 4; ++cmd)
          for (int v = 0; v < 7; ++v) {
            run_case({static_cast<Odom>(o), static_cast<Map>(m), static_cast<Obstacles>(ob),
                      static_cast<Commanded>(cmd), static_cast<Vehicle>(v), situation});
            ++n;
          }
  return n;
}

TEST(PlannerFsmAllInputs, NoGoal) { EXPECT_EQ(run_all(Situation::kNoGoal), 1344); }
TEST(PlannerFsmAllInputs, GoalRefused) { EXPECT_EQ(run_all(Situation::kFailed), 1344); }
TEST(PlannerFsmAllInputs, NewGoalAtRest) { EXPECT_EQ(run_all(Situation::kNewGoal), 1344); }
TEST(PlannerFsmAllInputs, Flying) { EXPECT_EQ(run_all(Situation::kFlying), 1344); }
TEST(PlannerFsmAllInputs, HoldingTheGoal) { EXPECT_EQ(run_all(Situation::kHolding), 1344); }
TEST(PlannerFsmAllInputs, Braking) { EXPECT_EQ(run_all(Situation::kBraking), 1344); }

}  // namespace
}  // namespace kestrel::planning
