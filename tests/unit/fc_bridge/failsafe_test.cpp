// The failsafe state machine through every transition: from none into each failsafe (with each
// ground-link action), escalation, equal-severity changes, ties, clearing and latching, resume on
// a new trajectory, continue-type failsafes, land latching and reset, and no repeated reports.
#include <gtest/gtest.h>

#include "kestrel/fc/failsafe.hpp"

namespace kestrel::fc {
namespace {

FailsafeConditions only(Failsafe f, const std::string& why = "because") {
  FailsafeConditions c;
  c.set(f, why);
  return c;
}

struct Step {
  std::vector<FailsafeTransition> transitions;
};

TEST(Failsafe, StartsClear) {
  FailsafeMachine m(GroundLinkAction::Hold);
  EXPECT_TRUE(m.update({}, 0.0).empty());
  EXPECT_EQ(m.failsafe(), Failsafe::None);
  EXPECT_EQ(m.action(), FailsafeAction::None);
  EXPECT_TRUE(m.following_allowed());
}

TEST(Failsafe, NoneToEachFailsafe) {
  struct Case {
    Failsafe f;
    GroundLinkAction ground;
    FailsafeAction action;
    bool blocks;
  };
  const Case cases[] = {
      {Failsafe::TrajectoryFinished, GroundLinkAction::Hold, FailsafeAction::HoldEnd, false},
      {Failsafe::TrajectoryStale, GroundLinkAction::Hold, FailsafeAction::BrakeHold, true},
      {Failsafe::PlannerLost, GroundLinkAction::Hold, FailsafeAction::BrakeHold, true},
      {Failsafe::OdometryStale, GroundLinkAction::Hold, FailsafeAction::BrakeHold, true},
      {Failsafe::GroundLinkLost, GroundLinkAction::Continue, FailsafeAction::Continue, false},
      {Failsafe::GroundLinkLost, GroundLinkAction::Hold, FailsafeAction::BrakeHold, true},
      {Failsafe::GroundLinkLost, GroundLinkAction::Land, FailsafeAction::Land, true},
      {Failsafe::Geofence, GroundLinkAction::Hold, FailsafeAction::BrakeHold, true},
      {Failsafe::FcLinkLost, GroundLinkAction::Hold, FailsafeAction::BrakeHold, true},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(to_string(c.f));
    FailsafeMachine m(c.ground);
    const auto t = m.update(only(c.f, "why"), 1.0);
    ASSERT_EQ(t.size(), 1u);
    EXPECT_EQ(t[0].from, Failsafe::None);
    EXPECT_EQ(t[0].to, c.f);
    // Continue has nothing to apply; every hold / land is applied once, now.
    EXPECT_EQ(t[0].action, c.action == FailsafeAction::Continue ? FailsafeAction::None : c.action);
    EXPECT_EQ(t[0].reason, "why");
    EXPECT_EQ(t[0].time_s, 1.0);
    EXPECT_EQ(m.failsafe(), c.f);
    EXPECT_EQ(m.action(), c.action);
    EXPECT_EQ(m.following_allowed(), !c.blocks);
    // The same conditions again: nothing new to report or apply.
    EXPECT_TRUE(m.update(only(c.f, "why"), 1.02).empty());
  }
}

TEST(Failsafe, EscalatesToAMoreSevereAction) {
  FailsafeMachine m(GroundLinkAction::Land);
  m.update(only(Failsafe::TrajectoryFinished), 0.0);  // hold-end
  auto t = m.update(only(Failsafe::PlannerLost), 0.1);  // brake-hold
  ASSERT_EQ(t.size(), 1u);
  EXPECT_EQ(t[0].from, Failsafe::TrajectoryFinished);
  EXPECT_EQ(t[0].to, Failsafe::PlannerLost);
  EXPECT_EQ(t[0].action, FailsafeAction::BrakeHold);
  FailsafeConditions both = only(Failsafe::PlannerLost);
  both.set(Failsafe::GroundLinkLost, "no ground");
  t = m.update(both, 0.2);  // land beats brake-hold
  ASSERT_EQ(t.size(), 1u);
  EXPECT_EQ(t[0].to, Failsafe::GroundLinkLost);
  EXPECT_EQ(t[0].action, FailsafeAction::Land);
}

TEST(Failsafe, MoreSevereWinsOverPriorityOrder) {
  // A continue-type ground-link loss is listed before planner-lost but does less: planner wins.
  FailsafeMachine m(GroundLinkAction::Continue);
  FailsafeConditions c = only(Failsafe::GroundLinkLost);
  c.set(Failsafe::PlannerLost, "gone");
  m.update(c, 0.0);
  EXPECT_EQ(m.failsafe(), Failsafe::PlannerLost);
  EXPECT_EQ(m.action(), FailsafeAction::BrakeHold);
}

TEST(Failsafe, TiesGoToTheFirstListed) {
  FailsafeMachine m(GroundLinkAction::Hold);
  FailsafeConditions c;
  for (Failsafe f : {Failsafe::TrajectoryStale, Failsafe::PlannerLost, Failsafe::GroundLinkLost, Failsafe::Geofence,
                     Failsafe::OdometryStale, Failsafe::FcLinkLost})
    c.set(f, to_string(f));
  m.update(c, 0.0);
  EXPECT_EQ(m.failsafe(), Failsafe::FcLinkLost);
  c[Failsafe::FcLinkLost].active = false;
  m.update(c, 0.1);
  EXPECT_EQ(m.failsafe(), Failsafe::OdometryStale);
  c[Failsafe::OdometryStale].active = false;
  m.update(c, 0.2);
  EXPECT_EQ(m.failsafe(), Failsafe::Geofence);
  c[Failsafe::Geofence].active = false;
  m.update(c, 0.3);
  EXPECT_EQ(m.failsafe(), Failsafe::GroundLinkLost);
  c[Failsafe::GroundLinkLost].active = false;
  m.update(c, 0.4);
  EXPECT_EQ(m.failsafe(), Failsafe::PlannerLost);
  c[Failsafe::PlannerLost].active = false;
  m.update(c, 0.5);
  EXPECT_EQ(m.failsafe(), Failsafe::TrajectoryStale);
}

TEST(Failsafe, EqualSeverityChangeIsReportedAndReapplied) {
  FailsafeMachine m(GroundLinkAction::Hold);
  m.update(only(Failsafe::PlannerLost), 0.0);
  const auto t = m.update(only(Failsafe::OdometryStale), 0.1);
  ASSERT_EQ(t.size(), 1u);
  EXPECT_EQ(t[0].from, Failsafe::PlannerLost);
  EXPECT_EQ(t[0].to, Failsafe::OdometryStale);
  EXPECT_EQ(t[0].action, FailsafeAction::BrakeHold);  // braking again while holding is a no-op
}

TEST(Failsafe, ClearedHoldLatchesUntilANewTrajectory) {
  FailsafeMachine m(GroundLinkAction::Hold);
  m.update(only(Failsafe::OdometryStale, "no odometry"), 0.0);
  EXPECT_FALSE(m.following_allowed());
  auto t = m.update({}, 0.5);  // odometry back
  ASSERT_EQ(t.size(), 1u);     // "cleared" is reported once
  EXPECT_EQ(t[0].to, Failsafe::OdometryStale);
  EXPECT_EQ(t[0].action, FailsafeAction::None);
  EXPECT_EQ(m.failsafe(), Failsafe::OdometryStale);
  EXPECT_EQ(m.action(), FailsafeAction::BrakeHold);  // still holding
  EXPECT_NE(m.reason().find("no odometry (cleared; holding until a new trajectory)"), std::string::npos);
  EXPECT_TRUE(m.latched());
  EXPECT_TRUE(m.following_allowed());
  EXPECT_TRUE(m.update({}, 0.6).empty());
  t = m.on_trajectory_switched(0.7);
  ASSERT_EQ(t.size(), 1u);
  EXPECT_EQ(t[0].from, Failsafe::OdometryStale);
  EXPECT_EQ(t[0].to, Failsafe::None);
  EXPECT_EQ(m.failsafe(), Failsafe::None);
  EXPECT_EQ(m.action(), FailsafeAction::None);
  EXPECT_FALSE(m.latched());
}

TEST(Failsafe, ConditionReturningWhileLatchedIsReappliedAsActive) {
  FailsafeMachine m(GroundLinkAction::Hold);
  m.update(only(Failsafe::PlannerLost), 0.0);
  m.update({}, 0.1);  // cleared, latched
  const auto t = m.update(only(Failsafe::PlannerLost), 0.2);
  ASSERT_EQ(t.size(), 1u);  // cleared -> active again
  EXPECT_FALSE(m.following_allowed());
}

TEST(Failsafe, TrajectoryEndEventsLatchWithoutBlocking) {
  FailsafeMachine m(GroundLinkAction::Hold);
  auto t = m.update(only(Failsafe::TrajectoryStale, "trajectory 3 ended in motion"), 0.0);
  ASSERT_EQ(t.size(), 1u);
  EXPECT_EQ(t[0].action, FailsafeAction::BrakeHold);
  t = m.update({}, 0.02);  // an event: false at the next tick
  EXPECT_TRUE(t.empty());
  EXPECT_EQ(m.failsafe(), Failsafe::TrajectoryStale);
  EXPECT_EQ(m.reason(), "trajectory 3 ended in motion");  // no "(cleared)" for an event
  EXPECT_TRUE(m.following_allowed());
  m.on_trajectory_switched(0.5);
  EXPECT_EQ(m.failsafe(), Failsafe::None);

  t = m.update(only(Failsafe::TrajectoryFinished, "done"), 1.0);
  ASSERT_EQ(t.size(), 1u);
  EXPECT_EQ(t[0].action, FailsafeAction::HoldEnd);
  m.update({}, 1.02);
  EXPECT_EQ(m.failsafe(), Failsafe::TrajectoryFinished);
  EXPECT_TRUE(m.following_allowed());
}

TEST(Failsafe, WeakerHoldWhileAStrongerOneIsLatched) {
  FailsafeMachine m(GroundLinkAction::Hold);
  m.update(only(Failsafe::Geofence, "outside"), 0.0);
  const auto t = m.update(only(Failsafe::TrajectoryFinished), 0.1);  // hold-end < brake-hold
  EXPECT_EQ(m.failsafe(), Failsafe::Geofence);  // the latched brake-hold stays reported, cleared
  for (const auto& x : t) EXPECT_EQ(x.action, FailsafeAction::None);
  EXPECT_NE(m.reason().find("(cleared; holding)"), std::string::npos);
}

TEST(Failsafe, ContinueClearsByItself) {
  FailsafeMachine m(GroundLinkAction::Continue);
  m.update(only(Failsafe::GroundLinkLost, "no ground"), 0.0);
  EXPECT_EQ(m.action(), FailsafeAction::Continue);
  EXPECT_FALSE(m.latched());
  const auto t = m.update({}, 1.0);
  ASSERT_EQ(t.size(), 1u);
  EXPECT_EQ(t[0].to, Failsafe::None);
  EXPECT_EQ(m.failsafe(), Failsafe::None);
}

TEST(Failsafe, ContinueWhileAHoldIsLatched) {
  FailsafeMachine m(GroundLinkAction::Continue);
  m.update(only(Failsafe::PlannerLost), 0.0);
  m.update(only(Failsafe::GroundLinkLost, "no ground"), 0.1);  // planner back, ground gone
  EXPECT_EQ(m.failsafe(), Failsafe::GroundLinkLost);
  EXPECT_EQ(m.action(), FailsafeAction::BrakeHold);  // the hold is still in force
  EXPECT_NE(m.reason().find("planner-lost hold still in force"), std::string::npos);
  m.on_trajectory_switched(0.2);  // following resumes; the ground loss is still reported
  EXPECT_EQ(m.failsafe(), Failsafe::GroundLinkLost);
  EXPECT_EQ(m.action(), FailsafeAction::Continue);
}

TEST(Failsafe, LandLatchesUntilReset) {
  FailsafeMachine m(GroundLinkAction::Land);
  m.update(only(Failsafe::GroundLinkLost, "no ground"), 0.0);
  auto t = m.update({}, 1.0);  // the ground station is back: still landing
  EXPECT_EQ(m.failsafe(), Failsafe::GroundLinkLost);
  EXPECT_EQ(m.action(), FailsafeAction::Land);
  EXPECT_NE(m.reason().find("(cleared; landing)"), std::string::npos);
  EXPECT_FALSE(m.following_allowed());
  EXPECT_TRUE(m.on_trajectory_switched(1.1).empty());  // a trajectory does not undo a landing
  EXPECT_EQ(m.action(), FailsafeAction::Land);
  // A brake-hold condition during the landing does not downgrade it.
  t = m.update(only(Failsafe::OdometryStale), 1.2);
  for (const auto& x : t) EXPECT_NE(x.action, FailsafeAction::BrakeHold);
  EXPECT_EQ(m.action(), FailsafeAction::Land);
  m.reset();  // landed
  EXPECT_EQ(m.failsafe(), Failsafe::None);
  EXPECT_TRUE(m.following_allowed());
  EXPECT_FALSE(m.latched());
}

}  // namespace
}  // namespace kestrel::fc
