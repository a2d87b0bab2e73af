#include "kestrel/sim/vehicle_params.hpp"

#include <cmath>
#include <functional>
#include <stdexcept>
#include <string>
#include <utility>

#include "vehicle_param_ranges.hpp"

namespace kestrel::sim {
namespace {

namespace r = param_ranges;
constexpr double kPi = 3.14159265358979323846;

// Declares the keys of one sub-section of `vehicle`; each range of param_ranges carries its key.
struct Section {
  ParameterDeclarations& d;
  std::string prefix;  // "vehicle.quadrotor." (or "quadrotor." in a view of the vehicle section)

  std::string key(const char* name) const { return prefix + name; }
  void number(const r::Range& range, double* field, const char* unit, const char* meaning) const {
    d.number(key(range.key), field, {range.min, range.max}, unit, meaning);
  }
  void integer(const r::Range& range, int* field, const char* meaning) const {
    d.integer(key(range.key), field, {range.min, range.max}, "", meaning);
  }
  // A cross-field check, named after the section (its key without the final dot).
  void rule(std::function<bool()> holds, std::string text) const {
    d.rule(prefix.substr(0, prefix.size() - 1), std::move(holds), std::move(text));
  }
};

Section open_section(ParameterDeclarations& d, const std::string& at, const char* name, const char* comment) {
  const std::string path = at.empty() ? std::string(name) : at + "." + name;
  if (!at.empty()) d.section(path, comment);
  return Section{d, path + "."};
}

void declare_quadrotor(ParameterDeclarations& d, QuadrotorParams& q, const std::string& at) {
  const Section s = open_section(d, at, "quadrotor", "the airframe (quadrotor.hpp)");
  s.number(r::kMass, &q.mass_kg, "kg", "take-off mass");
  s.number(r::kThrustToWeight, &q.thrust_to_weight, "", "max collective thrust / weight");
  s.number(r::kThrustTau, &q.thrust_time_constant_s, "s", "motor + propeller first-order lag");
  s.number(r::kAttitudeTau, &q.attitude_time_constant_s, "s", "roll/pitch (thrust direction) lag");
  s.number(r::kYawTau, &q.yaw_time_constant_s, "s", "yaw lag");
  s.number(r::kMaxYawRate, &q.max_yaw_rate_dps, "deg/s", "yaw rate limit (PX4 MC_YAWRATE_MAX)");
  s.number(r::kDragLinear, &q.drag_linear_n_per_mps, "N/(m/s)", "rotor drag k1");
  s.number(r::kDragQuadratic, &q.drag_quadratic_n_per_mps2, "N/(m/s)^2", "airframe drag k2");
}

void declare_controller(ParameterDeclarations& d, PositionControllerParams& c, const std::string& at) {
  const Section s = open_section(d, at, "controller", "PX4 mc_pos_control defaults (position_controller.hpp)");
  s.number(r::kPositionPXy, &c.position_p_xy, "1/s", "velocity per metre of position error (MPC_XY_P)");
  s.number(r::kPositionPZ, &c.position_p_z, "1/s", "the same vertically (MPC_Z_P)");
  s.number(r::kVelocityPXy, &c.velocity_p_xy, "1/s", "acceleration per m/s of velocity error (MPC_XY_VEL_P_ACC)");
  s.number(r::kVelocityIXy, &c.velocity_i_xy, "1/s^2", "integral gain (MPC_XY_VEL_I_ACC)");
  s.number(r::kVelocityDXy, &c.velocity_d_xy, "", "derivative gain, per m/s^2 of acceleration (MPC_XY_VEL_D_ACC)");
  s.number(r::kVelocityPZ, &c.velocity_p_z, "1/s", "vertical proportional gain (MPC_Z_VEL_P_ACC)");
  s.number(r::kVelocityIZ, &c.velocity_i_z, "1/s^2", "vertical integral gain (MPC_Z_VEL_I_ACC)");
  s.number(r::kVelocityDZ, &c.velocity_d_z, "", "vertical derivative gain (MPC_Z_VEL_D_ACC)");
  s.number(r::kMaxSpeedXy, &c.max_speed_xy_mps, "m/s", "horizontal speed limit (MPC_XY_VEL_MAX)");
  s.number(r::kMaxSpeedUp, &c.max_speed_up_mps, "m/s", "climb speed limit (MPC_Z_VEL_MAX_UP)");
  s.number(r::kMaxSpeedDown, &c.max_speed_down_mps, "m/s", "descent speed limit (MPC_Z_VEL_MAX_DN)");
  s.number(r::kMaxAccelXy, &c.max_accel_xy_mps2, "m/s^2", "horizontal acceleration limit (MPC_ACC_HOR_MAX)");
  s.number(r::kMaxAccelUp, &c.max_accel_up_mps2, "m/s^2", "upward acceleration limit (MPC_ACC_UP_MAX)");
  s.number(r::kMaxAccelDown, &c.max_accel_down_mps2, "m/s^2", "downward acceleration limit (MPC_ACC_DOWN_MAX)");
  d.scaled_number(s.key(r::kMaxTiltDeg.key), &c.max_tilt_rad, kPi / 180.0, {r::kMaxTiltDeg.min, r::kMaxTiltDeg.max},
                  "deg", "tilt limit (MPC_TILTMAX_AIR)");
  s.number(r::kThrustMin, &c.thrust_min, "", "normalised minimum thrust, below the hover thrust (MPC_THR_MIN)");
  s.number(r::kThrustMax, &c.thrust_max, "", "normalised maximum thrust, above the hover thrust (MPC_THR_MAX)");
  s.number(r::kThrustXyMargin, &c.thrust_xy_margin, "",
           "normalised horizontal thrust kept when the vertical saturates (MPC_THR_XY_MARG)");
  s.rule([&c] { return c.hover_thrust > c.thrust_min && c.hover_thrust < c.thrust_max; },
         "hover_thrust (1 / quadrotor.thrust_to_weight) must lie strictly between thrust_min and thrust_max, to "
         "leave room to climb");
  s.rule([&c] { return c.thrust_xy_margin < c.thrust_max; }, "thrust_xy_margin must be below thrust_max");
}

void declare_autopilot(ParameterDeclarations& d, AutopilotParams& a, const std::string& at) {
  const Section s = open_section(d, at, "autopilot", "what PX4's commander, navigator and land detector decide");
  s.number(r::kTakeoffAltitude, &a.takeoff_altitude_m, "m",
           "NAV_TAKEOFF without altitude, above home (MIS_TAKEOFF_ALT)");
  s.number(r::kTakeoffMinAltitude, &a.takeoff_min_altitude_m, "m", "lower takeoff targets are raised to this");
  s.number(r::kTakeoffSpeed, &a.takeoff_speed_mps, "m/s", "climb speed in AUTO.TAKEOFF (MPC_TKO_SPEED)");
  s.number(r::kTakeoffAcceptance, &a.takeoff_acceptance_m, "m", "takeoff done this close to the target");
  s.number(r::kLandSpeed, &a.land_speed_mps, "m/s", "descent speed in AUTO.LAND (MPC_LAND_SPEED)");
  s.number(r::kLandDetectTime, &a.land_detect_time_s, "s", "on the ground this long = landed");
  s.number(r::kDisarmAfterLand, &a.disarm_after_land_s, "s", "auto-disarm after landing (COM_DISARM_LAND)");
  s.number(r::kDisarmPreflight, &a.disarm_preflight_s, "s",
           "auto-disarm if armed and never airborne (COM_DISARM_PRFLT)");
  s.number(r::kOffboardLossTimeout, &a.offboard_loss_timeout_s, "s",
           "setpoint gap that loses OFFBOARD: the stream must beat 2 Hz");
  s.integer(r::kOffboardMinSetpoints, &a.offboard_min_setpoints,
            "setpoints, each within the timeout of the last, before OFFBOARD");
  s.rule([&a] { return a.takeoff_min_altitude_m <= a.takeoff_altitude_m; },
         "takeoff_min_altitude_m must not exceed takeoff_altitude_m");
}

void declare_battery(ParameterDeclarations& d, BatteryParams& b, const std::string& at) {
  const Section s = open_section(d, at, "battery", "the flight battery behind SYS_STATUS (vehicle_battery.hpp)");
  s.integer(r::kCells, &b.cells, "series cells");
  s.number(r::kCapacity, &b.capacity_mah, "mAh", "capacity");
  s.number(r::kCellFull, &b.cell_full_v, "V", "per cell when full");
  s.number(r::kCellEmpty, &b.cell_empty_v, "V", "per cell when empty");
  s.number(r::kInternalResistance, &b.internal_resistance_ohm, "ohm", "internal resistance of the whole pack");
  s.number(r::kHoverCurrent, &b.hover_current_a, "A", "motor current at hover thrust");
  s.number(r::kIdleCurrent, &b.idle_current_a, "A", "avionics and companion computer");
  s.number(r::kInitialRemaining, &b.initial_remaining, "", "charge at boot, a fraction of the capacity");
  s.number(r::kLowRemaining, &b.low_remaining, "", "below this fraction arming is refused (BAT_LOW_THR)");
  s.number(r::kCriticalRemaining, &b.critical_remaining, "",
           "below this fraction: a warning, battery unhealthy (BAT_CRIT_THR)");
  s.rule([&b] { return b.cell_empty_v < b.cell_full_v; }, "cell_empty_v must be below cell_full_v");
  s.rule([&b] { return b.critical_remaining < b.low_remaining; }, "critical_remaining must be below low_remaining");
}

void declare_mavlink(ParameterDeclarations& d, FcEndpointParams& m, const std::string& at) {
  const Section s = open_section(d, at, "mavlink", "the MAVLink side (fc_endpoint.hpp)");
  s.integer(r::kSystemId, &m.system_id, "our MAVLink system id (MAV_SYS_ID)");
  s.integer(r::kComponentId, &m.component_id, "our component id (autopilot 1)");
  s.number(r::kStateRate, &m.state_rate_hz, "Hz", "ODOMETRY, LOCAL_POSITION_NED, ATTITUDE_QUATERNION");
  s.number(r::kHeartbeatRate, &m.heartbeat_rate_hz, "Hz", "HEARTBEAT");
  s.number(r::kSysStatusRate, &m.sys_status_rate_hz, "Hz", "SYS_STATUS");
  s.number(r::kExtendedSysStateRate, &m.extended_sys_state_rate_hz, "Hz", "EXTENDED_SYS_STATE");
  d.flag(s.key("local_origin_at_spawn"), &m.local_origin_at_spawn,
         "true: local NED origin at the spawn point (PX4 EKF origin); false: world origin");
  s.number(r::kHomeAltitudeAmsl, &m.home_altitude_amsl_m, "m",
           "NAV_TAKEOFF param7 is AMSL; altitude above home = param7 - this");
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

void declare_vehicle_parameters(ParameterDeclarations& d, VehicleParams& p, const std::string& at) {
  declare_quadrotor(d, p.quadrotor, at);
  declare_controller(d, p.controller, at);
  declare_autopilot(d, p.autopilot, at);
  declare_battery(d, p.battery, at);
  declare_mavlink(d, p.endpoint, at);
  // The controller maps acceleration to thrust with the airframe's hover thrust. Derived values
  // are set before the rules are checked, so the controller's rule sees this one.
  d.derive([&p] { p.controller.hover_thrust = p.quadrotor.hover_thrust(); });
}

VehicleParams load_vehicle_params(const kestrel::Config& section) {
  return load_declared<VehicleParams>(
      section, [](ParameterDeclarations& d, VehicleParams& p) { declare_vehicle_parameters(d, p, ""); });
}

}  // namespace kestrel::sim
