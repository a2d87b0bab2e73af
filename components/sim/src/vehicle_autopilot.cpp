#include "kestrel/sim/vehicle_autopilot.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <utility>

#include "kestrel/sim/vehicle_loop.hpp"

namespace kestrel::sim {
namespace {

using Severity = AutopilotEvent::Severity;

const VehicleParams& validated(const VehicleParams& params) {
  params.validate();
  return params;
}

std::uint64_t to_us(double s) { return static_cast<std::uint64_t>(std::llround(s * 1e6)); }

}  // namespace

const char* to_string(FlightMode mode) {
  switch (mode) {
    case FlightMode::kPosctl: return "POSCTL";
    case FlightMode::kAutoTakeoff: return "AUTO.TAKEOFF";
    case FlightMode::kAutoLoiter: return "AUTO.LOITER";
    case FlightMode::kAutoLand: return "AUTO.LAND";
    case FlightMode::kOffboard: return "OFFBOARD";
  }
  return "?";
}

VehicleAutopilot::VehicleAutopilot(const VehicleParams& params, const Eigen::Vector3d& spawn_position_m,
                                   double spawn_yaw_rad)
    : params_(validated(params)),
      quadrotor_(params.quadrotor, spawn_position_m, spawn_yaw_rad),
      controller_(params.controller),
      battery_(params.battery),
      spawn_m_(spawn_position_m),
      home_m_(spawn_position_m),
      target_m_(spawn_position_m),
      target_yaw_rad_(quadrotor_.state().yaw_rad) {
  active_setpoint_.position_m = target_m_;
  active_setpoint_.velocity_mps.setZero();
  active_setpoint_.yaw_rad = target_yaw_rad_;
}

void VehicleAutopilot::event(Severity severity, std::string text) {
  if (text.size() > 50) text.resize(50);
  events_.push_back({severity, std::move(text)});
}

std::vector<AutopilotEvent> VehicleAutopilot::take_events() {
  std::vector<AutopilotEvent> out;
  out.swap(events_);
  return out;
}

LandedState VehicleAutopilot::landed_state() const {
  if (landed_) return LandedState::kOnGround;
  if (mode_ == FlightMode::kAutoTakeoff) return LandedState::kTakeoff;
  if (mode_ == FlightMode::kAutoLand) return LandedState::kLanding;
  return LandedState::kInAir;
}

bool VehicleAutopilot::stream_fresh() const {
  return !setpoint_times_us_.empty() &&
         time_us_ - setpoint_times_us_.back() <= to_us(params_.autopilot.offboard_loss_timeout_s);
}

bool VehicleAutopilot::offboard_available() const {
  const std::size_t needed = static_cast<std::size_t>(params_.autopilot.offboard_min_setpoints);
  if (setpoint_times_us_.size() < needed || !stream_fresh()) return false;
  const std::uint64_t max_gap = to_us(params_.autopilot.offboard_loss_timeout_s);
  for (std::size_t i = 1; i < setpoint_times_us_.size(); ++i) {
    if (setpoint_times_us_[i] - setpoint_times_us_[i - 1] > max_gap) return false;
  }
  return true;
}

bool VehicleAutopilot::submit_offboard_setpoint(const TrajectorySetpoint& setpoint) {
  if (!setpoint_is_valid(setpoint)) {
    ++counters_.setpoints_invalid;
    return false;
  }
  offboard_setpoint_ = setpoint;
  setpoint_times_us_.push_back(time_us_);
  while (setpoint_times_us_.size() > static_cast<std::size_t>(params_.autopilot.offboard_min_setpoints)) {
    setpoint_times_us_.pop_front();
  }
  ++counters_.setpoints_accepted;
  return true;
}

void VehicleAutopilot::enter_hold(FlightMode mode) {
  mode_ = mode;
  target_m_ = quadrotor_.state().position_m;
  target_yaw_rad_ = quadrotor_.state().yaw_rad;
}

CommandResult VehicleAutopilot::arm(bool force) {
  if (armed_) return CommandResult::kAccepted;
  if (!force) {
    if (!landed_) {
      event(Severity::kCritical, "Arming denied: not landed");
      return CommandResult::kTemporarilyRejected;
    }
    if (battery_.remaining() < params_.battery.low_remaining) {
      event(Severity::kCritical, "Arming denied: battery low");
      return CommandResult::kTemporarilyRejected;
    }
    if (mode_ == FlightMode::kOffboard && !offboard_available()) {
      event(Severity::kCritical, "Arming denied: no offboard setpoint stream");
      return CommandResult::kTemporarilyRejected;
    }
  }
  armed_ = true;
  flown_since_arming_ = !landed_;
  armed_at_us_ = time_us_;
  landed_at_us_ = time_us_;
  home_m_ = quadrotor_.state().position_m;
  controller_.reset();
  if (mode_ == FlightMode::kAutoLoiter || mode_ == FlightMode::kPosctl) enter_hold(mode_);
  event(Severity::kInfo, force ? "Armed (forced)" : "Armed");
  return CommandResult::kAccepted;
}

void VehicleAutopilot::disarm_now(const char* reason) {
  armed_ = false;
  if (mode_ == FlightMode::kAutoTakeoff || mode_ == FlightMode::kAutoLand) enter_hold(FlightMode::kAutoLoiter);
  controller_.reset();
  event(Severity::kInfo, std::string("Disarmed: ") + reason);
}

CommandResult VehicleAutopilot::disarm(bool force) {
  if (!armed_) return CommandResult::kAccepted;
  if (!force && !landed_) {
    event(Severity::kCritical, "Disarming denied: not landed");
    return CommandResult::kTemporarilyRejected;
  }
  disarm_now(force ? "forced" : "by command");
  return CommandResult::kAccepted;
}

CommandResult VehicleAutopilot::takeoff(double altitude_above_home_m) {
  const AutopilotParams& p = params_.autopilot;
  if (std::isinf(altitude_above_home_m)) return CommandResult::kDenied;
  double altitude = std::isfinite(altitude_above_home_m) ? altitude_above_home_m : p.takeoff_altitude_m;
  if (altitude < p.takeoff_min_altitude_m) {
    altitude = p.takeoff_min_altitude_m;
    event(Severity::kWarning, "Takeoff: using minimum takeoff altitude");
  }
  const Eigen::Vector3d position = quadrotor_.state().position_m;
  const double base_z = armed_ ? home_m_.z() : position.z();
  const Eigen::Vector3d target(position.x(), position.y(), base_z + altitude);
  if (!landed_ && position.z() >= target.z()) {  // already above it: hold here, as PX4 does
    enter_hold(FlightMode::kAutoLoiter);
    event(Severity::kInfo, "Takeoff: already above takeoff altitude");
    return CommandResult::kAccepted;
  }
  mode_ = FlightMode::kAutoTakeoff;
  target_m_ = target;
  target_yaw_rad_ = quadrotor_.state().yaw_rad;
  char text[48];
  std::snprintf(text, sizeof text, "Takeoff to %.1f m", altitude);
  event(Severity::kInfo, text);
  return CommandResult::kAccepted;
}

CommandResult VehicleAutopilot::land() {
  if (mode_ == FlightMode::kAutoLand) return CommandResult::kAccepted;
  mode_ = FlightMode::kAutoLand;
  target_m_ = quadrotor_.state().position_m;
  target_yaw_rad_ = quadrotor_.state().yaw_rad;
  event(Severity::kInfo, "Landing");
  return CommandResult::kAccepted;
}

CommandResult VehicleAutopilot::set_mode(FlightMode mode) {
  if (mode == mode_) return CommandResult::kAccepted;
  switch (mode) {
    case FlightMode::kAutoTakeoff: return takeoff(std::nan(""));
    case FlightMode::kAutoLand: return land();
    case FlightMode::kAutoLoiter:
    case FlightMode::kPosctl:
      enter_hold(mode);
      return CommandResult::kAccepted;
    case FlightMode::kOffboard:
      if (armed_ && !offboard_available()) {
        event(Severity::kCritical, "Switching to Offboard is currently not available");
        return CommandResult::kTemporarilyRejected;
      }
      mode_ = FlightMode::kOffboard;
      return CommandResult::kAccepted;
  }
  return CommandResult::kUnsupported;
}

TrajectorySetpoint VehicleAutopilot::mode_setpoint() const {
  TrajectorySetpoint sp;
  switch (mode_) {
    case FlightMode::kOffboard: return offboard_setpoint_;
    case FlightMode::kAutoLand:
      sp.position_m = Eigen::Vector3d(target_m_.x(), target_m_.y(), kAbsent);
      sp.velocity_mps = Eigen::Vector3d(0.0, 0.0, -params_.autopilot.land_speed_mps);
      break;
    case FlightMode::kAutoTakeoff:
    case FlightMode::kAutoLoiter:
    case FlightMode::kPosctl:
      sp.position_m = target_m_;
      sp.velocity_mps.setZero();
      break;
  }
  sp.yaw_rad = target_yaw_rad_;
  return sp;
}

bool VehicleAutopilot::wants_takeoff(const TrajectorySetpoint& sp) const {
  // PX4 (mc_pos_control, offboard): a setpoint above the vehicle, or a climb rate or upward
  // acceleration, asks to take off; anything else leaves a landed vehicle at idle.
  if (mode_ == FlightMode::kAutoTakeoff) return true;
  if (mode_ != FlightMode::kOffboard) return false;
  const double z = quadrotor_.state().position_m.z();
  if (std::isfinite(sp.position_m.z())) return sp.position_m.z() > z;
  if (std::isfinite(sp.velocity_mps.z())) return sp.velocity_mps.z() > 0.0;
  return std::isfinite(sp.acceleration_mps2.z()) && sp.acceleration_mps2.z() > 0.0;
}

void VehicleAutopilot::update_landed(double dt_s) {
  if (!quadrotor_.state().on_ground) {
    ground_contact_s_ = 0.0;
    if (landed_) {
      landed_ = false;
      if (armed_) flown_since_arming_ = true;
    }
    return;
  }
  ground_contact_s_ += dt_s;
  if (!landed_ && ground_contact_s_ >= params_.autopilot.land_detect_time_s) {
    landed_ = true;
    landed_at_us_ = time_us_;
    event(Severity::kInfo, "Landing detected");
  }
}

void VehicleAutopilot::step(double dt_s) {
  if (!(dt_s > 0.0 && dt_s <= kMaxStep_s)) {
    throw std::invalid_argument("vehicle autopilot: step dt must be in (0, 0.005] s, got " + std::to_string(dt_s));
  }
  time_us_ += to_us(dt_s);
  const AutopilotParams& p = params_.autopilot;

  // PX4's offboard-loss failsafe; the fallback becomes the mode, so a stream that comes back
  // does not resume OFFBOARD by itself.
  if (armed_ && mode_ == FlightMode::kOffboard && !stream_fresh()) {
    ++counters_.offboard_losses;
    enter_hold(FlightMode::kAutoLoiter);
    event(Severity::kCritical, "Failsafe: offboard signal lost, holding");
  }

  const QuadrotorState& s = quadrotor_.state();
  QuadrotorCommand command;
  command.yaw_rad = s.yaw_rad;
  active_setpoint_ = mode_setpoint();
  if (!armed_ || (landed_ && !wants_takeoff(active_setpoint_))) {
    controller_.reset();  // motors off (disarmed) or at idle on the ground
  } else {
    // On the ground the vehicle cannot follow: integrating that error would make it jump at
    // lift-off (PX4 resets its integrators while landed for the same reason).
    if (s.on_ground) controller_.reset();
    const PositionControllerParams& c = params_.controller;
    controller_.set_speed_limits(c.max_speed_xy_mps,
                                 mode_ == FlightMode::kAutoTakeoff ? p.takeoff_speed_mps : c.max_speed_up_mps,
                                 c.max_speed_down_mps);
    ControllerOutput output;
    // Every setpoint reaching here was validated, so update() cannot refuse it.
    controller_.update(controller_input(s), active_setpoint_, dt_s, output);
    command = quadrotor_command(output);
  }
  quadrotor_.set_command(command);
  quadrotor_.step(dt_s);
  battery_.step(dt_s, armed_, quadrotor_.state().thrust / params_.quadrotor.hover_thrust());
  if (!battery_low_warned_ && battery_.remaining() < params_.battery.low_remaining) {
    battery_low_warned_ = true;
    event(Severity::kWarning, "Low battery");
  }
  if (!battery_critical_warned_ && battery_.remaining() < params_.battery.critical_remaining) {
    battery_critical_warned_ = true;
    event(Severity::kCritical, "Critical battery, land now");
  }
  update_landed(dt_s);

  if (mode_ == FlightMode::kAutoTakeoff && armed_ && !landed_ &&
      std::abs(quadrotor_.state().position_m.z() - target_m_.z()) <= p.takeoff_acceptance_m) {
    mode_ = FlightMode::kAutoLoiter;  // hold at the takeoff point, as PX4's navigator does
    event(Severity::kInfo, "Takeoff complete, holding");
  }
  if (armed_ && landed_) {
    if (flown_since_arming_ && time_us_ - landed_at_us_ >= to_us(p.disarm_after_land_s)) {
      ++counters_.auto_disarms;
      disarm_now("landed");
    } else if (!flown_since_arming_ && time_us_ - armed_at_us_ >= to_us(p.disarm_preflight_s)) {
      ++counters_.auto_disarms;
      disarm_now("no takeoff");
    }
  }
}

}  // namespace kestrel::sim
