// Runs one vehicle command as a sequence of COMMAND_LONGs, each sent until the flight controller
// acknowledges it: resent every retry_interval_s (confirmation 0, 1, 2, ...) up to max_attempts,
// then given up as a timeout. An IN_PROGRESS ack keeps it waiting (up to in_progress_timeout_s).
// ACCEPTED moves to the next step; any other result ends the sequence with that result. A step
// may have an earliest time (PX4 wants setpoints streaming before OFFBOARD is requested).
//
// The request's ack carries the result of the step that ended the sequence (the FC's MAV_RESULT,
// or TIMEOUT) and a line saying which step. Not thread safe (the bridge holds it under its lock).
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "kestrel/mavlink/messages.hpp"

namespace kestrel::fc {

// Mirrors kestrel_msgs/VehicleCommand (command codes) and VehicleCommandAck (results).
enum class CommandKind : std::uint8_t { Arm = 1, Disarm = 2, Takeoff = 3, Land = 4, Hold = 5, StartFollowing = 6, StopFollowing = 7 };
const char* command_name(std::uint8_t command);  // "arm", ..., "unknown"

enum class CommandResult : std::uint8_t {
  Accepted = 0, TemporarilyRejected = 1, Denied = 2, Unsupported = 3, Failed = 4, InProgress = 5,
  Timeout = 100, NoLink = 101, Refused = 102
};
const char* to_string(CommandResult r);

struct CommandRequest {
  std::uint32_t request_id = 0;
  std::uint8_t command = 0;  // CommandKind value; anything else is refused
  float altitude_m = 0.0F;   // TAKEOFF: target height, world z (ENU), m
};

struct CommandReply {
  std::uint32_t request_id = 0;
  std::uint8_t command = 0;
  CommandResult result = CommandResult::Accepted;
  std::string message;
};

struct CommandStep {
  std::string description;          // "switch to OFFBOARD"
  mavlink::CommandLong command;
  double earliest_s = 0.0;          // not sent before this (system clock); 0: at once
};

struct CommandRunnerConfig {
  double retry_interval_s = 0.5;
  int max_attempts = 3;
  double in_progress_timeout_s = 10.0;
  void validate() const;
};

class CommandRunner {
 public:
  explicit CommandRunner(CommandRunnerConfig config);

  // Starts a sequence (an empty one completes ACCEPTED at the next poll). Only one runs at a time:
  // the caller checks busy().
  void start(const CommandRequest& request, std::vector<CommandStep> steps, double now_s);
  bool busy() const { return active_; }
  const CommandRequest& request() const { return request_; }
  // Ends the running sequence with this result (a LAND preempting a TAKEOFF, the link lost).
  std::optional<CommandReply> cancel(CommandResult result, const std::string& why);

  // A COMMAND_ACK from the FC; acks for other commands are ignored.
  void on_ack(const mavlink::CommandAck& ack, double now_s);
  // Sends what is due through send; returns the reply when the sequence has ended.
  std::optional<CommandReply> poll(double now_s, const std::function<void(const mavlink::CommandLong&)>& send);

  // A step finished with ACCEPTED since the last call (the bridge acts on some, e.g. OFFBOARD
  // accepted starts the climb): its index in the sequence.
  std::optional<std::size_t> take_accepted_step();
  // Step i of the current (or last) sequence.
  const CommandStep& step(std::size_t i) const { return steps_.at(i); }

 private:
  CommandRunnerConfig config_;
  bool active_ = false;
  CommandRequest request_;
  std::vector<CommandStep> steps_;
  std::size_t step_ = 0;
  int attempts_ = 0;
  double last_sent_s_ = 0.0;
  double in_progress_since_s_ = 0.0;
  bool in_progress_ = false;
  std::optional<mavlink::CommandAck> ack_;
  std::optional<std::size_t> accepted_step_;
};

}  // namespace kestrel::fc
