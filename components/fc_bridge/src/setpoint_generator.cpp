#include "kestrel/fc/setpoint_generator.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "kestrel/fc/angles.hpp"

namespace kestrel::fc {

void GeneratorConfig::validate() const {
  yaw.validate();
  if (!(brake_deceleration_mps2 > 0.0 && brake_deceleration_mps2 <= 20.0))
    throw std::invalid_argument("setpoints: brake deceleration must be in (0, 20] m/s^2");
  if (!(max_jump_m > 0.0 && std::isfinite(max_jump_m))) throw std::invalid_argument("setpoints: max_jump_m must be positive");
  if (!(max_velocity_jump_mps > 0.0 && std::isfinite(max_velocity_jump_mps)))
    throw std::invalid_argument("setpoints: max_velocity_jump_mps must be positive");
}

const char* to_string(RuleKind k) {
  switch (k) {
    case RuleKind::None: return "none";
    case RuleKind::TrackVehicle: return "track-vehicle";
    case RuleKind::Hold: return "hold";
    case RuleKind::Brake: return "brake";
    case RuleKind::Takeoff: return "takeoff";
    case RuleKind::Trajectory: return "trajectory";
  }
  return "?";
}

SetpointGenerator::SetpointGenerator(GeneratorConfig config) : config_(config), yaw_(config.yaw.max_rate_radps) {
  config_.validate();
}

void SetpointGenerator::stop() {
  rule_ = RuleKind::None;
  active_.reset();
}

void SetpointGenerator::track_vehicle() {
  rule_ = RuleKind::TrackVehicle;
  active_.reset();
}

void SetpointGenerator::hold(const Eigen::Vector3d& position) {
  rule_ = RuleKind::Hold;
  hold_point_ = position;
  active_.reset();
}

void SetpointGenerator::brake(double now_s, const VehicleOdometry* odometry) {
  if (rule_ == RuleKind::Hold || rule_ == RuleKind::Brake) return;
  Kinematics from;
  double t0 = now_s;
  if (rule_ == RuleKind::Trajectory) {
    // Past its end a trajectory's clamped sample would pair the end point with a later time:
    // brake from the end state at the end time instead, which continues the curve exactly.
    t0 = std::min(now_s, active_->end_time());
    from = active_->sample(t0);
  } else if (rule_ == RuleKind::Takeoff) {
    from = takeoff_->sample(now_s);
  } else if (odometry) {
    if (rule_ == RuleKind::None) seed_yaw(odometry);
    from.position = odometry->position_enu;
    from.velocity = odometry->velocity_enu;
  } else {
    stop();  // nothing commanded and nothing known: no setpoint is better than an invented one
    return;
  }
  brake_.emplace(from.position, from.velocity, t0, config_.brake_deceleration_mps2);
  rule_ = RuleKind::Brake;
  active_.reset();
}

void SetpointGenerator::takeoff(const Eigen::Vector3d& from, double target_z_m, double now_s, double climb_rate_mps) {
  takeoff_.emplace(from, target_z_m, now_s, climb_rate_mps);
  rule_ = RuleKind::Takeoff;
  active_.reset();
}

void SetpointGenerator::offer(std::shared_ptr<const FlightTrajectory> trajectory) { pending_ = std::move(trajectory); }

std::optional<Kinematics> SetpointGenerator::commanded(double now_s) const {
  switch (rule_) {
    case RuleKind::None:
    case RuleKind::TrackVehicle: return std::nullopt;
    case RuleKind::Hold: {
      Kinematics k;
      k.position = hold_point_;
      return k;
    }
    case RuleKind::Brake: return brake_->sample(now_s);
    case RuleKind::Takeoff: return takeoff_->sample(now_s);
    case RuleKind::Trajectory: return active_->sample(now_s);
  }
  return std::nullopt;
}

void SetpointGenerator::seed_yaw(const VehicleOdometry* odometry) {
  if (config_.yaw.mode == YawMode::Fixed) {
    if (!yaw_.initialised()) yaw_.reset(config_.yaw.fixed_yaw_rad);
    return;
  }
  if (odometry) yaw_.reset(yaw_of(odometry->q_enu_flu));
}

void SetpointGenerator::try_switch(double now_s, const VehicleOdometry* odometry, Tick* tick) {
  std::optional<Kinematics> reference = commanded(now_s);
  if (!reference && odometry) {
    reference = Kinematics{};
    reference->position = odometry->position_enu;
    reference->velocity = odometry->velocity_enu;
  }
  const Kinematics next = pending_->sample(now_s);
  char why[200];
  if (!reference) {
    std::snprintf(why, sizeof why, "trajectory %u refused (jump): no commanded state or odometry to join it to",
                  pending_->id());
  } else {
    const double dp = (next.position - reference->position).norm();
    const double dv = (next.velocity - reference->velocity).norm();
    if (dp <= config_.max_jump_m && dv <= config_.max_velocity_jump_mps) {
      if (rule_ == RuleKind::None || rule_ == RuleKind::TrackVehicle) seed_yaw(odometry);
      active_ = std::move(pending_);
      pending_.reset();
      rule_ = RuleKind::Trajectory;
      tick->switched = true;
      return;
    }
    std::snprintf(why, sizeof why,
                  "trajectory %u refused (jump): at its start it is %.2f m / %.2f m/s from the current setpoint "
                  "(limits %.2f m, %.2f m/s)",
                  pending_->id(), dp, dv, config_.max_jump_m, config_.max_velocity_jump_mps);
  }
  tick->refused = why;
  pending_.reset();
}

YawTarget SetpointGenerator::yaw_target(double now_s, const Kinematics& k, const VehicleOdometry* odometry) const {
  if (config_.yaw.mode == YawMode::Fixed) return {config_.yaw.fixed_yaw_rad, 0.0};
  if (rule_ == RuleKind::Trajectory) {
    if (config_.yaw.mode == YawMode::Trajectory && active_->has_yaw())
      return {active_->yaw(now_s), active_->yaw_rate(now_s)};
    if (auto t = travel_yaw(k.velocity, k.acceleration, config_.yaw.min_speed_mps)) return *t;
  }
  if (rule_ == RuleKind::TrackVehicle && odometry) return {yaw_of(odometry->q_enu_flu), 0.0};
  return {yaw_.yaw(), 0.0};  // keep the heading
}

SetpointGenerator::Tick SetpointGenerator::advance(double now_s, const VehicleOdometry* odometry) {
  Tick tick;
  if (following_ && pending_ && pending_->start_time() <= now_s) try_switch(now_s, odometry, &tick);
  return tick;
}

SetpointGenerator::Tick SetpointGenerator::sample(double now_s, const VehicleOdometry* odometry) {
  Tick tick = advance(now_s, odometry);

  Setpoint s;
  s.stamp_s = now_s;
  Kinematics k;
  switch (rule_) {
    case RuleKind::None: return tick;
    case RuleKind::TrackVehicle:
      if (!odometry) return tick;
      k.position = odometry->position_enu;
      s.source = SetpointSource::Hold;
      yaw_.reset(yaw_of(odometry->q_enu_flu));
      break;
    case RuleKind::Hold:
      k.position = hold_point_;
      s.source = SetpointSource::Hold;
      break;
    case RuleKind::Brake:
      if (now_s >= brake_->stop_time()) {  // stopped: from now on a hold of the stop point
        rule_ = RuleKind::Hold;
        hold_point_ = brake_->stop_point();
        k.position = hold_point_;
        s.source = SetpointSource::Hold;
        break;
      }
      k = brake_->sample(now_s);
      s.source = SetpointSource::Brake;
      break;
    case RuleKind::Takeoff:
      k = takeoff_->sample(now_s);
      s.source = SetpointSource::Takeoff;
      break;
    case RuleKind::Trajectory:
      k = active_->sample(now_s);
      s.source = SetpointSource::Trajectory;
      s.trajectory_id = active_->id();
      break;
  }
  if (!yaw_.initialised()) {
    if (odometry) seed_yaw(odometry);
    else yaw_.reset(config_.yaw.mode == YawMode::Fixed ? config_.yaw.fixed_yaw_rad : 0.0);
  }
  const double dt = last_ ? std::clamp(now_s - last_->stamp_s, 0.0, 0.2) : 0.0;
  const YawTarget yaw = yaw_.step(yaw_target(now_s, k, odometry), dt);

  s.position = k.position;
  s.velocity = k.velocity;
  s.acceleration = k.acceleration;
  s.yaw_rad = yaw.yaw_rad;
  s.yaw_rate_radps = yaw.rate_radps;
  last_ = s;
  tick.setpoint = s;
  return tick;
}

}  // namespace kestrel::fc
