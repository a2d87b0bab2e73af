#include "kestrel/sim/position_controller.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "kestrel/sim/quadrotor.hpp"

#include "vehicle_param_ranges.hpp"

namespace kestrel::sim {
namespace {

void require(bool ok, const char* field, const char* what) {
  if (!ok) throw std::invalid_argument(std::string("position controller params: ") + field + " " + what);
}

bool has_infinity(const Eigen::Vector3d& v) {
  return std::isinf(v.x()) || std::isinf(v.y()) || std::isinf(v.z());
}

// priority + secondary, limited to max_norm by shortening the secondary part first: PX4 keeps
// the position correction and gives up feed-forward when the speed limit is reached.
Eigen::Vector2d limit_sum(const Eigen::Vector2d& priority, const Eigen::Vector2d& secondary, double max_norm) {
  const Eigen::Vector2d sum = priority + secondary;
  if (sum.norm() <= max_norm) return sum;
  if (priority.norm() >= max_norm) return priority.normalized() * max_norm;
  // |priority + s·secondary| = max_norm for the s in (0, 1): c < 0, so one positive root.
  const double a = secondary.squaredNorm();
  const double b = 2.0 * priority.dot(secondary);
  const double c = priority.squaredNorm() - max_norm * max_norm;
  const double s = (-b + std::sqrt(b * b - 4.0 * a * c)) / (2.0 * a);
  return priority + s * secondary;
}

// Tilts body_z back onto the cone of half-angle max_tilt around world up, keeping its azimuth.
Eigen::Vector3d limit_tilt(const Eigen::Vector3d& body_z, double max_tilt_rad) {
  if (body_z.z() >= std::cos(max_tilt_rad)) return body_z;
  const Eigen::Vector2d horizontal = body_z.head<2>();
  if (horizontal.norm() < 1e-9) return Eigen::Vector3d::UnitZ();  // straight down: no azimuth to keep
  const Eigen::Vector2d h = horizontal.normalized() * std::sin(max_tilt_rad);
  return Eigen::Vector3d(h.x(), h.y(), std::cos(max_tilt_rad));
}

}  // namespace

bool setpoint_is_valid(const TrajectorySetpoint& sp) {
  if (has_infinity(sp.position_m) || has_infinity(sp.velocity_mps) || has_infinity(sp.acceleration_mps2) ||
      std::isinf(sp.yaw_rad) || std::isinf(sp.yaw_rate_radps)) {
    return false;
  }
  for (int i = 0; i < 3; ++i) {
    if (!std::isfinite(sp.position_m[i]) && !std::isfinite(sp.velocity_mps[i]) &&
        !std::isfinite(sp.acceleration_mps2[i])) {
      return false;
    }
  }
  return std::isfinite(sp.position_m.x()) == std::isfinite(sp.position_m.y()) &&
         std::isfinite(sp.velocity_mps.x()) == std::isfinite(sp.velocity_mps.y()) &&
         std::isfinite(sp.acceleration_mps2.x()) == std::isfinite(sp.acceleration_mps2.y());
}

void PositionControllerParams::validate() const {
  namespace r = param_ranges;
  constexpr const char* kOwner = "position controller params";
  r::check(kOwner, r::kPositionPXy, position_p_xy);
  r::check(kOwner, r::kPositionPZ, position_p_z);
  r::check(kOwner, r::kVelocityPXy, velocity_p_xy);
  r::check(kOwner, r::kVelocityIXy, velocity_i_xy);
  r::check(kOwner, r::kVelocityDXy, velocity_d_xy);
  r::check(kOwner, r::kVelocityPZ, velocity_p_z);
  r::check(kOwner, r::kVelocityIZ, velocity_i_z);
  r::check(kOwner, r::kVelocityDZ, velocity_d_z);
  r::check(kOwner, r::kMaxSpeedXy, max_speed_xy_mps);
  r::check(kOwner, r::kMaxSpeedUp, max_speed_up_mps);
  r::check(kOwner, r::kMaxSpeedDown, max_speed_down_mps);
  r::check(kOwner, r::kMaxAccelXy, max_accel_xy_mps2);
  r::check(kOwner, r::kMaxAccelUp, max_accel_up_mps2);
  r::check(kOwner, r::kMaxAccelDown, max_accel_down_mps2);
  r::check(kOwner, r::kMaxTiltDeg, max_tilt_rad * 180.0 / 3.14159265358979323846);
  r::check(kOwner, r::kThrustMin, thrust_min);
  r::check(kOwner, r::kThrustMax, thrust_max);
  r::check(kOwner, r::kThrustXyMargin, thrust_xy_margin);
  require(hover_thrust > thrust_min && hover_thrust < thrust_max, "hover_thrust",
          "must lie strictly between thrust_min and thrust_max (1 / thrust_to_weight must leave room to climb)");
  require(thrust_xy_margin < thrust_max, "thrust_xy_margin", "must be below thrust_max");
}

PositionController::PositionController(const PositionControllerParams& params)
    : params_(params),
      speed_xy_mps_(params.max_speed_xy_mps),
      speed_up_mps_(params.max_speed_up_mps),
      speed_down_mps_(params.max_speed_down_mps) {
  params_.validate();
}

void PositionController::set_speed_limits(double xy_mps, double up_mps, double down_mps) {
  if (!(xy_mps > 0.0 && up_mps > 0.0 && down_mps > 0.0)) {
    throw std::invalid_argument("position controller: speed limits must be positive");
  }
  speed_xy_mps_ = std::min(xy_mps, params_.max_speed_xy_mps);
  speed_up_mps_ = std::min(up_mps, params_.max_speed_up_mps);
  speed_down_mps_ = std::min(down_mps, params_.max_speed_down_mps);
}

void PositionController::reset() {
  velocity_integral_.setZero();
  held_yaw_rad_ = kAbsent;
}

// One function (95 lines) on purpose: the cascade (position P -> velocity PID -> acceleration
// limits -> thrust and saturation -> anti-windup -> yaw) reads top to bottom as PX4's does, and
// its stages share the intermediate setpoints, the pre-limit acceleration and the saturation
// flags that the anti-windup needs; split, each stage would take and return most of them.
bool PositionController::update(const ControllerInput& state, const TrajectorySetpoint& sp, double dt_s,
                                ControllerOutput& out) {
  if (!(dt_s > 0.0)) throw std::invalid_argument("position controller: dt must be positive");
  if (!setpoint_is_valid(sp)) return false;
  const PositionControllerParams& P = params_;
  const Eigen::Vector3d position_gain(P.position_p_xy, P.position_p_xy, P.position_p_z);
  const Eigen::Vector3d velocity_p(P.velocity_p_xy, P.velocity_p_xy, P.velocity_p_z);
  const Eigen::Vector3d velocity_i(P.velocity_i_xy, P.velocity_i_xy, P.velocity_i_z);
  const Eigen::Vector3d velocity_d(P.velocity_d_xy, P.velocity_d_xy, P.velocity_d_z);

  // Position P: a velocity correction added to the feed-forward velocity.
  Eigen::Vector3d velocity_sp = sp.velocity_mps;
  Eigen::Vector3d correction = Eigen::Vector3d::Zero();
  for (int i = 0; i < 3; ++i) {
    if (!std::isfinite(sp.position_m[i])) continue;
    correction[i] = position_gain[i] * (sp.position_m[i] - state.position_m[i]);
    velocity_sp[i] = (std::isfinite(velocity_sp[i]) ? velocity_sp[i] : 0.0) + correction[i];
  }
  if (std::isfinite(velocity_sp.x())) {
    velocity_sp.head<2>() = limit_sum(correction.head<2>(), (velocity_sp - correction).head<2>(), speed_xy_mps_);
  }
  if (std::isfinite(velocity_sp.z())) velocity_sp.z() = std::clamp(velocity_sp.z(), -speed_down_mps_, speed_up_mps_);

  // Velocity PID on the axes that have a velocity setpoint, plus the acceleration feed-forward.
  // The D term acts on the velocity error's derivative, a_ff − a: PX4 uses −a alone, which
  // brakes against its own acceleration feed-forward (0.13 m RMS more on a 1.5 m/s circle).
  Eigen::Vector3d acceleration_sp = sp.acceleration_mps2;
  Eigen::Vector3d velocity_error = Eigen::Vector3d::Zero();  // integrated below; zero freezes an axis
  for (int i = 0; i < 3; ++i) {
    if (!std::isfinite(velocity_sp[i])) continue;
    velocity_error[i] = velocity_sp[i] - state.velocity_mps[i];
    const double feed_forward = std::isfinite(sp.acceleration_mps2[i]) ? sp.acceleration_mps2[i] : 0.0;
    const double a = velocity_p[i] * velocity_error[i] + velocity_integral_[i] +
                     velocity_d[i] * (feed_forward - state.acceleration_mps2[i]);
    acceleration_sp[i] = (std::isfinite(acceleration_sp[i]) ? acceleration_sp[i] : 0.0) + a;
  }

  // Acceleration limits (PX4 applies them when it smooths the setpoints; here they bound what
  // the stack can ask for directly).
  const Eigen::Vector3d acceleration_desired = acceleration_sp;
  const double a_xy = acceleration_sp.head<2>().norm();
  if (a_xy > P.max_accel_xy_mps2) acceleration_sp.head<2>() *= P.max_accel_xy_mps2 / a_xy;
  acceleration_sp.z() = std::clamp(acceleration_sp.z(), -P.max_accel_down_mps2, P.max_accel_up_mps2);

  // Acceleration -> thrust direction (tilt-limited) and collective thrust. The vertical
  // thrust is what the vertical acceleration needs; the tilt limit costs horizontal thrust only.
  Eigen::Vector3d body_z(acceleration_sp.x(), acceleration_sp.y(), kGravity_mps2 + acceleration_sp.z());
  body_z = body_z.norm() > 1e-9 ? Eigen::Vector3d(body_z.normalized()) : Eigen::Vector3d::UnitZ();
  body_z = limit_tilt(body_z, P.max_tilt_rad);
  const double thrust_up = (kGravity_mps2 + acceleration_sp.z()) * P.hover_thrust / kGravity_mps2;
  const double collective_unclamped = thrust_up / body_z.z();
  const double collective = std::max(collective_unclamped, P.thrust_min);
  Eigen::Vector3d thrust = body_z * collective;

  // Saturation: vertical first, keeping thrust_xy_margin for the horizontal, then horizontal.
  const double thrust_xy_norm = thrust.head<2>().norm();
  const double allocated_xy = std::min(thrust_xy_norm, P.thrust_xy_margin);
  const double thrust_z_max = std::sqrt(P.thrust_max * P.thrust_max - allocated_xy * allocated_xy);
  const bool saturated_up = thrust.z() >= thrust_z_max || acceleration_desired.z() > P.max_accel_up_mps2;
  const bool saturated_down = collective_unclamped <= P.thrust_min || acceleration_desired.z() < -P.max_accel_down_mps2;
  thrust.z() = std::min(thrust.z(), thrust_z_max);
  const double thrust_xy_max = std::sqrt(std::max(0.0, P.thrust_max * P.thrust_max - thrust.z() * thrust.z()));
  if (thrust_xy_norm > thrust_xy_max) thrust.head<2>() *= thrust_xy_max / thrust_xy_norm;

  // Anti-windup. Vertical: stop integrating into a saturated direction. Horizontal: tracking
  // anti-windup (Rundqwist 1990, as PX4): the integrator sees the acceleration not produced.
  if ((saturated_up && velocity_error.z() > 0.0) || (saturated_down && velocity_error.z() < 0.0)) {
    velocity_error.z() = 0.0;
  }
  if (std::isfinite(velocity_sp.x())) {
    const Eigen::Vector2d produced = thrust.head<2>() * (kGravity_mps2 / P.hover_thrust);
    const Eigen::Vector2d desired = acceleration_desired.head<2>();
    const Eigen::Vector2d limited = desired.squaredNorm() > produced.squaredNorm() ? produced : desired;
    velocity_error.head<2>() -= (2.0 / P.velocity_p_xy) * (desired - limited);
  }
  velocity_integral_ += velocity_error.cwiseProduct(velocity_i) * dt_s;
  velocity_integral_.z() = std::clamp(velocity_integral_.z(), -kGravity_mps2, kGravity_mps2);

  // Yaw: a yaw setpoint (rate as feed-forward), or a yaw rate integrated, or the yaw held.
  if (!std::isfinite(held_yaw_rad_)) held_yaw_rad_ = state.yaw_rad;
  double yaw_rate = 0.0;
  if (std::isfinite(sp.yaw_rad)) {
    held_yaw_rad_ = wrap_pi(sp.yaw_rad);
    if (std::isfinite(sp.yaw_rate_radps)) yaw_rate = sp.yaw_rate_radps;
  } else if (std::isfinite(sp.yaw_rate_radps)) {
    yaw_rate = sp.yaw_rate_radps;
    held_yaw_rad_ = wrap_pi(held_yaw_rad_ + yaw_rate * dt_s);
  }

  out.thrust_world = thrust;
  out.yaw_rad = held_yaw_rad_;
  out.yaw_rate_radps = yaw_rate;
  out.velocity_setpoint_mps = velocity_sp;
  out.acceleration_setpoint_mps2 = acceleration_sp;
  return true;
}

}  // namespace kestrel::sim
