// The operator's flight sequence for one vehicle, as a library (style of planning's ReplanFsm:
// explicit time, an inputs struct, no clock and no DDS inside):
//
//   start(plan) -> ARM -> TAKEOFF(altitude) -> [airborne] -> START_FOLLOWING -> goal on planner/goal
//     -> FLY until end_flight(why) (the operator, or a judge), the plan's hover time or goal timeout
//     -> LAND -> [landed and disarmed] -> DONE (outcome)
//
// Every decision comes from what a real vehicle reports: the bridge's vehicle/status (link, armed,
// flight phase), its odometry and the answers to our commands (vehicle/command_ack). Airborne:
// the bridge's phase is AIRBORNE and odometry is within airborne_tolerance_m of the take-off
// altitude (the bridge accepts START_FOLLOWING only once its own phase is airborne, which can trail
// the altitude by a status period). Landed: vehicle/status says disarmed on the ground. A refused
// or unanswered command, no link, or a missed deadline ends the sequence with the reason.
// kestrel-mission (components/evaluation) flies simulated scenarios with it; the ground station
// and `kestrel cmd` command a real vehicle with it. Not thread safe.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "kestrel/mission/vehicle_types.hpp"

namespace kestrel::mission {

struct SequencerConfig {
  double takeoff_timeout_s = 30.0;   // TAKEOFF accepted -> airborne
  double land_timeout_s = 30.0;      // LAND sent -> landed and disarmed
  double command_timeout_s = 10.0;   // a command without a final answer after this has failed
  double airborne_tolerance_m = 0.15;  // odometry this close below the take-off altitude is airborne
  double odometry_timeout_s = 0.5;   // older odometry does not count as the vehicle's position
  void validate() const;             // throws std::invalid_argument naming the field
};

// One flight: where to climb to, and either a goal or a hold at the take-off point.
struct FlightPlan {
  double takeoff_altitude_m = 1.0;       // world z (ENU) the vehicle climbs to
  std::optional<Eigen::Vector3d> goal;   // fly there; none: hold where the climb ended
  double hold_s = 0.0;                   // no goal: end the flight after holding this long (0: until told)
  double goal_timeout_s = 0.0;           // a goal: end the flight after this long (0: until told)
};

struct SequencerInputs {
  double now_s = 0.0;
  std::optional<VehicleState> vehicle;     // latest vehicle/status
  std::optional<VehicleOdometry> odometry; // latest vehicle/odometry
  std::optional<CommandAck> ack;           // latest answer to any command (request ids are matched here)
};

enum class SequencePhase : uint8_t { kIdle, kArm, kTakeoff, kFollow, kFly, kLand, kDone };
const char* to_string(SequencePhase p);

struct SequencerStep {
  std::optional<CommandRequest> command;  // send on vehicle/command
  std::optional<Eigen::Vector3d> goal;    // send on planner/goal
  bool flight_started = false;            // the goal (or hold point) was sent this step
  bool flight_ended = false;              // the flight phase ended this step (LAND follows)
  std::vector<std::string> events;        // what happened, one line each, for the log
};

class MissionSequencer {
 public:
  explicit MissionSequencer(const SequencerConfig& config);

  // Begins the sequence (ARM at the next step). Only from kIdle.
  void start(const FlightPlan& plan);
  // Ends the flight phase with this outcome (LAND follows). Before the flight phase: aborts the
  // sequence with it (nothing more is sent). Ignored once landing.
  void end_flight(const std::string& why);
  // Ends the sequence now, sending nothing (a judge saw a component die).
  void abort(const std::string& why);

  SequencerStep step(const SequencerInputs& in);

  SequencePhase phase() const { return phase_; }
  double phase_since_s() const { return phase_since_s_; }
  bool done() const { return phase_ == SequencePhase::kDone; }
  // Why the flight phase ended ("goal reached", "held position for 30 s", "aborted: ARM refused: …").
  const std::string& outcome() const { return outcome_; }
  // Whether the vehicle came back down as asked (false: not landed within land_timeout_s, or the
  // sequence was aborted).
  bool landed() const { return landed_; }
  std::optional<double> flight_start_s() const { return flight_start_s_; }
  const FlightPlan& plan() const { return plan_; }

 private:
  struct Answer {
    bool final = false;
    bool accepted = false;
    std::string why;  // when refused
  };
  void go(SequencePhase p, double now_s);
  CommandRequest send(VehicleCommandKind command, float altitude_m, double now_s, SequencerStep* out);
  Answer answer(const SequencerInputs& in) const;
  void finish(const std::string& outcome, double now_s);
  bool fresh_odometry(const SequencerInputs& in) const;

  void on_arm(const SequencerInputs& in, SequencerStep* out);
  void on_takeoff(const SequencerInputs& in, SequencerStep* out);
  void on_follow(const SequencerInputs& in, SequencerStep* out);
  void on_fly(const SequencerInputs& in, SequencerStep* out);
  void on_land(const SequencerInputs& in, SequencerStep* out);

  SequencerConfig config_;
  FlightPlan plan_;
  SequencePhase phase_ = SequencePhase::kIdle;
  double phase_since_s_ = 0.0;
  bool phase_started_ = false;  // phase_since_s_ is set at the first step of a phase
  uint32_t request_id_ = 0;
  VehicleCommandKind pending_ = VehicleCommandKind::kArm;
  double command_sent_s_ = 0.0;
  std::optional<std::string> end_requested_;
  std::optional<double> flight_start_s_;
  std::string outcome_;
  bool landed_ = false;
};

}  // namespace kestrel::mission
