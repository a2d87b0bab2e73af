#include "kestrel/fc/failsafe.hpp"

namespace kestrel::fc {
namespace {

// Ties in severity go to the first listed.
constexpr Failsafe kPriority[] = {Failsafe::FcLinkLost,  Failsafe::OdometryStale,   Failsafe::Geofence,
                                  Failsafe::GroundLinkLost, Failsafe::PlannerLost, Failsafe::TrajectoryStale,
                                  Failsafe::TrajectoryFinished};

int severity(FailsafeAction a) { return static_cast<int>(a); }

// Trajectory end conditions are events, true in the tick the trajectory ends; the others are states.
bool is_event(Failsafe f) { return f == Failsafe::TrajectoryFinished || f == Failsafe::TrajectoryStale; }

}  // namespace

const char* to_string(Failsafe f) {
  switch (f) {
    case Failsafe::None: return "none";
    case Failsafe::TrajectoryFinished: return "trajectory-finished";
    case Failsafe::TrajectoryStale: return "trajectory-stale";
    case Failsafe::PlannerLost: return "planner-lost";
    case Failsafe::OdometryStale: return "odometry-stale";
    case Failsafe::GroundLinkLost: return "ground-link-lost";
    case Failsafe::Geofence: return "geofence";
    case Failsafe::FcLinkLost: return "fc-link-lost";
  }
  return "?";
}

const char* to_string(FailsafeAction a) {
  switch (a) {
    case FailsafeAction::None: return "none";
    case FailsafeAction::Continue: return "continue";
    case FailsafeAction::HoldEnd: return "hold-end";
    case FailsafeAction::BrakeHold: return "brake-hold";
    case FailsafeAction::Land: return "land";
  }
  return "?";
}

FailsafeMachine::FailsafeMachine(GroundLinkAction ground_link_lost_action) : ground_action_(ground_link_lost_action) {}

FailsafeAction FailsafeMachine::action_of(Failsafe f, GroundLinkAction ground) {
  switch (f) {
    case Failsafe::None: return FailsafeAction::None;
    case Failsafe::TrajectoryFinished: return FailsafeAction::HoldEnd;
    case Failsafe::GroundLinkLost:
      return ground == GroundLinkAction::Continue ? FailsafeAction::Continue
             : ground == GroundLinkAction::Hold  ? FailsafeAction::BrakeHold
                                                 : FailsafeAction::Land;
    default: return FailsafeAction::BrakeHold;
  }
}

void FailsafeMachine::report(Failsafe f, FailsafeAction apply, std::string reason, bool cleared, double now_s,
                             std::vector<FailsafeTransition>* out) {
  const FailsafeAction in_force =
      severity(latched_action_) > severity(action_of(f, ground_action_)) ? latched_action_ : action_of(f, ground_action_);
  const bool changed = f != reported_ || in_force != action_ || apply != FailsafeAction::None || cleared != cleared_;
  const Failsafe from = reported_;
  reported_ = f;
  cleared_ = cleared;
  action_ = in_force;
  reason_ = std::move(reason);
  if (changed) out->push_back({from, f, apply, reason_, now_s});
}

std::vector<FailsafeTransition> FailsafeMachine::update(const FailsafeConditions& c, double now_s) {
  Failsafe best = Failsafe::None;
  FailsafeAction best_action = FailsafeAction::None;
  blocking_ = false;
  for (Failsafe f : kPriority) {
    if (!c[f].active) continue;
    const FailsafeAction a = action_of(f, ground_action_);
    if (a == FailsafeAction::BrakeHold || a == FailsafeAction::Land) blocking_ = true;
    if (severity(a) > severity(best_action)) best = f, best_action = a;
  }

  best_reason_ = best != Failsafe::None ? c[best].reason : std::string();
  std::vector<FailsafeTransition> out;
  if (best != Failsafe::None) {
    FailsafeAction apply = FailsafeAction::None;
    const bool holds = best_action == FailsafeAction::HoldEnd || best_action == FailsafeAction::BrakeHold ||
                       best_action == FailsafeAction::Land;
    // A new hold, a more severe one, or another condition of the same severity: (re)apply it.
    if (holds && (severity(best_action) > severity(latched_action_) ||
                  (severity(best_action) == severity(latched_action_) && best != latched_ &&
                   best_action != FailsafeAction::Land))) {
      latched_ = best;
      latched_action_ = best_action;
      latched_reason_ = c[best].reason;
      apply = best_action;
    }
    // A weaker condition while a stronger hold is latched: the hold stays in force and is reported.
    if (severity(best_action) < severity(latched_action_) && best_action != FailsafeAction::Continue)
      report(latched_, FailsafeAction::None,
             latched_reason_ + (is_event(latched_)                         ? ""
                                : latched_action_ == FailsafeAction::Land ? " (cleared; landing)"
                                                                          : " (cleared; holding)"),
             !is_event(latched_), now_s, &out);
    else if (severity(best_action) < severity(latched_action_))
      report(best, FailsafeAction::None, c[best].reason + "; " + to_string(latched_) + " hold still in force", false,
             now_s, &out);
    else
      report(best, apply, c[best].reason, false, now_s, &out);
  } else if (latched_ != Failsafe::None) {
    std::string why = latched_reason_;
    if (!is_event(latched_))
      why += latched_action_ == FailsafeAction::Land ? " (cleared; landing)" : " (cleared; holding until a new trajectory)";
    report(latched_, FailsafeAction::None, why, !is_event(latched_), now_s, &out);
  } else {
    report(Failsafe::None, FailsafeAction::None, "", false, now_s, &out);
  }
  return out;
}

bool FailsafeMachine::following_allowed() const { return !blocking_ && latched_action_ != FailsafeAction::Land; }

std::vector<FailsafeTransition> FailsafeMachine::on_trajectory_switched(double now_s) {
  std::vector<FailsafeTransition> out;
  if (latched_action_ == FailsafeAction::Land || latched_ == Failsafe::None) return out;
  latched_ = Failsafe::None;
  latched_action_ = FailsafeAction::None;
  latched_reason_.clear();
  // A continue-type condition may still be true; it shows again at the next update.
  if (action_of(reported_, ground_action_) == FailsafeAction::Continue)
    report(reported_, FailsafeAction::None, best_reason_, false, now_s, &out);
  else
    report(Failsafe::None, FailsafeAction::None, "", false, now_s, &out);
  return out;
}

void FailsafeMachine::reset() {
  latched_ = Failsafe::None;
  latched_action_ = FailsafeAction::None;
  latched_reason_.clear();
  reported_ = Failsafe::None;
  action_ = FailsafeAction::None;
  reason_.clear();
  blocking_ = false;
  cleared_ = false;
}

}  // namespace kestrel::fc
