#include "kestrel/fc/bridge.hpp"

#include <cmath>
#include <cstdio>

#include "bridge_impl.hpp"
#include "kestrel/mavlink/enums.hpp"

namespace kestrel::fc {

namespace ml = kestrel::mavlink;

namespace {

std::string seconds(double s) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f s", s);
  return buf;
}

BridgeConfig validated(BridgeConfig c) {
  c.validate();
  return c;
}

}  // namespace

const char* to_string(FlightPhase p) {
  switch (p) {
    case FlightPhase::Ground: return "ground";
    case FlightPhase::TakingOff: return "taking-off";
    case FlightPhase::Airborne: return "airborne";
    case FlightPhase::Landing: return "landing";
  }
  return "?";
}

Bridge::Impl::Impl(BridgeConfig c, BridgeOutputs o, double now_s)
    : config(validated(std::move(c))),
      out(std::move(o)),
      start_s(now_s),
      sender(config.system_id, config.component_id),
      monitor(config.fc),
      converter(config.odometry, config.clock),
      generator(config.setpoints),
      failsafe(config.ground_link.action),
      runner(config.commands),
      next_heartbeat_s(now_s) {}

std::uint32_t Bridge::Impl::time_boot_ms(double now_s) const {
  return static_cast<std::uint32_t>(std::max(0.0, (now_s - start_s) * 1e3));
}

void Bridge::Impl::event(LogLevel level, const std::string& message, bool status_event) {
  if (out.log) out.log(level, message);
  if (status_event) last_event = message;
}

void Bridge::Impl::set_phase(FlightPhase p, const std::string& why) {
  if (p == phase) return;
  event(LogLevel::Info, std::string("phase ") + to_string(phase) + " -> " + to_string(p) + ": " + why);
  phase = p;
  if (p == FlightPhase::Ground) {  // a flight is over: nothing of it carries into the next
    generator.stop();
    generator.clear_pending();
    failsafe.reset();
    following = false;
    land_pending = false;
    px4_takeoff_climbing = false;
  }
}

bool Bridge::Impl::odometry_fresh(double now_s) const {
  return odometry_ && now_s - odometry_received_s <= config.odometry_timeout_s;
}

bool Bridge::Impl::planner_alive(double now_s) const {
  // kestrel_msgs/Health: STARTING 0, RUNNING 1, DEGRADED 2 are alive; ERROR 3, STOPPING 4 are not.
  return planner_seen && now_s - planner_last_s <= config.planner.timeout_s && planner_state <= 2;
}

bool Bridge::Impl::streaming() const {
  return phase == FlightPhase::Airborne || (phase == FlightPhase::TakingOff && config.fc.autopilot == Autopilot::Px4);
}

// ---------------------------------------------------------------------------------------------
// MAVLink in

void Bridge::Impl::handle_frame(const ml::Frame& frame, double now_s) {
  if (frame.system_id == config.system_id && frame.component_id == config.component_id) {
    count("mavlink_own_frames_ignored");
    return;
  }
  monitor.on_frame(frame, now_s);
  if (frame.system_id != config.fc.system_id) {
    count("mavlink_other_system_frames");
    return;
  }
  const std::size_t frame_bytes = ml::kHeaderLengthV2 + frame.payload_length + ml::kChecksumLength;
  const double received_s = now_s - config.byte_time_s * static_cast<double>(frame_bytes);
  std::optional<VehicleOdometry> sample;
  switch (frame.message_id) {
    case ml::Odometry::kMessageId: sample = converter.on_odometry(*ml::decode<ml::Odometry>(frame), received_s); break;
    case ml::LocalPositionNed::kMessageId:
      sample = converter.on_local_position(*ml::decode<ml::LocalPositionNed>(frame), received_s);
      break;
    case ml::AttitudeQuaternion::kMessageId:
      converter.on_attitude(*ml::decode<ml::AttitudeQuaternion>(frame), received_s);
      break;
    case ml::CommandAck::kMessageId: {
      const ml::CommandAck ack = *ml::decode<ml::CommandAck>(frame);
      // Acks to another sender's commands (a ground station on the same link) are not ours.
      if ((ack.target_system != 0 && ack.target_system != config.system_id) ||
          (ack.target_component != 0 && ack.target_component != config.component_id)) {
        count("command_acks_for_others");
        break;
      }
      runner.on_ack(ack, now_s);
      poll_commands(now_s);
      break;
    }
    case ml::Statustext::kMessageId: {
      const ml::Statustext t = *ml::decode<ml::Statustext>(frame);
      const LogLevel level = t.severity <= ml::mav_severity::kError     ? LogLevel::Error
                             : t.severity <= ml::mav_severity::kWarning ? LogLevel::Warning
                                                                        : LogLevel::Info;
      event(level, "flight controller: " + t.text_string());
      break;
    }
    default: break;
  }
  if (!sample) return;
  odometry_ = *sample;
  odometry_received_s = now_s;
  count("odometry_published");
  if (out.odometry) out.odometry(*sample);
  if (reanchor_after_link && phase == FlightPhase::Airborne &&
      (generator.rule() == RuleKind::Hold || generator.rule() == RuleKind::Brake)) {
    // The FC flew on its own while the link was down: hold where it is now, not where we stopped.
    generator.hold(sample->position_enu);
    reanchor_after_link = false;
    event(LogLevel::Info, "link back: holding where the vehicle is");
  }
}

// ---------------------------------------------------------------------------------------------
// Trajectories

void Bridge::Impl::on_trajectory(const trajectory::Trajectory& t, double now_s) {
  count("trajectories_received");
  // A latched topic delivers the last sample again to a reconnecting reader: same id, same start.
  if (have_last_trajectory_id && t.trajectory_id == last_trajectory_id && generator.pending() == nullptr &&
      generator.active() && generator.active()->start_time() == t.start_time_s) {
    count("trajectories_duplicate");
    return;
  }
  const TrajectoryCheck check = check_trajectory(t, now_s, config.trajectory, config.geofence);
  if (!check.trajectory) {
    count("trajectories_refused");
    count((std::string("trajectories_refused_") + to_string(check.refusal)).c_str());
    event(LogLevel::Warning, check.message, true);
    return;
  }
  last_trajectory_id = t.trajectory_id;
  have_last_trajectory_id = true;
  count("trajectories_accepted");
  generator.offer(check.trajectory);
  if (!following) return;
  // Off-tick: a trajectory that starts now goes out now, not up to one period later.
  if (config.send_on_new_trajectory && phase == FlightPhase::Airborne && check.trajectory->start_time() <= now_s) {
    generator.set_following(failsafe.following_allowed() && monitor.state().in_control_mode);
    const SetpointGenerator::Tick tick = generator.advance(now_s, odometry());
    if (tick.switched) {
      emit_setpoint(tick, now_s);
      emit_setpoint(generator.sample(now_s, odometry()), now_s);
    } else if (!tick.refused.empty()) {
      emit_setpoint(tick, now_s);
    }
  }
}

// ---------------------------------------------------------------------------------------------
// The setpoint loop

void Bridge::Impl::on_link_change(double now_s) {
  if (!monitor.link_up()) {
    link_lost_at_s = now_s;
    was_in_control_before_loss = last_in_control;
    event(LogLevel::Warning, "flight controller link lost: no frame for " + seconds(config.fc.timeout_s), true);
    if (runner.busy()) {
      auto r = runner.cancel(CommandResult::NoLink, std::string(command_name(runner.request().command)) +
                                                        ": link to the flight controller lost");
      if (r) command_finished(*r, now_s);
    }
    return;
  }
  const bool first = monitor.drops() == 0;
  event(LogLevel::Info,
        first ? std::string("flight controller link up (") + to_string(config.fc.autopilot) + ")"
              : "flight controller link re-established after " + seconds(now_s - link_lost_at_s),
        !first);
  streams_requested = false;
  if (!first && phase == FlightPhase::Airborne) reanchor_after_link = true;
  heartbeats_at_link_up = monitor.heartbeats();
  mode_check_after_link_up = !first;
}

void Bridge::Impl::update_phase(double now_s) {
  if (!monitor.link_up()) return;  // the FC's state is stale: keep the phase until it speaks again
  const FcState& s = monitor.state();
  if (!s.armed) {
    set_phase(FlightPhase::Ground, "disarmed");
    last_in_control = s.in_control_mode;
    return;
  }
  const bool fresh_heartbeat = monitor.heartbeats() > heartbeats_at_link_up;
  const bool landed_known = s.landed_state.has_value();
  const bool on_ground = landed_known && *s.landed_state == ml::mav_landed_state::kOnGround;
  const bool in_air = landed_known && !on_ground && *s.landed_state != ml::mav_landed_state::kUndefined;
  switch (phase) {
    case FlightPhase::Ground:
      if (in_air) {
        set_phase(FlightPhase::Airborne, "the flight controller reports it is in the air");
        generator.track_vehicle();
      }
      break;
    case FlightPhase::TakingOff:
      if (s.in_landing_mode) {
        set_phase(FlightPhase::Landing, "the flight controller is landing (" + s.mode + ")");
        generator.stop();
        break;
      }
      if (config.fc.autopilot == Autopilot::Px4 && !px4_takeoff_climbing && s.in_control_mode) {
        generator.takeoff(takeoff_from, takeoff_target_z, now_s, config.takeoff.climb_rate_mps);
        px4_takeoff_climbing = true;
      }
      if (odometry_ && odometry_->position_enu.z() >= takeoff_target_z - config.takeoff.reached_tolerance_m &&
          (config.fc.autopilot == Autopilot::ArduPilot || px4_takeoff_climbing)) {
        const Eigen::Vector3d hold_at = config.fc.autopilot == Autopilot::Px4
                                            ? Eigen::Vector3d(takeoff_from.x(), takeoff_from.y(), takeoff_target_z)
                                            : Eigen::Vector3d(odometry_->position_enu.x(), odometry_->position_enu.y(),
                                                              takeoff_target_z);
        generator.hold(hold_at);
        px4_takeoff_climbing = false;
        set_phase(FlightPhase::Airborne, "reached the take-off height");
      }
      break;
    case FlightPhase::Airborne:
      if (s.in_landing_mode) {
        set_phase(FlightPhase::Landing, "the flight controller is landing (" + s.mode + ")");
        following = false;
        generator.stop();
        break;
      }
      if (mode_check_after_link_up && fresh_heartbeat) {
        mode_check_after_link_up = false;
        if (was_in_control_before_loss && !s.in_control_mode && config.reenter_control_after_link_loss &&
            is_fc_hold_mode(config.fc.autopilot, s.custom_mode)) {
          event(LogLevel::Warning, "the flight controller fell back to " + s.mode + " during the link loss: retaking control", true);
          if (odometry_) generator.hold(odometry_->position_enu);
          start_internal_control_mode(now_s);
          last_in_control = true;  // not "left by the pilot": keep following if it was
          break;
        }
      }
      if (last_in_control && !s.in_control_mode && !mode_check_after_link_up && !runner.busy()) {
        event(LogLevel::Warning, "the flight controller left " +
                                     std::string(config.fc.autopilot == Autopilot::Px4 ? "OFFBOARD" : "GUIDED") +
                                     " (now " + s.mode + "): not commanding",
              true);
        following = false;
        generator.track_vehicle();
      } else if (!last_in_control && s.in_control_mode && generator.rule() == RuleKind::TrackVehicle) {
        generator.brake(now_s, odometry());  // someone else switched it in: hold where it is
      }
      break;
    case FlightPhase::Landing:
      if (on_ground) set_phase(FlightPhase::Ground, "landed");
      break;
  }
  if (fresh_heartbeat || !mode_check_after_link_up) last_in_control = s.in_control_mode;
}

FailsafeConditions Bridge::Impl::evaluate_conditions(double now_s) {
  FailsafeConditions c;
  if (phase != FlightPhase::TakingOff && phase != FlightPhase::Airborne) return c;
  if (!monitor.link_up())
    c.set(Failsafe::FcLinkLost, "no MAVLink frame from the flight controller for more than " + seconds(config.fc.timeout_s));
  if (!odometry_fresh(now_s)) c.set(Failsafe::OdometryStale, "no odometry for more than " + seconds(config.odometry_timeout_s));
  if (config.geofence.enabled) {
    if (odometry_ && !config.geofence.contains(odometry_->position_enu)) {
      c.set(Failsafe::Geofence, "the vehicle is outside the geofence");
    } else if (generator.rule() == RuleKind::Trajectory) {
      const Kinematics k = *generator.commanded(now_s);
      if (!config.geofence.contains(brake_stop_point(k.position, k.velocity, config.setpoints.brake_deceleration_mps2)))
        c.set(Failsafe::Geofence, "trajectory " + std::to_string(generator.active()->id()) +
                                      " would take the vehicle outside the geofence");
    }
  }
  if (config.ground_link.source == GroundLinkSource::Health && ground_seen &&
      now_s - ground_last_s > config.ground_link.timeout_s)
    c.set(Failsafe::GroundLinkLost, "no health from '" + config.ground_link.instance + "' for more than " +
                                        seconds(config.ground_link.timeout_s));
  if (config.planner.enabled && following && !planner_alive(now_s)) {
    std::string why = !planner_seen ? "never seen"
                      : now_s - planner_last_s > config.planner.timeout_s
                          ? "no health for more than " + seconds(config.planner.timeout_s)
                          : std::string(planner_state == 3 ? "reports error" : "reports stopping");
    c.set(Failsafe::PlannerLost, "planner '" + config.planner.instance + "': " + why);
  }
  if (generator.rule() == RuleKind::Trajectory && now_s >= generator.active()->end_time()) {
    const auto& a = generator.active();
    if (a->ends_at_rest())
      c.set(Failsafe::TrajectoryFinished, "trajectory " + std::to_string(a->id()) + " finished: holding its end");
    else
      c.set(Failsafe::TrajectoryStale, "trajectory " + std::to_string(a->id()) +
                                           " ended in motion and no newer one came: braking to a hold");
  }
  return c;
}

void Bridge::Impl::apply(const FailsafeTransition& t, double now_s) {
  count("failsafe_transitions");
  const LogLevel level = t.to == Failsafe::None || t.to == Failsafe::TrajectoryFinished ? LogLevel::Info : LogLevel::Warning;
  event(level, std::string("failsafe ") + to_string(t.from) + " -> " + to_string(t.to) +
                   (t.action != FailsafeAction::None ? std::string(" (") + to_string(t.action) + ")" : "") +
                   (t.reason.empty() ? "" : ": " + t.reason));
  switch (t.action) {
    case FailsafeAction::BrakeHold:
      generator.brake(now_s, odometry());
      if (phase == FlightPhase::TakingOff) {
        px4_takeoff_climbing = false;
        set_phase(FlightPhase::Airborne, "take-off stopped by a failsafe");
      }
      break;
    case FailsafeAction::HoldEnd:
      if (const auto& a = generator.active()) generator.hold(a->sample(a->end_time()).position);
      break;
    case FailsafeAction::Land: land_pending = true; break;
    case FailsafeAction::None:
    case FailsafeAction::Continue: break;
  }
}

void Bridge::Impl::emit_setpoint(const SetpointGenerator::Tick& tick, double now_s) {
  if (tick.switched) {
    count("trajectory_switches");
    for (const auto& t : failsafe.on_trajectory_switched(now_s)) apply(t, now_s);
    event(LogLevel::Debug, "following trajectory " + std::to_string(generator.active()->id()));
  }
  if (!tick.refused.empty()) {
    count("trajectories_refused");
    count("trajectories_refused_jump");
    event(LogLevel::Warning, tick.refused, true);
  }
  if (!tick.setpoint || !streaming()) {
    streaming_since_s.reset();
    return;
  }
  if (!monitor.link_up()) streaming_since_s.reset();
  else if (!streaming_since_s) streaming_since_s = now_s;
  SetpointTarget target;
  target.system_id = config.fc.system_id;
  target.component_id = config.fc.component_id;
  target.send_yaw_rate = config.send_yaw_rate;
  send(to_mavlink(*tick.setpoint, time_boot_ms(now_s), target));
  count("setpoints_sent");
  if (out.setpoint) out.setpoint(*tick.setpoint);
}

void Bridge::Impl::produce_setpoint(double now_s) {
  generator.set_following(following && phase == FlightPhase::Airborne && failsafe.following_allowed() &&
                          monitor.state().in_control_mode);
  emit_setpoint(generator.sample(now_s, odometry()), now_s);
}

void Bridge::Impl::tick(double now_s) {
  if (monitor.update(now_s)) on_link_change(now_s);
  poll_commands(now_s);
  if (now_s >= next_heartbeat_s) {
    ml::Heartbeat hb;
    hb.type = ml::mav_type::kOnboardController;
    hb.autopilot = ml::mav_autopilot::kInvalid;
    hb.system_status = ml::mav_state::kActive;
    send(hb);
    count("heartbeats_sent");
    next_heartbeat_s += config.heartbeat_period_s;
    if (next_heartbeat_s < now_s) next_heartbeat_s = now_s + config.heartbeat_period_s;
  }
  if (monitor.link_up() && config.request_streams && !streams_requested) {
    // Fire and forget (acks are not waited for): PX4 sends ODOMETRY; ArduPilot does not, so ask it
    // for the position + attitude pair instead. Landed state at 5 Hz for both.
    const CommandTarget target = fc_target();
    if (config.fc.autopilot == Autopilot::Px4) {
      send(message_interval_command(ml::Odometry::kMessageId, config.odometry_rate_hz, target));
    } else {
      send(message_interval_command(ml::LocalPositionNed::kMessageId, config.odometry_rate_hz, target));
      send(message_interval_command(ml::AttitudeQuaternion::kMessageId, config.odometry_rate_hz, target));
    }
    send(message_interval_command(ml::ExtendedSysState::kMessageId, 5.0, target));
    streams_requested = true;
  }
  update_phase(now_s);

  // A due trajectory is switched to before the conditions are judged, so its predecessor's end
  // does not count as a failsafe when it was replaced in time.
  generator.set_following(following && phase == FlightPhase::Airborne && failsafe.following_allowed() &&
                          monitor.state().in_control_mode);
  emit_setpoint(generator.advance(now_s, odometry()), now_s);
  for (const auto& t : failsafe.update(evaluate_conditions(now_s), now_s)) apply(t, now_s);
  if (land_pending && monitor.link_up() && !runner.busy() && phase != FlightPhase::Landing &&
      phase != FlightPhase::Ground) {
    land_pending = false;
    start_land(CommandRequest{0, static_cast<std::uint8_t>(CommandKind::Land), 0.0F}, true, now_s);
  }
  produce_setpoint(now_s);
  publish_status_if_changed(now_s);
}

BridgeStatus Bridge::Impl::make_status(double now_s) const {
  const FcState& s = monitor.state();
  BridgeStatus b;
  b.link_up = monitor.link_up();
  b.link_age_s = monitor.link_age_s(now_s);
  b.link_drops = monitor.drops();
  b.autopilot = config.fc.autopilot;
  b.autopilot_seen = monitor.heartbeats() > 0;
  b.armed = s.armed;
  b.mode = s.mode;
  b.offboard = s.in_control_mode;
  b.following = following;
  b.battery_voltage_v = s.battery_voltage_v;
  b.battery_remaining = s.battery_remaining;
  b.failsafe = failsafe.failsafe();
  b.failsafe_reason = failsafe.reason();
  b.phase = phase;
  b.rule = generator.rule();
  b.trajectory_id = generator.active() ? generator.active()->id() : 0;
  b.last_event = last_event;
  return b;
}

void Bridge::Impl::publish_status_if_changed(double now_s) {
  BridgeStatus s = make_status(now_s);
  if (published_status && s.same_state(*published_status)) return;
  published_status = s;
  if (out.status_changed) out.status_changed(s);
}

// ---------------------------------------------------------------------------------------------
// Public API: one lock around the implementation.

Bridge::Bridge(BridgeConfig config, BridgeOutputs outputs, double now_s)
    : impl_(std::make_unique<Impl>(std::move(config), std::move(outputs), now_s)) {}
Bridge::~Bridge() = default;

void Bridge::on_mavlink_bytes(const std::uint8_t* data, std::size_t size, bool datagram, double now_s) {
  std::lock_guard<PiMutex> lock(impl_->mutex);
  impl_->parser.push(data, size);
  if (datagram) impl_->parser.end_of_datagram();
  ml::Frame frame;
  while (impl_->parser.next(frame)) impl_->handle_frame(frame, now_s);
}

void Bridge::on_trajectory(const trajectory::Trajectory& trajectory, double now_s) {
  std::lock_guard<PiMutex> lock(impl_->mutex);
  impl_->on_trajectory(trajectory, now_s);
}

void Bridge::on_command(const CommandRequest& command, double now_s) {
  std::lock_guard<PiMutex> lock(impl_->mutex);
  impl_->on_command(command, now_s);
}

void Bridge::on_health(const std::string& instance, std::uint8_t state, double now_s) {
  std::lock_guard<PiMutex> lock(impl_->mutex);
  if (instance == impl_->config.planner.instance) {
    impl_->planner_seen = true;
    impl_->planner_last_s = now_s;
    impl_->planner_state = state;
  }
  if (instance == impl_->config.ground_link.instance) {
    impl_->ground_seen = true;
    impl_->ground_last_s = now_s;
  }
}

void Bridge::tick(double now_s) {
  std::lock_guard<PiMutex> lock(impl_->mutex);
  impl_->tick(now_s);
}

BridgeStatus Bridge::status(double now_s) const {
  std::lock_guard<PiMutex> lock(impl_->mutex);
  return impl_->make_status(now_s);
}

mavlink::ParserCounters Bridge::parser_counters() const {
  std::lock_guard<PiMutex> lock(impl_->mutex);
  return impl_->parser.counters();
}

}  // namespace kestrel::fc
