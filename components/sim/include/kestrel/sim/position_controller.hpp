// A PX4-like multicopter position controller (the structure of PX4's mc_pos_control
// PositionControl): position P -> velocity PID with velocity feed-forward -> acceleration with
// feed-forward -> a thrust vector within the tilt and thrust limits, plus yaw / yaw rate.
// It flies the simulated quadrotor (quadrotor.hpp) behind the flight-controller endpoint, so the
// stack sees a vehicle that tracks setpoints the way a PX4 vehicle does. Simulator issue, item 4.
//
// World frame ENU, SI units. Thrust is normalised (1 = maximum collective thrust);
// hover_thrust maps acceleration to thrust, as PX4's MPC_THR_HOVER does. Setpoint fields may be
// absent (NaN), as in PX4's trajectory_setpoint: every axis needs a position, velocity or
// acceleration, and x and y come in pairs. Not thread safe.
#pragma once

#include <limits>

#include <Eigen/Core>

namespace kestrel::sim {

struct PositionControllerParams {
  double position_p_xy = 0.95;  // 1/s: velocity per metre of position error (MPC_XY_P)
  double position_p_z = 1.0;    // 1/s (MPC_Z_P)
  double velocity_p_xy = 1.8;   // 1/s: acceleration per m/s of velocity error (MPC_XY_VEL_P_ACC)
  double velocity_i_xy = 0.4;   // 1/s² (MPC_XY_VEL_I_ACC)
  double velocity_d_xy = 0.2;   // dimensionless: per m/s² of measured acceleration (MPC_XY_VEL_D_ACC)
  double velocity_p_z = 4.0;    // (MPC_Z_VEL_P_ACC)
  double velocity_i_z = 2.0;    // (MPC_Z_VEL_I_ACC)
  double velocity_d_z = 0.0;    // (MPC_Z_VEL_D_ACC)
  double max_speed_xy_mps = 12.0;    // MPC_XY_VEL_MAX
  double max_speed_up_mps = 3.0;     // MPC_Z_VEL_MAX_UP
  double max_speed_down_mps = 1.5;   // MPC_Z_VEL_MAX_DN
  double max_accel_xy_mps2 = 5.0;    // MPC_ACC_HOR_MAX (PX4 applies it in its trajectory smoothing)
  double max_accel_up_mps2 = 4.0;    // MPC_ACC_UP_MAX
  double max_accel_down_mps2 = 3.0;  // MPC_ACC_DOWN_MAX
  double max_tilt_rad = 40.0 * 3.14159265358979323846 / 180.0;  // 40° (MPC_TILTMAX_AIR)
  double thrust_min = 0.12;          // MPC_THR_MIN
  double thrust_max = 1.0;           // MPC_THR_MAX
  double thrust_xy_margin = 0.3;     // MPC_THR_XY_MARG: horizontal thrust kept when vertical saturates
  double hover_thrust = 1.0 / 2.2;   // normalised thrust that holds m·g (from QuadrotorParams)
  void validate() const;             // std::invalid_argument naming the first bad field
};

constexpr double kAbsent = std::numeric_limits<double>::quiet_NaN();

// PX4's trajectory_setpoint in ENU: NaN components are absent.
struct TrajectorySetpoint {
  Eigen::Vector3d position_m = Eigen::Vector3d::Constant(kAbsent);
  Eigen::Vector3d velocity_mps = Eigen::Vector3d::Constant(kAbsent);
  Eigen::Vector3d acceleration_mps2 = Eigen::Vector3d::Constant(kAbsent);
  double yaw_rad = kAbsent;         // ENU yaw; absent: hold (or integrate yaw_rate)
  double yaw_rate_radps = kAbsent;  // feed-forward, or the command when yaw is absent
};

// Every axis has a finite position, velocity or acceleration (no infinities), x/y paired.
bool setpoint_is_valid(const TrajectorySetpoint& setpoint);

struct ControllerInput {  // the vehicle's state as the controller sees it (world ENU)
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d velocity_mps = Eigen::Vector3d::Zero();
  Eigen::Vector3d acceleration_mps2 = Eigen::Vector3d::Zero();
  double yaw_rad = 0.0;
};

struct ControllerOutput {
  Eigen::Vector3d thrust_world = Eigen::Vector3d::Zero();  // normalised thrust vector, ENU
  double yaw_rad = 0.0;
  double yaw_rate_radps = 0.0;
  Eigen::Vector3d velocity_setpoint_mps = Eigen::Vector3d::Zero();        // after limits (diagnostic)
  Eigen::Vector3d acceleration_setpoint_mps2 = Eigen::Vector3d::Zero();  // after limits (diagnostic)
};

class PositionController {
 public:
  explicit PositionController(const PositionControllerParams& params);  // throws on bad params

  // One control step of dt_s. False (and `out` untouched) for an invalid setpoint.
  bool update(const ControllerInput& state, const TrajectorySetpoint& setpoint, double dt_s, ControllerOutput& out);
  // Speed limits for the next updates, each capped by the params (takeoff / land speeds).
  void set_speed_limits(double xy_mps, double up_mps, double down_mps);
  void reset();  // clears the integrators and the held yaw (on the ground, on mode changes)

  const PositionControllerParams& params() const { return params_; }
  const Eigen::Vector3d& velocity_integral() const { return velocity_integral_; }

 private:
  PositionControllerParams params_;
  double speed_xy_mps_, speed_up_mps_, speed_down_mps_;
  Eigen::Vector3d velocity_integral_ = Eigen::Vector3d::Zero();  // m/s² (acceleration units, as PX4)
  double held_yaw_rad_ = kAbsent;
};

}  // namespace kestrel::sim
