// The one place the vehicle parameters' ranges are written (inclusive): each struct's
// validate() and the parameter declarations (declare_vehicle_parameters, which loads the file
// and renders its documentation) both take them from here, so the YAML loader and code that
// fills a struct by hand accept exactly the same values. Each range carries its YAML key (the
// struct field's name; max_tilt: degrees in YAML). Private to kestrel_sim_vehicle.
#pragma once

#include <cmath>
#include <stdexcept>
#include <string>

namespace kestrel::sim::param_ranges {

struct Range {
  const char* key;  // the YAML key within its sub-section, also the struct field's name
  double min;
  double max;
};

// Throws std::invalid_argument "<owner>: <key> = <value> is outside [min, max]".
inline void check(const char* owner, const Range& r, double value) {
  if (!(value >= r.min && value <= r.max)) {
    throw std::invalid_argument(std::string(owner) + ": " + r.key + " = " + std::to_string(value) +
                                " is outside [" + std::to_string(r.min) + ", " + std::to_string(r.max) + "]");
  }
}

// quadrotor
constexpr Range kMass{"mass_kg", 0.1, 100.0};
constexpr Range kThrustToWeight{"thrust_to_weight", 1.05, 20.0};
constexpr Range kThrustTau{"thrust_time_constant_s", 0.001, 2.0};
constexpr Range kAttitudeTau{"attitude_time_constant_s", 0.001, 2.0};
constexpr Range kYawTau{"yaw_time_constant_s", 0.001, 5.0};
constexpr Range kMaxYawRate{"max_yaw_rate_dps", 1.0, 2000.0};
constexpr Range kDragLinear{"drag_linear_n_per_mps", 0.0, 100.0};
constexpr Range kDragQuadratic{"drag_quadratic_n_per_mps2", 0.0, 100.0};

// position controller
constexpr Range kPositionPXy{"position_p_xy", 0.01, 20.0};
constexpr Range kPositionPZ{"position_p_z", 0.01, 20.0};
constexpr Range kVelocityPXy{"velocity_p_xy", 0.01, 50.0};
constexpr Range kVelocityIXy{"velocity_i_xy", 0.0, 50.0};
constexpr Range kVelocityDXy{"velocity_d_xy", 0.0, 5.0};
constexpr Range kVelocityPZ{"velocity_p_z", 0.01, 50.0};
constexpr Range kVelocityIZ{"velocity_i_z", 0.0, 50.0};
constexpr Range kVelocityDZ{"velocity_d_z", 0.0, 5.0};
constexpr Range kMaxSpeedXy{"max_speed_xy_mps", 0.1, 50.0};
constexpr Range kMaxSpeedUp{"max_speed_up_mps", 0.1, 20.0};
constexpr Range kMaxSpeedDown{"max_speed_down_mps", 0.1, 20.0};
constexpr Range kMaxAccelXy{"max_accel_xy_mps2", 0.1, 50.0};
constexpr Range kMaxAccelUp{"max_accel_up_mps2", 0.1, 50.0};
constexpr Range kMaxAccelDown{"max_accel_down_mps2", 0.1, 9.8};
constexpr Range kMaxTiltDeg{"max_tilt_deg", 5.0, 80.0};
constexpr Range kThrustMin{"thrust_min", 0.0, 0.9};
constexpr Range kThrustMax{"thrust_max", 0.1, 1.0};
constexpr Range kThrustXyMargin{"thrust_xy_margin", 0.0, 0.9};

// autopilot
constexpr Range kTakeoffAltitude{"takeoff_altitude_m", 0.2, 500.0};
constexpr Range kTakeoffMinAltitude{"takeoff_min_altitude_m", 0.1, 50.0};
constexpr Range kTakeoffSpeed{"takeoff_speed_mps", 0.1, 10.0};
constexpr Range kTakeoffAcceptance{"takeoff_acceptance_m", 0.01, 2.0};
constexpr Range kLandSpeed{"land_speed_mps", 0.1, 5.0};
constexpr Range kLandDetectTime{"land_detect_time_s", 0.05, 10.0};
constexpr Range kDisarmAfterLand{"disarm_after_land_s", 0.1, 60.0};
constexpr Range kDisarmPreflight{"disarm_preflight_s", 0.5, 600.0};
constexpr Range kOffboardLossTimeout{"offboard_loss_timeout_s", 0.05, 10.0};
constexpr Range kOffboardMinSetpoints{"offboard_min_setpoints", 1, 100};

// battery
constexpr Range kCells{"cells", 1, 14};
constexpr Range kCapacity{"capacity_mah", 10.0, 100000.0};
constexpr Range kCellFull{"cell_full_v", 3.0, 4.4};
constexpr Range kCellEmpty{"cell_empty_v", 2.5, 4.2};
constexpr Range kInternalResistance{"internal_resistance_ohm", 0.0, 1.0};
constexpr Range kHoverCurrent{"hover_current_a", 0.1, 500.0};
constexpr Range kIdleCurrent{"idle_current_a", 0.0, 50.0};
constexpr Range kInitialRemaining{"initial_remaining", 0.0, 1.0};
constexpr Range kLowRemaining{"low_remaining", 0.0, 0.9};
constexpr Range kCriticalRemaining{"critical_remaining", 0.0, 0.9};

// flight-controller endpoint
constexpr Range kSystemId{"system_id", 1, 254};
constexpr Range kComponentId{"component_id", 1, 254};
constexpr Range kStateRate{"state_rate_hz", 1.0, 500.0};
constexpr Range kHeartbeatRate{"heartbeat_rate_hz", 0.2, 10.0};
constexpr Range kSysStatusRate{"sys_status_rate_hz", 0.1, 50.0};
constexpr Range kExtendedSysStateRate{"extended_sys_state_rate_hz", 0.1, 50.0};
constexpr Range kHomeAltitudeAmsl{"home_altitude_amsl_m", -500.0, 9000.0};

}  // namespace kestrel::sim::param_ranges
