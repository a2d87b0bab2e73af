#include "kestrel/mission/sequencer.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace kestrel::mission {
namespace {

std::string seconds_text(double s) { return std::to_string(static_cast<int>(s)) + " s"; }

}  // namespace

const char* to_string(SequencePhase p) {
  switch (p) {
    case SequencePhase::kIdle: return "IDLE";
    case SequencePhase::kArm: return "ARM";
    case SequencePhase::kTakeoff: return "TAKEOFF";
    case SequencePhase::kFollow: return "FOLLOW";
    case SequencePhase::kFly: return "FLY";
    case SequencePhase::kLand: return "LAND";
    case SequencePhase::kDone: return "DONE";
  }
  return "?";
}

void SequencerConfig::validate() const {
  auto require = [](bool ok, const char* field) {
    if (!ok) throw std::invalid_argument(std::string("SequencerConfig: ") + field + " must be positive and finite");
  };
  require(takeoff_timeout_s > 0 && std::isfinite(takeoff_timeout_s), "takeoff_timeout_s");
  require(land_timeout_s > 0 && std::isfinite(land_timeout_s), "land_timeout_s");
  require(command_timeout_s > 0 && std::isfinite(command_timeout_s), "command_timeout_s");
  require(airborne_tolerance_m > 0 && std::isfinite(airborne_tolerance_m), "airborne_tolerance_m");
  require(odometry_timeout_s > 0 && std::isfinite(odometry_timeout_s), "odometry_timeout_s");
}

MissionSequencer::MissionSequencer(const SequencerConfig& config) : config_(config) { config_.validate(); }

void MissionSequencer::start(const FlightPlan& plan) {
  if (phase_ != SequencePhase::kIdle) throw std::logic_error("MissionSequencer::start: a sequence is under way");
  if (!std::isfinite(plan.takeoff_altitude_m) || (plan.goal && !plan.goal->allFinite()))
    throw std::invalid_argument("MissionSequencer::start: the plan's altitude and goal must be finite");
  plan_ = plan;
  phase_ = SequencePhase::kArm;
}

void MissionSequencer::end_flight(const std::string& why) {
  if (phase_ == SequencePhase::kLand || phase_ == SequencePhase::kDone || end_requested_) return;
  end_requested_ = why;
}

void MissionSequencer::abort(const std::string& why) {
  if (phase_ == SequencePhase::kDone) return;
  outcome_ = why;
  phase_ = SequencePhase::kDone;
}

void MissionSequencer::go(SequencePhase p, double now_s) {
  phase_ = p;
  phase_since_s_ = now_s;
}

void MissionSequencer::finish(const std::string& outcome, double now_s) {
  if (outcome_.empty()) outcome_ = outcome;
  go(SequencePhase::kDone, now_s);
}

CommandRequest MissionSequencer::send(VehicleCommandKind command, float altitude_m, double now_s, SequencerStep* out) {
  CommandRequest c{++request_id_, command, altitude_m};
  pending_ = command;
  command_sent_s_ = now_s;
  out->command = c;
  out->events.push_back(std::string(to_string(command)) + " sent");
  return c;
}

// The pending command's final answer, if it has one: an ack for it that is not IN_PROGRESS, or
// command_timeout_s without one.
MissionSequencer::Answer MissionSequencer::answer(const SequencerInputs& in) const {
  Answer a;
  if (in.ack && in.ack->request_id == request_id_ && in.ack->result != AckResult::kInProgress) {
    a.final = true;
    a.accepted = in.ack->result == AckResult::kAccepted;
    a.why = in.ack->message;
  } else if (in.now_s - command_sent_s_ > config_.command_timeout_s) {
    a.final = true;
    a.why = "no answer from the flight-controller bridge within " + seconds_text(config_.command_timeout_s);
  }
  return a;
}

bool MissionSequencer::fresh_odometry(const SequencerInputs& in) const {
  return in.odometry && in.odometry->position_m.allFinite() && in.now_s - in.odometry->stamp_s <= config_.odometry_timeout_s;
}

SequencerStep MissionSequencer::step(const SequencerInputs& in) {
  SequencerStep out;
  switch (phase_) {
    case SequencePhase::kIdle:
    case SequencePhase::kDone: break;
    case SequencePhase::kArm: on_arm(in, &out); break;
    case SequencePhase::kTakeoff: on_takeoff(in, &out); break;
    case SequencePhase::kFollow: on_follow(in, &out); break;
    case SequencePhase::kFly: on_fly(in, &out); break;
    case SequencePhase::kLand: on_land(in, &out); break;
  }
  return out;
}

void MissionSequencer::on_arm(const SequencerInputs& in, SequencerStep* out) {
  if (request_id_ == 0) {  // the first step of the sequence
    if (end_requested_) return finish("aborted: " + *end_requested_, in.now_s);
    go(SequencePhase::kArm, in.now_s);
    send(VehicleCommandKind::kArm, 0.0f, in.now_s, out);
    return;
  }
  const Answer a = answer(in);
  if (!a.final) return;
  if (!a.accepted) return finish("aborted: ARM refused: " + a.why, in.now_s);
  go(SequencePhase::kTakeoff, in.now_s);
  send(VehicleCommandKind::kTakeoff, static_cast<float>(plan_.takeoff_altitude_m), in.now_s, out);
}

void MissionSequencer::on_takeoff(const SequencerInputs& in, SequencerStep* out) {
  if (end_requested_) return finish("aborted: " + *end_requested_, in.now_s);
  if (in.ack && in.ack->request_id == request_id_ && in.ack->result != AckResult::kAccepted &&
      in.ack->result != AckResult::kInProgress) {
    return finish("aborted: TAKEOFF refused: " + in.ack->message, in.now_s);
  }
  const bool bridge_airborne = in.vehicle && in.vehicle->phase == FlightPhase::kAirborne;
  if (bridge_airborne && fresh_odometry(in) &&
      in.odometry->position_m.z() > plan_.takeoff_altitude_m - config_.airborne_tolerance_m) {
    char line[48];
    std::snprintf(line, sizeof line, "airborne at %.2f m", in.odometry->position_m.z());
    out->events.push_back(line);
    go(SequencePhase::kFollow, in.now_s);
    send(VehicleCommandKind::kStartFollowing, 0.0f, in.now_s, out);
  } else if (in.now_s - phase_since_s_ > config_.takeoff_timeout_s) {
    finish("aborted: not airborne within " + seconds_text(config_.takeoff_timeout_s), in.now_s);
  }
}

void MissionSequencer::on_follow(const SequencerInputs& in, SequencerStep* out) {
  if (end_requested_) return finish("aborted: " + *end_requested_, in.now_s);
  const Answer a = answer(in);
  if (!a.final) return;
  if (!a.accepted) return finish("aborted: START_FOLLOWING refused: " + a.why, in.now_s);
  // Holding: the goal is where the climb ended.
  if (!plan_.goal && !fresh_odometry(in)) return finish("aborted: no odometry to hold at", in.now_s);
  out->goal = plan_.goal ? *plan_.goal : in.odometry->position_m;
  out->flight_started = true;
  flight_start_s_ = in.now_s;
  go(SequencePhase::kFly, in.now_s);
}

void MissionSequencer::on_fly(const SequencerInputs& in, SequencerStep* out) {
  const double flying_s = in.now_s - phase_since_s_;
  std::string ending;
  if (end_requested_) {
    ending = *end_requested_;
  } else if (!plan_.goal && plan_.hold_s > 0 && flying_s > plan_.hold_s) {
    ending = "held position for " + seconds_text(plan_.hold_s);
  } else if (plan_.goal && plan_.goal_timeout_s > 0 && flying_s > plan_.goal_timeout_s) {
    ending = "goal not reached within " + seconds_text(plan_.goal_timeout_s);
  }
  if (ending.empty()) return;
  outcome_ = ending;
  out->flight_ended = true;
  go(SequencePhase::kLand, in.now_s);
  send(VehicleCommandKind::kLand, 0.0f, in.now_s, out);
}

void MissionSequencer::on_land(const SequencerInputs& in, SequencerStep* out) {
  if (in.vehicle && !in.vehicle->armed && in.vehicle->phase == FlightPhase::kGround) {
    landed_ = true;
    out->events.push_back("landed and disarmed");
    return finish(outcome_, in.now_s);
  }
  if (in.now_s - phase_since_s_ > config_.land_timeout_s) {
    out->events.push_back("not landed and disarmed within " + seconds_text(config_.land_timeout_s));
    finish(outcome_, in.now_s);
  }
}

}  // namespace kestrel::mission
