#include "kestrel/fc/motion_rules.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace kestrel::fc {

BrakeRule::BrakeRule(const Eigen::Vector3d& position, const Eigen::Vector3d& velocity, double start_time_s,
                     double deceleration_mps2)
    : p0_(position), start_time_s_(start_time_s), deceleration_(deceleration_mps2) {
  if (!(deceleration_mps2 > 0.0) || !std::isfinite(deceleration_mps2))
    throw std::invalid_argument("brake: deceleration must be positive");
  if (!position.allFinite() || !velocity.allFinite() || !std::isfinite(start_time_s))
    throw std::invalid_argument("brake: start state must be finite");
  speed_ = velocity.norm();
  direction_ = speed_ > 1e-9 ? Eigen::Vector3d(velocity / speed_) : Eigen::Vector3d::Zero();
  if (speed_ <= 1e-9) speed_ = 0.0;
  stop_duration_s_ = speed_ / deceleration_;
  stop_point_ = p0_ + direction_ * (speed_ * speed_ / (2.0 * deceleration_));
}

Kinematics BrakeRule::sample(double t_s) const {
  Kinematics k;
  const double tau = std::clamp(t_s - start_time_s_, 0.0, stop_duration_s_);
  if (tau >= stop_duration_s_) {
    k.position = stop_point_;
    return k;
  }
  k.position = p0_ + direction_ * (speed_ * tau - 0.5 * deceleration_ * tau * tau);
  k.velocity = direction_ * (speed_ - deceleration_ * tau);
  k.acceleration = -deceleration_ * direction_;
  return k;
}

Eigen::Vector3d brake_stop_point(const Eigen::Vector3d& position, const Eigen::Vector3d& velocity,
                                 double deceleration_mps2) {
  return position + velocity * (velocity.norm() / (2.0 * deceleration_mps2));
}

TakeoffRule::TakeoffRule(const Eigen::Vector3d& start_position, double target_z_m, double start_time_s,
                         double climb_rate_mps)
    : p0_(start_position), target_z_(target_z_m), start_time_s_(start_time_s), climb_rate_(climb_rate_mps) {
  if (!(climb_rate_mps > 0.0) || !std::isfinite(climb_rate_mps))
    throw std::invalid_argument("takeoff: climb rate must be positive");
  if (!start_position.allFinite() || !std::isfinite(target_z_m) || !std::isfinite(start_time_s))
    throw std::invalid_argument("takeoff: start state must be finite");
  if (!(target_z_m > start_position.z())) throw std::invalid_argument("takeoff: target must be above the start");
  end_time_s_ = start_time_s_ + (target_z_ - p0_.z()) / climb_rate_;
}

Kinematics TakeoffRule::sample(double t_s) const {
  Kinematics k;
  k.position = p0_;
  if (t_s >= end_time_s_) {
    k.position.z() = target_z_;
    return k;
  }
  const double tau = std::max(0.0, t_s - start_time_s_);
  k.position.z() = p0_.z() + climb_rate_ * tau;
  k.velocity.z() = climb_rate_;
  return k;
}

}  // namespace kestrel::fc
