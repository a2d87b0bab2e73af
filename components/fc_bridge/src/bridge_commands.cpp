// Vehicle commands: checks, then COMMAND_LONG sequences per autopilot (autopilot.hpp), then the
// reply with the flight controller's result.
#include <cmath>
#include <cstdio>

#include "bridge_impl.hpp"
#include "kestrel/mavlink/autopilot_modes.hpp"
#include "kestrel/mavlink/enums.hpp"

namespace kestrel::fc {

namespace ml = kestrel::mavlink;

namespace {

const char* control_mode_name(Autopilot a) { return a == Autopilot::Px4 ? "OFFBOARD" : "GUIDED"; }

}  // namespace

void Bridge::Impl::reply(const CommandReply& r) {
  count(r.result == CommandResult::Accepted ? "commands_accepted" : "commands_not_accepted");
  event(r.result == CommandResult::Accepted ? LogLevel::Info : LogLevel::Warning,
        std::string("command ") + command_name(r.command) + " (request " + std::to_string(r.request_id) + "): " +
            to_string(r.result) + (r.message.empty() ? "" : ": " + r.message),
        r.result != CommandResult::Accepted);
  if (out.command_reply) out.command_reply(r);
}

void Bridge::Impl::reply(const CommandRequest& c, CommandResult result, const std::string& message) {
  reply(CommandReply{c.request_id, c.command, result, message});
}

void Bridge::Impl::poll_commands(double now_s) {
  const auto r = runner.poll(now_s, [this](const ml::CommandLong& c) {
    send(c);
    count("mavlink_commands_sent");
  });
  if (auto step = runner.take_accepted_step()) step_accepted(*step, now_s);
  if (r) command_finished(*r, now_s);
}

void Bridge::Impl::step_accepted(std::size_t step, double now_s) {
  // The FC changed state: believe it now rather than at its next heartbeat (up to 1 s later).
  const ml::CommandLong& c = runner.step(step).command;
  if (c.command == ml::mav_cmd::kComponentArmDisarm) monitor.assume_armed(c.param1 > 0.5F);
  if (c.command == ml::mav_cmd::kDoSetMode)
    monitor.assume_mode(config.fc.autopilot == Autopilot::Px4
                            ? ml::px4_custom_mode(static_cast<std::uint8_t>(c.param2), static_cast<std::uint8_t>(c.param3))
                            : static_cast<std::uint32_t>(c.param2));
  if (c.command == ml::mav_cmd::kNavLand) monitor.assume_mode(landing_custom_mode(config.fc.autopilot));
  last_in_control = monitor.state().in_control_mode;

  const auto kind = static_cast<CommandKind>(runner.request().command);
  if (kind == CommandKind::Takeoff && config.fc.autopilot == Autopilot::Px4 && step == 0 && phase == FlightPhase::TakingOff &&
      !px4_takeoff_climbing) {
    generator.takeoff(takeoff_from, takeoff_target_z, now_s, config.takeoff.climb_rate_mps);
    px4_takeoff_climbing = true;
  }
  if (kind == CommandKind::Land) {
    set_phase(FlightPhase::Landing, "land accepted by the flight controller");
    following = false;
    generator.stop();
    generator.clear_pending();
  }
}

void Bridge::Impl::command_finished(const CommandReply& r, double now_s) {
  const bool internal = internal_command;
  internal_command = false;
  if (internal) {
    const bool ok = r.result == CommandResult::Accepted;
    event(ok ? LogLevel::Info : LogLevel::Warning, std::string("bridge's own command: ") + to_string(r.result) + ": " + r.message, !ok);
    if (r.command == static_cast<std::uint8_t>(CommandKind::Land) && r.result != CommandResult::Accepted)
      land_pending = true;  // the failsafe still wants the vehicle down: try again
  } else {
    reply(r);
  }
  if (r.result == CommandResult::Accepted) return;
  switch (static_cast<CommandKind>(r.command)) {
    case CommandKind::Takeoff:
      if (phase == FlightPhase::TakingOff && !px4_takeoff_climbing) {
        set_phase(FlightPhase::Ground, "take-off not accepted");
        generator.stop();
      }
      break;
    case CommandKind::StartFollowing: following = false; break;
    default: break;
  }
  (void)now_s;
}

void Bridge::Impl::start_land(const CommandRequest& request, bool internal, double now_s) {
  internal_command = internal;
  runner.start(request, {{"land", land_command(config.fc.autopilot, fc_target()), 0.0}}, now_s);
  poll_commands(now_s);
}

double Bridge::Impl::control_mode_earliest(double now_s) const {
  if (config.fc.autopilot != Autopilot::Px4) return 0.0;
  return (streaming_since_s ? *streaming_since_s : now_s) + config.px4_prestream_s;
}

void Bridge::Impl::start_internal_control_mode(double now_s) {
  if (runner.busy()) return;
  internal_command = true;
  const std::string what = std::string("retake ") + control_mode_name(config.fc.autopilot) + " after the link loss";
  runner.start(CommandRequest{0, static_cast<std::uint8_t>(CommandKind::Hold), 0.0F},
               {{what, control_mode_command(config.fc.autopilot, fc_target()), control_mode_earliest(now_s)}}, now_s);
  poll_commands(now_s);
}

void Bridge::Impl::on_command(const CommandRequest& c, double now_s) {
  count("commands_received");
  using R = CommandResult;
  if (c.command < 1 || c.command > 7) return reply(c, R::Refused, "unknown command code " + std::to_string(c.command));
  if (!monitor.link_up()) return reply(c, R::NoLink, "no link to the flight controller");
  const auto kind = static_cast<CommandKind>(c.command);
  const bool preempts = kind == CommandKind::Land || kind == CommandKind::Hold;
  if (runner.busy() && !preempts)
    return reply(c, R::TemporarilyRejected, std::string("busy with ") + command_name(runner.request().command));
  if (kind != CommandKind::Arm && kind != CommandKind::Disarm && kind != CommandKind::StopFollowing &&
      !monitor.state().armed)
    return reply(c, R::Refused, "disarmed: arm first");

  switch (kind) {
    case CommandKind::Arm: return command_arm(c, now_s);
    case CommandKind::Disarm: return command_disarm(c, now_s);
    case CommandKind::Takeoff: return command_takeoff(c, now_s);
    case CommandKind::Land: return command_land(c, now_s);
    case CommandKind::Hold: return command_hold(c, now_s);
    case CommandKind::StartFollowing: return command_start_following(c, now_s);
    case CommandKind::StopFollowing: return command_stop_following(c, now_s);
  }
}

// A Land or Hold preempts the running sequence; its requester (unless it was the bridge's own)
// gets a Failed reply naming the command that cancelled it.
void Bridge::Impl::cancel_running(const char* by) {
  if (!runner.busy()) return;
  const bool internal = internal_command;
  auto r = runner.cancel(CommandResult::Failed, std::string("cancelled by ") + by);
  internal_command = false;
  if (r && !internal) reply(*r);
}

// The switch to the autopilot's control mode (OFFBOARD or GUIDED), after the PX4 pre-stream.
void Bridge::Impl::start_control_mode(const CommandRequest& c, double now_s) {
  runner.start(c, {{std::string("switch to ") + control_mode_name(config.fc.autopilot),
                    control_mode_command(config.fc.autopilot, fc_target()), control_mode_earliest(now_s)}},
               now_s);
  poll_commands(now_s);
}

void Bridge::Impl::command_arm(const CommandRequest& c, double now_s) {
  using R = CommandResult;
  if (monitor.state().armed) return reply(c, R::Accepted, "already armed");
  if (phase != FlightPhase::Ground) return reply(c, R::Refused, std::string("not on the ground (") + to_string(phase) + ")");
  if (!odometry_fresh(now_s)) return reply(c, R::Refused, "odometry stale: no position estimate from the flight controller");
  runner.start(c, {{"arm", arm_command(true, fc_target()), 0.0}}, now_s);
  poll_commands(now_s);
}

void Bridge::Impl::command_disarm(const CommandRequest& c, double now_s) {
  using R = CommandResult;
  const FcState& s = monitor.state();
  if (!s.armed) return reply(c, R::Accepted, "already disarmed");
  if (phase == FlightPhase::Airborne || phase == FlightPhase::Landing || px4_takeoff_climbing ||
      (s.landed_state && *s.landed_state == ml::mav_landed_state::kInAir))
    return reply(c, R::Refused, "in the air: land first");
  runner.start(c, {{"disarm", arm_command(false, fc_target()), 0.0}}, now_s);
  poll_commands(now_s);
}

void Bridge::Impl::command_takeoff(const CommandRequest& c, double now_s) {
  using R = CommandResult;
  if (phase != FlightPhase::Ground) return reply(c, R::Refused, std::string("not on the ground (") + to_string(phase) + ")");
  if (!odometry_fresh(now_s)) return reply(c, R::Refused, "odometry stale: no position estimate from the flight controller");
  const Eigen::Vector3d from = odometry_->position_enu;
  const double target_z = c.altitude_m;
  const double lowest = from.z() + config.takeoff.min_height_m;
  if (!std::isfinite(target_z) || target_z < lowest || target_z > config.takeoff.max_altitude_m) {
    char why[160];
    std::snprintf(why, sizeof why, "altitude %.2f m outside [%.2f, %.2f] m (world z)", static_cast<double>(c.altitude_m),
                  lowest, config.takeoff.max_altitude_m);
    return reply(c, R::Refused, why);
  }
  if (!config.geofence.contains(Eigen::Vector3d(from.x(), from.y(), target_z)))
    return reply(c, R::Refused, "the take-off target is outside the geofence");
  takeoff_from = from;
  takeoff_target_z = target_z;
  px4_takeoff_climbing = false;
  set_phase(FlightPhase::TakingOff, "take-off requested");
  const CommandTarget target = fc_target();
  std::vector<CommandStep> steps;
  if (config.fc.autopilot == Autopilot::Px4) {
    // OFFBOARD needs the stream first: hold the ground position until the switch, then climb.
    generator.hold(from);
    steps.push_back({"switch to OFFBOARD", control_mode_command(Autopilot::Px4, target), now_s + config.px4_prestream_s});
  } else {
    generator.stop();  // ArduCopter climbs by itself; setpoints start once it is up
    if (!monitor.state().in_control_mode)
      steps.push_back({"switch to GUIDED", control_mode_command(Autopilot::ArduPilot, target), 0.0});
    steps.push_back({"take off", ardupilot_takeoff_command(target_z - from.z(), target), 0.0});
  }
  runner.start(c, std::move(steps), now_s);
  poll_commands(now_s);
}

void Bridge::Impl::command_land(const CommandRequest& c, double now_s) {
  using R = CommandResult;
  if (phase == FlightPhase::Ground) return reply(c, R::Refused, "on the ground");
  if (phase == FlightPhase::Landing) return reply(c, R::Accepted, "already landing");
  cancel_running("land");
  generator.brake(now_s, odometry());  // hold while the FC takes the land command
  start_land(c, false, now_s);
}

void Bridge::Impl::command_hold(const CommandRequest& c, double now_s) {
  using R = CommandResult;
  if (phase == FlightPhase::Ground || phase == FlightPhase::Landing)
    return reply(c, R::Refused, std::string("not in the air (") + to_string(phase) + ")");
  cancel_running("hold");
  following = false;
  generator.clear_pending();
  generator.brake(now_s, odometry());
  if (phase == FlightPhase::TakingOff) {
    px4_takeoff_climbing = false;
    set_phase(FlightPhase::Airborne, "take-off stopped by hold");
  }
  if (monitor.state().in_control_mode) return reply(c, R::Accepted, "holding (bridge setpoints)");
  start_control_mode(c, now_s);
}

void Bridge::Impl::command_start_following(const CommandRequest& c, double now_s) {
  using R = CommandResult;
  const FcState& s = monitor.state();
  if (phase != FlightPhase::Airborne)
    return reply(c, R::Refused, std::string("not airborne (") + to_string(phase) + "): take off first");
  if (!odometry_fresh(now_s)) return reply(c, R::Refused, "odometry stale");
  if (config.planner.enabled && !planner_alive(now_s))
    return reply(c, R::Refused, "planner '" + config.planner.instance + "' is not alive on system/health");
  if (following && s.in_control_mode) return reply(c, R::Accepted, "already following");
  following = true;
  if (s.in_control_mode) return reply(c, R::Accepted, "following");
  if (generator.rule() == RuleKind::TrackVehicle) generator.brake(now_s, odometry());
  start_control_mode(c, now_s);
}

void Bridge::Impl::command_stop_following(const CommandRequest& c, double now_s) {
  if (!following) return reply(c, CommandResult::Accepted, "not following");
  following = false;
  generator.clear_pending();
  if (generator.rule() == RuleKind::Trajectory) generator.brake(now_s, odometry());
  return reply(c, CommandResult::Accepted, "stopped following: braking to a hold");
}

}  // namespace kestrel::fc
