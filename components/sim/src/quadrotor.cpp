#include "kestrel/sim/quadrotor.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "vehicle_param_ranges.hpp"

namespace kestrel::sim {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Fraction of the remaining error a first-order lag removes in dt: exact for a held input.
double lag_fraction(double dt_s, double tau_s) { return 1.0 - std::exp(-dt_s / tau_s); }

// Rotates unit vector `from` towards unit vector `to` by `fraction` of the angle between them,
// along the great circle (a spherical cap is convex, so a tilt limit is never crossed).
Eigen::Vector3d rotate_towards(const Eigen::Vector3d& from, const Eigen::Vector3d& to, double fraction) {
  const Eigen::Vector3d cross = from.cross(to);
  const double sin_angle = cross.norm();
  const double angle = std::atan2(sin_angle, from.dot(to));
  if (angle < 1e-12) return to;
  Eigen::Vector3d axis;
  if (sin_angle > 1e-12) {
    axis = cross / sin_angle;
  } else {  // opposite vectors: any perpendicular axis will do
    axis = from.unitOrthogonal();
  }
  return (Eigen::AngleAxisd(angle * fraction, axis) * from).normalized();
}

}  // namespace

double wrap_pi(double angle_rad) {
  if (!std::isfinite(angle_rad)) return angle_rad;
  double a = std::fmod(angle_rad + kPi, 2.0 * kPi);
  if (a < 0.0) a += 2.0 * kPi;
  return a - kPi;
}

Eigen::Quaterniond attitude_from_thrust_direction(const Eigen::Vector3d& body_z, double yaw_rad) {
  const Eigen::Vector3d z = body_z.normalized();
  const Eigen::Vector3d heading_normal(-std::sin(yaw_rad), std::cos(yaw_rad), 0.0);
  Eigen::Vector3d x = heading_normal.cross(z);
  if (x.norm() < 1e-9) x = z.unitOrthogonal();  // thrust along the heading normal: yaw undefined
  x.normalize();
  const Eigen::Vector3d y = z.cross(x);
  Eigen::Matrix3d R;
  R.col(0) = x;
  R.col(1) = y;
  R.col(2) = z;
  return Eigen::Quaterniond(R).normalized();
}

double QuadrotorState::tilt_rad() const {
  return std::acos(std::clamp(thrust_direction_world().z(), -1.0, 1.0));
}

void QuadrotorParams::validate() const {
  namespace r = param_ranges;
  constexpr const char* kOwner = "quadrotor params";
  r::check(kOwner, r::kMass, mass_kg);
  r::check(kOwner, r::kThrustToWeight, thrust_to_weight);
  r::check(kOwner, r::kThrustTau, thrust_time_constant_s);
  r::check(kOwner, r::kAttitudeTau, attitude_time_constant_s);
  r::check(kOwner, r::kYawTau, yaw_time_constant_s);
  r::check(kOwner, r::kMaxYawRate, max_yaw_rate_dps);
  r::check(kOwner, r::kDragLinear, drag_linear_n_per_mps);
  r::check(kOwner, r::kDragQuadratic, drag_quadratic_n_per_mps2);
}

Quadrotor::Quadrotor(const QuadrotorParams& params, const Eigen::Vector3d& position_m, double yaw_rad)
    : params_(params) {
  params_.validate();
  if (!position_m.allFinite() || position_m.z() < 0.0 || !std::isfinite(yaw_rad)) {
    throw std::invalid_argument("quadrotor: initial position must be finite with z >= 0, yaw finite");
  }
  state_.position_m = position_m;
  state_.yaw_rad = wrap_pi(yaw_rad);
  state_.q_world_body = attitude_from_thrust_direction(Eigen::Vector3d::UnitZ(), state_.yaw_rad);
  state_.on_ground = position_m.z() <= 0.0;
  command_.yaw_rad = state_.yaw_rad;
}

void Quadrotor::set_command(const QuadrotorCommand& command) { command_ = command; }

void Quadrotor::step(double dt_s) {
  if (!(dt_s > 0.0 && dt_s <= kMaxStep_s)) {
    throw std::invalid_argument("quadrotor: step dt must be in (0, 0.005] s, got " + std::to_string(dt_s));
  }
  const QuadrotorParams& p = params_;
  QuadrotorState& s = state_;

  // Motors: a non-finite command is treated as "off" rather than poisoning the state.
  const double thrust_command = std::isfinite(command_.thrust) ? std::clamp(command_.thrust, 0.0, 1.0) : 0.0;
  s.thrust += lag_fraction(dt_s, p.thrust_time_constant_s) * (thrust_command - s.thrust);

  // Attitude: thrust direction and yaw follow their setpoints. On the ground the airframe
  // rests on its legs, level, and cannot turn.
  const Eigen::Vector3d body_z = s.thrust_direction_world();
  Eigen::Vector3d body_z_setpoint = command_.thrust_direction_world;
  if (!body_z_setpoint.allFinite() || body_z_setpoint.norm() < 1e-9) body_z_setpoint = body_z;
  body_z_setpoint.normalize();
  if (s.on_ground) body_z_setpoint = Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d body_z_new =
      rotate_towards(body_z, body_z_setpoint, lag_fraction(dt_s, p.attitude_time_constant_s));

  double yaw_new = s.yaw_rad;
  if (!s.on_ground && std::isfinite(command_.yaw_rad)) {
    const double feed_forward = std::isfinite(command_.yaw_rate_radps) ? command_.yaw_rate_radps : 0.0;
    const double max_step = p.max_yaw_rate_dps * kPi / 180.0 * dt_s;
    const double yaw_step = wrap_pi(command_.yaw_rad - s.yaw_rad) * lag_fraction(dt_s, p.yaw_time_constant_s) +
                            feed_forward * dt_s;
    yaw_new = wrap_pi(s.yaw_rad + std::clamp(yaw_step, -max_step, max_step));
  }
  const Eigen::Quaterniond q_new = attitude_from_thrust_direction(body_z_new, yaw_new);
  Eigen::Quaterniond dq = s.q_world_body.conjugate() * q_new;
  if (dq.w() < 0.0) dq.coeffs() = -dq.coeffs();
  const double half_sin = dq.vec().norm();
  s.angular_velocity_body_radps = half_sin > 1e-15
                                      ? Eigen::Vector3d(dq.vec() / half_sin * 2.0 * std::atan2(half_sin, dq.w()) / dt_s)
                                      : Eigen::Vector3d::Zero();
  s.q_world_body = q_new;
  s.yaw_rad = yaw_new;

  // Translation.
  const Eigen::Vector3d v = s.velocity_mps;
  const Eigen::Vector3d force = p.max_thrust_n() * s.thrust * body_z_new -
                                (p.drag_linear_n_per_mps + p.drag_quadratic_n_per_mps2 * v.norm()) * v -
                                p.mass_kg * kGravity_mps2 * Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d a = force / p.mass_kg;
  if (s.position_m.z() <= 0.0 && a.z() <= 0.0) {
    // Resting on the floor: the normal force and friction cancel the rest.
    s.on_ground = true;
    s.position_m.z() = 0.0;
    s.velocity_mps.setZero();
    s.acceleration_mps2.setZero();
    return;
  }
  s.on_ground = false;
  s.acceleration_mps2 = a;
  s.velocity_mps += a * dt_s;
  s.position_m += s.velocity_mps * dt_s;
  if (s.position_m.z() < 0.0) {  // touchdown this step
    s.last_touchdown_speed_mps = std::max(0.0, -s.velocity_mps.z());
    s.position_m.z() = 0.0;
    s.velocity_mps.z() = std::max(0.0, s.velocity_mps.z());
  }
}

}  // namespace kestrel::sim
