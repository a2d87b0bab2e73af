#include "kestrel/sim/vehicle_params.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "vehicle_param_ranges.hpp"

namespace kestrel::sim {
namespace {

namespace r = param_ranges;
constexpr double kPi = 3.14159265358979323846;

double get(const kestrel::Config& c, const r::Range& range) { return c.get_double(range.key, range.min, range.max); }
int get_integer(const kestrel::Config& c, const r::Range& range) {
  return c.get_int(range.key, static_cast<int>(range.min), static_cast<int>(range.max));
}

// Cross-field checks come from validate(); they name the section.
template <class P>
void validate_section(const kestrel::Config& section, const char* name, const P& params) {
  try {
    params.validate();
  } catch (const std::invalid_argument& e) {
    section.fail(name, e.what());
  }
}

}  // namespace

void AutopilotParams::validate() const {
  constexpr const char* kOwner = "autopilot params";
  r::check(kOwner, r::kTakeoffAltitude, takeoff_altitude_m);
  r::check(kOwner, r::kTakeoffMinAltitude, takeoff_min_altitude_m);
  r::check(kOwner, r::kTakeoffSpeed, takeoff_speed_mps);
  r::check(kOwner, r::kTakeoffAcceptance, takeoff_acceptance_m);
  r::check(kOwner, r::kLandSpeed, land_speed_mps);
  r::check(kOwner, r::kLandDetectTime, land_detect_time_s);
  r::check(kOwner, r::kDisarmAfterLand, disarm_after_land_s);
  r::check(kOwner, r::kDisarmPreflight, disarm_preflight_s);
  r::check(kOwner, r::kOffboardLossTimeout, offboard_loss_timeout_s);
  r::check(kOwner, r::kOffboardMinSetpoints, offboard_min_setpoints);
  if (takeoff_min_altitude_m > takeoff_altitude_m) {
    throw std::invalid_argument("autopilot params: takeoff_min_altitude_m must not exceed takeoff_altitude_m");
  }
}

void FcEndpointParams::validate() const {
  constexpr const char* kOwner = "mavlink params";
  r::check(kOwner, r::kSystemId, system_id);
  r::check(kOwner, r::kComponentId, component_id);
  r::check(kOwner, r::kStateRate, state_rate_hz);
  r::check(kOwner, r::kHeartbeatRate, heartbeat_rate_hz);
  r::check(kOwner, r::kSysStatusRate, sys_status_rate_hz);
  r::check(kOwner, r::kExtendedSysStateRate, extended_sys_state_rate_hz);
  r::check(kOwner, r::kHomeAltitudeAmsl, home_altitude_amsl_m);
}

void VehicleParams::validate() const {
  quadrotor.validate();
  controller.validate();
  autopilot.validate();
  battery.validate();
  endpoint.validate();
  if (std::abs(controller.hover_thrust - quadrotor.hover_thrust()) > 1e-9) {
    throw std::invalid_argument("vehicle params: controller.hover_thrust must equal 1 / quadrotor.thrust_to_weight");
  }
}

VehicleParams load_vehicle_params(const kestrel::Config& section) {
  VehicleParams p;

  const kestrel::Config q = section.child("quadrotor");
  p.quadrotor.mass_kg = get(q, r::kMass);
  p.quadrotor.thrust_to_weight = get(q, r::kThrustToWeight);
  p.quadrotor.thrust_time_constant_s = get(q, r::kThrustTau);
  p.quadrotor.attitude_time_constant_s = get(q, r::kAttitudeTau);
  p.quadrotor.yaw_time_constant_s = get(q, r::kYawTau);
  p.quadrotor.max_yaw_rate_dps = get(q, r::kMaxYawRate);
  p.quadrotor.drag_linear_n_per_mps = get(q, r::kDragLinear);
  p.quadrotor.drag_quadratic_n_per_mps2 = get(q, r::kDragQuadratic);
  validate_section(section, "quadrotor", p.quadrotor);

  const kestrel::Config c = section.child("controller");
  p.controller.position_p_xy = get(c, r::kPositionPXy);
  p.controller.position_p_z = get(c, r::kPositionPZ);
  p.controller.velocity_p_xy = get(c, r::kVelocityPXy);
  p.controller.velocity_i_xy = get(c, r::kVelocityIXy);
  p.controller.velocity_d_xy = get(c, r::kVelocityDXy);
  p.controller.velocity_p_z = get(c, r::kVelocityPZ);
  p.controller.velocity_i_z = get(c, r::kVelocityIZ);
  p.controller.velocity_d_z = get(c, r::kVelocityDZ);
  p.controller.max_speed_xy_mps = get(c, r::kMaxSpeedXy);
  p.controller.max_speed_up_mps = get(c, r::kMaxSpeedUp);
  p.controller.max_speed_down_mps = get(c, r::kMaxSpeedDown);
  p.controller.max_accel_xy_mps2 = get(c, r::kMaxAccelXy);
  p.controller.max_accel_up_mps2 = get(c, r::kMaxAccelUp);
  p.controller.max_accel_down_mps2 = get(c, r::kMaxAccelDown);
  p.controller.max_tilt_rad = get(c, r::kMaxTiltDeg) * kPi / 180.0;
  p.controller.thrust_min = get(c, r::kThrustMin);
  p.controller.thrust_max = get(c, r::kThrustMax);
  p.controller.thrust_xy_margin = get(c, r::kThrustXyMargin);
  p.controller.hover_thrust = p.quadrotor.hover_thrust();
  validate_section(section, "controller", p.controller);

  const kestrel::Config a = section.child("autopilot");
  p.autopilot.takeoff_altitude_m = get(a, r::kTakeoffAltitude);
  p.autopilot.takeoff_min_altitude_m = get(a, r::kTakeoffMinAltitude);
  p.autopilot.takeoff_speed_mps = get(a, r::kTakeoffSpeed);
  p.autopilot.takeoff_acceptance_m = get(a, r::kTakeoffAcceptance);
  p.autopilot.land_speed_mps = get(a, r::kLandSpeed);
  p.autopilot.land_detect_time_s = get(a, r::kLandDetectTime);
  p.autopilot.disarm_after_land_s = get(a, r::kDisarmAfterLand);
  p.autopilot.disarm_preflight_s = get(a, r::kDisarmPreflight);
  p.autopilot.offboard_loss_timeout_s = get(a, r::kOffboardLossTimeout);
  p.autopilot.offboard_min_setpoints = get_integer(a, r::kOffboardMinSetpoints);
  validate_section(section, "autopilot", p.autopilot);

  const kestrel::Config b = section.child("battery");
  p.battery.cells = get_integer(b, r::kCells);
  p.battery.capacity_mah = get(b, r::kCapacity);
  p.battery.cell_full_v = get(b, r::kCellFull);
  p.battery.cell_empty_v = get(b, r::kCellEmpty);
  p.battery.internal_resistance_ohm = get(b, r::kInternalResistance);
  p.battery.hover_current_a = get(b, r::kHoverCurrent);
  p.battery.idle_current_a = get(b, r::kIdleCurrent);
  p.battery.initial_remaining = get(b, r::kInitialRemaining);
  p.battery.low_remaining = get(b, r::kLowRemaining);
  p.battery.critical_remaining = get(b, r::kCriticalRemaining);
  validate_section(section, "battery", p.battery);

  const kestrel::Config m = section.child("mavlink");
  p.endpoint.system_id = get_integer(m, r::kSystemId);
  p.endpoint.component_id = get_integer(m, r::kComponentId);
  p.endpoint.state_rate_hz = get(m, r::kStateRate);
  p.endpoint.heartbeat_rate_hz = get(m, r::kHeartbeatRate);
  p.endpoint.sys_status_rate_hz = get(m, r::kSysStatusRate);
  p.endpoint.extended_sys_state_rate_hz = get(m, r::kExtendedSysStateRate);
  p.endpoint.local_origin_at_spawn = m.get<bool>("local_origin_at_spawn");
  p.endpoint.home_altitude_amsl_m = get(m, r::kHomeAltitudeAmsl);
  validate_section(section, "mavlink", p.endpoint);
  return p;
}

}  // namespace kestrel::sim
