// The bridge's failsafe state machine: which failsafe is in force, what it makes the bridge do,
// and when following may resume. Pure logic: the bridge evaluates the conditions each tick
// (timeouts, geofence, trajectory end) and applies the action to the setpoint stream.
//
//   condition            action                    (numbers: kestrel_msgs/VehicleStatus FAILSAFE_*)
//   fc link lost     7   brake to a stop, hold
//   odometry stale   4   brake to a stop, hold     (the brake needs no odometry)
//   geofence         6   brake to a stop, hold
//   ground link lost 5   continue | hold | land    (config)
//   planner lost     3   brake to a stop, hold
//   trajectory stale 2   brake to a stop, hold     (it ended in motion and no new one came)
//   trajectory done  1   hold its end              (it ended at rest)
//
// Several true at once: the most severe action wins (land > brake-hold > hold-end > continue),
// ties go to the one listed first. A hold latches: when its condition clears the vehicle keeps
// holding, reported as the old failsafe "(cleared)", until the bridge switches to a new
// trajectory (on_trajectory_switched), which following() allows only while no brake-hold or land
// condition is true. Land latches until reset() (landed / disarmed). Continue clears by itself.
// Not thread safe.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace kestrel::fc {

enum class Failsafe : std::uint8_t {
  None = 0, TrajectoryFinished = 1, TrajectoryStale = 2, PlannerLost = 3, OdometryStale = 4,
  GroundLinkLost = 5, Geofence = 6, FcLinkLost = 7
};
const char* to_string(Failsafe f);

enum class FailsafeAction : std::uint8_t { None = 0, Continue = 1, HoldEnd = 2, BrakeHold = 3, Land = 4 };
const char* to_string(FailsafeAction a);

enum class GroundLinkAction : std::uint8_t { Continue, Hold, Land };

struct FailsafeConditions {
  struct Condition {
    bool active = false;
    std::string reason;  // one line: "no odometry for 0.31 s (timeout 0.25 s)"
  };
  std::array<Condition, 8> by_failsafe;  // indexed by Failsafe; [None] unused
  Condition& operator[](Failsafe f) { return by_failsafe[static_cast<std::size_t>(f)]; }
  const Condition& operator[](Failsafe f) const { return by_failsafe[static_cast<std::size_t>(f)]; }
  void set(Failsafe f, std::string reason) { (*this)[f] = {true, std::move(reason)}; }
};

struct FailsafeTransition {
  Failsafe from = Failsafe::None, to = Failsafe::None;
  FailsafeAction action = FailsafeAction::None;  // what the bridge must do now
  std::string reason;
  double time_s = 0.0;
};

class FailsafeMachine {
 public:
  explicit FailsafeMachine(GroundLinkAction ground_link_lost_action);

  // Evaluates this tick's conditions; returns the transition when the failsafe in force changes
  // (the bridge logs it and applies its action).
  std::vector<FailsafeTransition> update(const FailsafeConditions& conditions, double now_s);
  // True while a new trajectory may be switched to: no brake-hold or land condition is true
  // (as of the last update) and no landing is latched.
  bool following_allowed() const;
  // The bridge switched to a new trajectory: a latched hold is over.
  std::vector<FailsafeTransition> on_trajectory_switched(double now_s);
  // Landed or disarmed: everything latched is forgotten.
  void reset();

  Failsafe failsafe() const { return reported_; }
  FailsafeAction action() const { return action_; }
  const std::string& reason() const { return reason_; }
  bool latched() const { return latched_ != Failsafe::None; }
  static FailsafeAction action_of(Failsafe f, GroundLinkAction ground);

 private:
  void report(Failsafe f, FailsafeAction apply, std::string reason, bool cleared, double now_s,
              std::vector<FailsafeTransition>* out);

  GroundLinkAction ground_action_;
  Failsafe reported_ = Failsafe::None;
  FailsafeAction action_ = FailsafeAction::None;
  std::string reason_;
  Failsafe latched_ = Failsafe::None;  // the hold / land in force
  FailsafeAction latched_action_ = FailsafeAction::None;
  std::string latched_reason_;
  std::string best_reason_;  // of the strongest condition true at the last update
  bool blocking_ = false;  // a brake-hold or land condition is true
  bool cleared_ = false;   // reporting a latched failsafe whose condition has cleared
};

}  // namespace kestrel::fc
