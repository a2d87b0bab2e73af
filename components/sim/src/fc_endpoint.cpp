// FcEndpoint, the inbound side: parsing, command dispatch with COMMAND_ACK, setpoints, TIMESYNC.
// The outbound telemetry is in fc_endpoint_telemetry.cpp.
#include "kestrel/sim/fc_endpoint.hpp"

#include <cmath>
#include <limits>

#include "kestrel/mavlink/autopilot_modes.hpp"
#include "kestrel/mavlink/enums.hpp"
#include "kestrel/mavlink/messages.hpp"
#include "kestrel/sim/fc_endpoint_frames.hpp"

namespace kestrel::sim {
namespace {

namespace mav = kestrel::mavlink;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::uint8_t to_mav_result(CommandResult result) {
  switch (result) {
    case CommandResult::kAccepted: return mav::mav_result::kAccepted;
    case CommandResult::kTemporarilyRejected: return mav::mav_result::kTemporarilyRejected;
    case CommandResult::kDenied: return mav::mav_result::kDenied;
    case CommandResult::kUnsupported: return mav::mav_result::kUnsupported;
    case CommandResult::kFailed: return mav::mav_result::kFailed;
  }
  return mav::mav_result::kFailed;
}

std::int64_t interval_us_of(double rate_hz) { return std::llround(1e6 / rate_hz); }

// A type_mask field: NaN when its ignore bit is set (PX4's trajectory_setpoint convention).
double masked(std::uint16_t mask, std::uint16_t ignore_bit, float value) {
  return (mask & ignore_bit) != 0 ? kNaN : static_cast<double>(value);
}

bool any_finite(const Eigen::Vector3d& v) {
  return std::isfinite(v.x()) || std::isfinite(v.y()) || std::isfinite(v.z());
}

}  // namespace

FcEndpoint::FcEndpoint(VehicleAutopilot& autopilot, const FcEndpointParams& params)
    : autopilot_(autopilot),
      params_(params),
      origin_m_(params.local_origin_at_spawn ? autopilot.spawn_position_m() : Eigen::Vector3d::Zero()),
      sender_(static_cast<std::uint8_t>(params.system_id), static_cast<std::uint8_t>(params.component_id)) {
  params_.validate();
  const auto add = [this](std::uint32_t id, double rate_hz) {
    const std::int64_t interval = interval_us_of(rate_hz);
    streams_.push_back(Stream{id, interval, interval, 0});
  };
  add(mav::Heartbeat::kMessageId, params.heartbeat_rate_hz);
  add(mav::SysStatus::kMessageId, params.sys_status_rate_hz);
  add(mav::ExtendedSysState::kMessageId, params.extended_sys_state_rate_hz);
  add(mav::AttitudeQuaternion::kMessageId, params.state_rate_hz);
  add(mav::LocalPositionNed::kMessageId, params.state_rate_hz);
  add(mav::Odometry::kMessageId, params.state_rate_hz);
}

FcEndpointCounters FcEndpoint::counters() const {
  FcEndpointCounters c = counters_;
  c.parser = parser_.counters();
  return c;
}

void FcEndpoint::out_frame(const mav::EncodedFrame& f, std::vector<mav::EncodedFrame>& out) {
  out.push_back(f);
  ++counters_.frames_out;
}

void FcEndpoint::handle_datagram(const std::uint8_t* data, std::size_t size, std::vector<mav::EncodedFrame>& replies) {
  parser_.push(data, size);
  parser_.end_of_datagram();
  drain(replies);
}

void FcEndpoint::handle_bytes(const std::uint8_t* data, std::size_t size, std::vector<mav::EncodedFrame>& replies) {
  parser_.push(data, size);
  drain(replies);
}

void FcEndpoint::drain(std::vector<mav::EncodedFrame>& replies) {
  mav::Frame frame;
  while (parser_.next(frame)) handle_frame(frame, replies);
}

void FcEndpoint::handle_frame(const mav::Frame& frame, std::vector<mav::EncodedFrame>& replies) {
  switch (frame.message_id) {
    case mav::Heartbeat::kMessageId:
      ++counters_.heartbeats_in;
      break;
    case mav::CommandLong::kMessageId:
      handle_command(frame, replies);
      break;
    case mav::SetMode::kMessageId:
      handle_set_mode(frame, replies);
      break;
    case mav::SetPositionTargetLocalNed::kMessageId:
      handle_setpoint(frame);
      break;
    case mav::Timesync::kMessageId:
      handle_timesync(frame, replies);
      break;
    default:
      ++counters_.frames_ignored;
      return;
  }
  ++counters_.frames_handled;
}

std::uint8_t FcEndpoint::count_result(std::uint8_t result) {
  if (result == mav::mav_result::kAccepted) {
    ++counters_.commands_accepted;
  } else if (result == mav::mav_result::kUnsupported) {
    ++counters_.commands_unsupported;
  } else {
    ++counters_.commands_refused;
  }
  return result;
}

void FcEndpoint::handle_command(const mav::Frame& frame, std::vector<mav::EncodedFrame>& replies) {
  const mav::CommandLong cmd = *mav::decode<mav::CommandLong>(frame);
  ++counters_.commands_in;
  mav::CommandAck ack;
  ack.command = cmd.command;
  ack.target_system = frame.system_id;
  ack.target_component = frame.component_id;
  const bool for_us = cmd.target_system == params_.system_id &&
                      (cmd.target_component == params_.component_id || cmd.target_component == 0);
  if (!for_us) {  // PX4 answers FAILED to a command addressed elsewhere
    ++counters_.commands_wrong_target;
    ack.result = mav::mav_result::kFailed;
    out_frame(sender_.encode(ack), replies);
    return;
  }
  std::uint8_t result = mav::mav_result::kUnsupported;
  switch (cmd.command) {
    case mav::mav_cmd::kComponentArmDisarm: {
      const bool force = std::isfinite(cmd.param2) && std::lround(cmd.param2) == std::lround(mav::kArmDisarmForceMagic);
      const long action = std::isfinite(cmd.param1) ? std::lround(cmd.param1) : -1;
      if (action == 1) {
        result = to_mav_result(autopilot_.arm(force));
      } else if (action == 0) {
        result = to_mav_result(autopilot_.disarm(force));
      } else {
        result = mav::mav_result::kDenied;  // neither arm nor disarm
      }
      break;
    }
    case mav::mav_cmd::kNavTakeoff: {
      // param7 is the altitude AMSL; NaN asks for the default takeoff altitude.
      const double altitude = std::isfinite(cmd.param7) ? cmd.param7 - params_.home_altitude_amsl_m : kNaN;
      result = std::isinf(cmd.param7) ? mav::mav_result::kDenied : to_mav_result(autopilot_.takeoff(altitude));
      break;
    }
    case mav::mav_cmd::kNavLand:
      result = to_mav_result(autopilot_.land());
      break;
    case mav::mav_cmd::kDoSetMode:
      result = do_set_mode(cmd.param1, cmd.param2, cmd.param3);
      break;
    case mav::mav_cmd::kSetMessageInterval:
      result = set_message_interval(cmd.param1, cmd.param2);
      break;
    default:
      result = mav::mav_result::kUnsupported;
      break;
  }
  ack.result = count_result(result);
  out_frame(sender_.encode(ack), replies);
}

void FcEndpoint::handle_set_mode(const mav::Frame& frame, std::vector<mav::EncodedFrame>& replies) {
  // The legacy message; PX4 turns it into MAV_CMD_DO_SET_MODE and acknowledges that command.
  const mav::SetMode m = *mav::decode<mav::SetMode>(frame);
  ++counters_.commands_in;
  if (m.target_system != params_.system_id) {
    ++counters_.commands_wrong_target;
    return;
  }
  const auto custom = m.custom_mode;
  mav::CommandAck ack;
  ack.command = mav::mav_cmd::kDoSetMode;
  ack.target_system = frame.system_id;
  ack.target_component = frame.component_id;
  ack.result = count_result(do_set_mode(m.base_mode, mav::px4_main_mode_of(custom), mav::px4_sub_mode_of(custom)));
  out_frame(sender_.encode(ack), replies);
}

std::uint8_t FcEndpoint::do_set_mode(float base_mode, float main_mode, float sub_mode) {
  if (!std::isfinite(base_mode) || !std::isfinite(main_mode) || !std::isfinite(sub_mode)) {
    return mav::mav_result::kDenied;
  }
  // Base-mode-only requests (no custom mode) name no PX4 mode we simulate.
  if ((std::lround(base_mode) & mav::mav_mode_flag::kCustomModeEnabled) == 0) return mav::mav_result::kUnsupported;
  const long main = std::lround(main_mode);
  const long sub = std::lround(sub_mode);
  FlightMode mode;
  if (main == mav::px4_main_mode::kPosctl && sub == 0) {
    mode = FlightMode::kPosctl;
  } else if (main == mav::px4_main_mode::kOffboard) {
    mode = FlightMode::kOffboard;
  } else if (main == mav::px4_main_mode::kAuto && sub == mav::px4_auto_sub_mode::kTakeoff) {
    mode = FlightMode::kAutoTakeoff;
  } else if (main == mav::px4_main_mode::kAuto && sub == mav::px4_auto_sub_mode::kLoiter) {
    mode = FlightMode::kAutoLoiter;
  } else if (main == mav::px4_main_mode::kAuto && sub == mav::px4_auto_sub_mode::kLand) {
    mode = FlightMode::kAutoLand;
  } else {
    return mav::mav_result::kUnsupported;  // MANUAL, ALTCTL, ACRO, STABILIZED, MISSION, RTL, ...
  }
  return to_mav_result(autopilot_.set_mode(mode));
}

std::uint8_t FcEndpoint::set_message_interval(float message_id, float interval_us) {
  if (!std::isfinite(message_id) || !std::isfinite(interval_us)) return mav::mav_result::kDenied;
  const long id = std::lround(message_id);
  for (Stream& s : streams_) {
    if (static_cast<long>(s.message_id) != id) continue;
    const long interval = std::lround(interval_us);
    if (interval == -1) {
      s.interval_us = 0;  // disabled
    } else if (interval == 0) {
      s.interval_us = s.default_interval_us;
    } else if (interval > 0) {
      s.interval_us = interval;
    } else {
      return mav::mav_result::kDenied;
    }
    if (s.interval_us > 0) s.next_us = autopilot_.time_us() + static_cast<std::uint64_t>(s.interval_us);
    return mav::mav_result::kAccepted;
  }
  return mav::mav_result::kFailed;  // no such stream (PX4's answer too)
}

void FcEndpoint::handle_setpoint(const mav::Frame& frame) {
  namespace tm = mav::position_target_typemask;
  const mav::SetPositionTargetLocalNed sp = *mav::decode<mav::SetPositionTargetLocalNed>(frame);
  ++counters_.setpoints_in;
  const bool for_us = (sp.target_system == params_.system_id || sp.target_system == 0) &&
                      (sp.target_component == params_.component_id || sp.target_component == 0);
  if (!for_us) {
    ++counters_.setpoints_wrong_target;
    return;
  }
  if (sp.coordinate_frame != mav::mav_frame::kLocalNed) {
    ++counters_.setpoints_unsupported_frame;
    return;
  }
  const std::uint16_t mask = sp.type_mask;
  const Eigen::Vector3d position_ned(masked(mask, tm::kXIgnore, sp.x), masked(mask, tm::kYIgnore, sp.y),
                                     masked(mask, tm::kZIgnore, sp.z));
  const Eigen::Vector3d velocity_ned(masked(mask, tm::kVxIgnore, sp.vx), masked(mask, tm::kVyIgnore, sp.vy),
                                     masked(mask, tm::kVzIgnore, sp.vz));
  const Eigen::Vector3d acceleration_ned(masked(mask, tm::kAxIgnore, sp.afx), masked(mask, tm::kAyIgnore, sp.afy),
                                         masked(mask, tm::kAzIgnore, sp.afz));
  const bool has_acceleration = any_finite(acceleration_ned);
  // PX4 refuses forces and setpoints with nothing to track.
  if ((has_acceleration && (mask & tm::kForceSet) != 0) ||
      !(any_finite(position_ned) || any_finite(velocity_ned) || has_acceleration)) {
    ++counters_.setpoints_rejected;
    return;
  }
  TrajectorySetpoint t;
  t.position_m = frames::enu_from_ned(position_ned) + origin_m_;
  t.velocity_mps = frames::enu_from_ned(velocity_ned);
  t.acceleration_mps2 = frames::enu_from_ned(acceleration_ned);
  const double yaw_ned = masked(mask, tm::kYawIgnore, sp.yaw);
  const double yaw_rate_ned = masked(mask, tm::kYawRateIgnore, sp.yaw_rate);
  t.yaw_rad = std::isfinite(yaw_ned) ? frames::yaw_enu_from_ned(yaw_ned) : yaw_ned;
  t.yaw_rate_radps = frames::yaw_rate_enu_from_ned(yaw_rate_ned);
  if (autopilot_.submit_offboard_setpoint(t)) {
    ++counters_.setpoints_accepted;
  } else {
    ++counters_.setpoints_rejected;
  }
}

void FcEndpoint::handle_timesync(const mav::Frame& frame, std::vector<mav::EncodedFrame>& replies) {
  const mav::Timesync request = *mav::decode<mav::Timesync>(frame);
  if (request.tc1 != 0) return;  // a reply to someone's request, not a request
  ++counters_.timesync_requests;
  mav::Timesync reply;
  reply.tc1 = static_cast<std::int64_t>(autopilot_.time_us()) * 1000;  // our clock, ns since boot
  reply.ts1 = request.ts1;
  reply.target_system = frame.system_id;
  reply.target_component = frame.component_id;
  out_frame(sender_.encode(reply), replies);
}

}  // namespace kestrel::sim
