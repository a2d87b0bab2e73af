// The simulated quadrotor: rigid-body translational dynamics in Kestrel's world frame (ENU,
// body FLU), standing in for the paper's platform (§V-A: a ~1.2 kg quad carrying a D455).
// Simulator issue, item 4.
//
//   m·a = T·b_z − (k1 + k2·|v|)·v − m·g·e_z,  with the ground (z = 0) as a rigid floor.
//
// The attitude is not integrated from torques: the thrust direction b_z follows its commanded
// direction through a first-order lag (time constant τ_att, along the great circle), the
// yaw follows its setpoint through a first-order lag (τ_yaw) limited to max_yaw_rate, and the
// collective thrust follows its command through a first-order motor lag (τ_T). Each lag is
// discretised exactly (x += (1 − e^(−dt/τ))·(u − x)), so the response at t = τ is 63.2 % for
// any step size. Position and velocity use semi-implicit Euler. Deterministic, explicit time:
// step(dt) with 0 < dt ≤ 5 ms (≥ 200 Hz). Not thread safe.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace kestrel::sim {

constexpr double kGravity_mps2 = 9.80665;  // standard gravity, as PX4's CONSTANTS_ONE_G
constexpr double kMaxStep_s = 0.005;       // 200 Hz, the slowest integration the issue allows

struct QuadrotorParams {
  double mass_kg = 1.2;
  double thrust_to_weight = 2.2;             // maximum collective thrust / (m·g)
  double thrust_time_constant_s = 0.03;      // motor + propeller spin-up
  double attitude_time_constant_s = 0.08;    // roll/pitch: thrust direction follows its setpoint
  double yaw_time_constant_s = 0.15;
  double max_yaw_rate_dps = 200.0;           // the attitude loop's yaw rate limit (PX4 MC_YAWRATE_MAX)
  double drag_linear_n_per_mps = 0.15;       // rotor drag, k1
  double drag_quadratic_n_per_mps2 = 0.03;   // airframe drag, k2
  double max_thrust_n() const { return thrust_to_weight * mass_kg * kGravity_mps2; }
  double hover_thrust() const { return 1.0 / thrust_to_weight; }  // normalised thrust holding m·g
  void validate() const;  // std::invalid_argument naming the first bad field
};

struct QuadrotorCommand {
  double thrust = 0.0;  // collective, normalised: fraction of max_thrust_n(), clamped to [0, 1]
  Eigen::Vector3d thrust_direction_world = Eigen::Vector3d::UnitZ();  // desired body z (ENU); normalised
  double yaw_rad = 0.0;         // desired yaw (ENU: from East, counter-clockwise)
  double yaw_rate_radps = 0.0;  // feed-forward yaw rate
};

struct QuadrotorState {
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();         // world ENU
  Eigen::Vector3d velocity_mps = Eigen::Vector3d::Zero();       // world ENU
  Eigen::Vector3d acceleration_mps2 = Eigen::Vector3d::Zero();  // world ENU, over the last step
  Eigen::Quaterniond q_world_body = Eigen::Quaterniond::Identity();  // body FLU -> world ENU
  Eigen::Vector3d angular_velocity_body_radps = Eigen::Vector3d::Zero();  // FLU, over the last step
  double yaw_rad = 0.0;
  double thrust = 0.0;            // actual collective thrust, normalised
  bool on_ground = true;          // resting on z = 0 (thrust cannot lift it)
  double last_touchdown_speed_mps = 0.0;  // vertical speed at the last ground contact
  Eigen::Vector3d thrust_direction_world() const { return q_world_body * Eigen::Vector3d::UnitZ(); }
  double tilt_rad() const;  // angle between body z and world up
};

class Quadrotor {
 public:
  // Starts at rest at position_m (z ≥ 0), level, with the given yaw. Throws on bad params.
  Quadrotor(const QuadrotorParams& params, const Eigen::Vector3d& position_m, double yaw_rad);

  void set_command(const QuadrotorCommand& command);  // held until the next call
  void step(double dt_s);                              // std::invalid_argument unless 0 < dt ≤ 5 ms

  const QuadrotorState& state() const { return state_; }
  const QuadrotorParams& params() const { return params_; }
  const QuadrotorCommand& command() const { return command_; }

 private:
  QuadrotorParams params_;
  QuadrotorCommand command_;
  QuadrotorState state_;
};

// The attitude with thrust direction body_z (unit, world) and ZYX yaw `yaw_rad`, as PX4 builds
// its attitude setpoint from a thrust vector (body x is perpendicular to the heading's normal).
Eigen::Quaterniond attitude_from_thrust_direction(const Eigen::Vector3d& body_z, double yaw_rad);
// Wraps an angle to [−π, π).
double wrap_pi(double angle_rad);

}  // namespace kestrel::sim
