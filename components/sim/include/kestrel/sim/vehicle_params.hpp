// Every parameter of the simulated vehicle, and the loader from a `vehicle:` section of the
// simulator's YAML (DESIGN.md §5: every key present, in range, none unknown). The defaults
// are the structs' initializers: a ~1.2 kg, 250–330 mm quadrotor carrying a D455 (paper §V-A)
// flown by PX4 defaults. Each key is declared once (declare_vehicle_parameters) with its unit,
// range (src/vehicle_param_ranges.hpp, shared with validate()) and meaning; the sim README's
// parameter table is rendered from those declarations.
#pragma once

#include <string>

#include "kestrel/common/config.hpp"
#include "kestrel/common/parameters.hpp"
#include "kestrel/sim/position_controller.hpp"
#include "kestrel/sim/quadrotor.hpp"
#include "kestrel/sim/vehicle_battery.hpp"

namespace kestrel::sim {

// What PX4's commander, navigator and land detector decide (vehicle_autopilot.hpp).
struct AutopilotParams {
  double takeoff_altitude_m = 2.5;       // NAV_TAKEOFF without an altitude (PX4 MIS_TAKEOFF_ALT)
  double takeoff_min_altitude_m = 0.5;   // lower takeoff targets are raised to this
  double takeoff_speed_mps = 1.5;        // climb speed in AUTO.TAKEOFF (MPC_TKO_SPEED)
  double takeoff_acceptance_m = 0.1;     // this close to the target altitude: takeoff done, hold
  double land_speed_mps = 0.7;           // descent speed in AUTO.LAND (MPC_LAND_SPEED)
  double land_detect_time_s = 0.5;       // resting on the ground this long = landed
  double disarm_after_land_s = 2.0;      // auto-disarm after landing (COM_DISARM_LAND)
  double disarm_preflight_s = 10.0;      // auto-disarm when armed but never taking off (COM_DISARM_PRFLT)
  double offboard_loss_timeout_s = 0.5;  // setpoint gap that loses offboard: the stream must beat 2 Hz
  int offboard_min_setpoints = 5;        // setpoints, each within the timeout of the last, before OFFBOARD
  void validate() const;                 // std::invalid_argument naming the first bad field
};

// The MAVLink side (fc_endpoint.hpp).
struct FcEndpointParams {
  int system_id = 1;                   // our MAVLink system id (PX4 MAV_SYS_ID)
  int component_id = 1;                // MAV_COMP_ID_AUTOPILOT1
  double state_rate_hz = 100.0;        // ODOMETRY, LOCAL_POSITION_NED, ATTITUDE_QUATERNION
  double heartbeat_rate_hz = 1.0;
  double sys_status_rate_hz = 2.0;
  double extended_sys_state_rate_hz = 5.0;
  bool local_origin_at_spawn = false;  // true: local NED origin where the vehicle spawned (as PX4's
                                       // EKF origin); false: the sim world's origin (as with mocap)
  double home_altitude_amsl_m = 0.0;   // NAV_TAKEOFF param7 is AMSL: altitude above home = param7 − this
  void validate() const;
};

struct VehicleParams {
  QuadrotorParams quadrotor;
  PositionControllerParams controller;  // controller.hover_thrust = quadrotor.hover_thrust()
  AutopilotParams autopilot;
  BatteryParams battery;
  FcEndpointParams endpoint;
  void validate() const;  // all of the above, and hover thrust consistent with the quadrotor
};

// Every key of the `vehicle` section, bound to the fields of p (parameters.hpp); `at` is the
// section's key ("vehicle" in the whole file, "" when reading a Config view of the section).
void declare_vehicle_parameters(ParameterDeclarations& d, VehicleParams& p, const std::string& at);

// Reads sub-sections quadrotor, controller, autopilot, battery and mavlink of `section`
// (e.g. config.child("vehicle")). Every key must be present and in range; errors are
// kestrel::ConfigError naming file and key. The caller still calls finish() on the document.
VehicleParams load_vehicle_params(const kestrel::Config& section);

}  // namespace kestrel::sim
