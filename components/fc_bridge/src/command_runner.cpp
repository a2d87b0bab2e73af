#include "kestrel/fc/command_runner.hpp"

#include <cmath>
#include <stdexcept>

#include "kestrel/mavlink/enums.hpp"

namespace kestrel::fc {

namespace ml = kestrel::mavlink;

const char* command_name(std::uint8_t c) {
  switch (c) {
    case 1: return "arm";
    case 2: return "disarm";
    case 3: return "takeoff";
    case 4: return "land";
    case 5: return "hold";
    case 6: return "start-following";
    case 7: return "stop-following";
    default: return "unknown";
  }
}

const char* to_string(CommandResult r) {
  switch (r) {
    case CommandResult::Accepted: return "accepted";
    case CommandResult::TemporarilyRejected: return "temporarily-rejected";
    case CommandResult::Denied: return "denied";
    case CommandResult::Unsupported: return "unsupported";
    case CommandResult::Failed: return "failed";
    case CommandResult::InProgress: return "in-progress";
    case CommandResult::Timeout: return "timeout";
    case CommandResult::NoLink: return "no-link";
    case CommandResult::Refused: return "refused";
  }
  return "?";
}

void CommandRunnerConfig::validate() const {
  if (!(retry_interval_s > 0.0 && retry_interval_s <= 10.0))
    throw std::invalid_argument("commands: retry_interval_s must be in (0, 10]");
  if (max_attempts < 1 || max_attempts > 20) throw std::invalid_argument("commands: max_attempts must be in [1, 20]");
  if (!(in_progress_timeout_s > 0.0 && in_progress_timeout_s <= 120.0))
    throw std::invalid_argument("commands: in_progress_timeout_s must be in (0, 120]");
}

CommandRunner::CommandRunner(CommandRunnerConfig config) : config_(config) { config_.validate(); }

void CommandRunner::start(const CommandRequest& request, std::vector<CommandStep> steps, double /*now_s*/) {
  active_ = true;
  request_ = request;
  steps_ = std::move(steps);
  step_ = 0;
  attempts_ = 0;
  in_progress_ = false;
  ack_.reset();
  accepted_step_.reset();
}

std::optional<CommandReply> CommandRunner::cancel(CommandResult result, const std::string& why) {
  if (!active_) return std::nullopt;
  active_ = false;
  return CommandReply{request_.request_id, request_.command, result, why};
}

void CommandRunner::on_ack(const ml::CommandAck& ack, double /*now_s*/) {
  if (!active_ || step_ >= steps_.size() || attempts_ == 0) return;
  if (ack.command != steps_[step_].command.command) return;
  ack_ = ack;
}

std::optional<std::size_t> CommandRunner::take_accepted_step() {
  auto s = accepted_step_;
  accepted_step_.reset();
  return s;
}

std::optional<CommandReply> CommandRunner::poll(double now_s, const std::function<void(const ml::CommandLong&)>& send) {
  if (!active_) return std::nullopt;
  auto finish = [&](CommandResult r, std::string message) {
    active_ = false;
    return CommandReply{request_.request_id, request_.command, r, std::move(message)};
  };
  for (;;) {
    if (step_ >= steps_.size()) {
      std::string what = steps_.empty() ? "done" : steps_.back().description + ": accepted";
      return finish(CommandResult::Accepted, what);
    }
    CommandStep& step = steps_[step_];
    if (ack_) {
      const ml::CommandAck ack = *ack_;
      ack_.reset();
      if (ack.result == ml::mav_result::kAccepted) {
        accepted_step_ = step_;
        ++step_;
        attempts_ = 0;
        in_progress_ = false;
        continue;  // the next step may be due at once
      }
      if (ack.result == ml::mav_result::kInProgress) {
        if (!in_progress_) in_progress_since_s_ = now_s;
        in_progress_ = true;
      } else {
        const auto r = ack.result <= ml::mav_result::kInProgress ? static_cast<CommandResult>(ack.result) : CommandResult::Failed;
        return finish(r, step.description + ": flight controller answered " + to_string(r) +
                             (ack.result_param2 != 0 ? " (detail " + std::to_string(ack.result_param2) + ")" : ""));
      }
    }
    if (in_progress_) {
      if (now_s - in_progress_since_s_ > config_.in_progress_timeout_s)
        return finish(CommandResult::Timeout, step.description + ": still in progress after " +
                                                  std::to_string(static_cast<int>(config_.in_progress_timeout_s)) + " s");
      return std::nullopt;
    }
    if (now_s < step.earliest_s) return std::nullopt;
    if (attempts_ == 0 || now_s - last_sent_s_ >= config_.retry_interval_s) {
      if (attempts_ >= config_.max_attempts)
        return finish(CommandResult::Timeout, step.description + ": flight controller never answered (" +
                                                  std::to_string(attempts_) + " attempts)");
      step.command.confirmation = static_cast<std::uint8_t>(attempts_);
      send(step.command);
      last_sent_s_ = now_s;
      ++attempts_;
    }
    return std::nullopt;
  }
}

}  // namespace kestrel::fc
