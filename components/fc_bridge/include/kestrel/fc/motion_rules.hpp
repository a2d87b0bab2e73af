// The only setpoints the bridge sends that do not come from a planner trajectory: hold a point,
// brake to a stop, climb to a take-off altitude. Each is a closed-form function of time from a
// known start state (world ENU, metres, seconds on the system clock), so it is exact, cheap,
// and needs no odometry once started.
//
//   Brake from (p0, v0) at t0 with deceleration a > 0 along d = v0 / |v0|: stops after
//   T = |v0| / a at p0 + d |v0|^2 / (2a); p(t) = p0 + d (|v0| tau - a tau^2 / 2), v = d (|v0| - a tau),
//   acceleration -a d, tau = t - t0 in [0, T]; then holds the stop point (v = a = 0).
//   Take-off from p0 at t0 to height z1 at climb rate c: z = z0 + c tau until z1, then holds.
#pragma once

#include <Eigen/Core>

namespace kestrel::fc {

// Position (m), velocity (m/s) and acceleration (m/s^2), world ENU.
struct Kinematics {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
  Eigen::Vector3d acceleration = Eigen::Vector3d::Zero();
};

class BrakeRule {
 public:
  // Throws std::invalid_argument unless deceleration_mps2 > 0 and the state is finite.
  BrakeRule(const Eigen::Vector3d& position, const Eigen::Vector3d& velocity, double start_time_s,
            double deceleration_mps2);
  Kinematics sample(double t_s) const;
  double stop_time() const { return start_time_s_ + stop_duration_s_; }
  const Eigen::Vector3d& stop_point() const { return stop_point_; }

 private:
  Eigen::Vector3d p0_, direction_, stop_point_;
  double speed_, start_time_s_, deceleration_, stop_duration_s_;
};

// Where a vehicle at position with velocity would come to rest braking at deceleration_mps2.
Eigen::Vector3d brake_stop_point(const Eigen::Vector3d& position, const Eigen::Vector3d& velocity,
                                 double deceleration_mps2);

class TakeoffRule {
 public:
  // Throws std::invalid_argument unless climb_rate_mps > 0 and target_z_m > start z.
  TakeoffRule(const Eigen::Vector3d& start_position, double target_z_m, double start_time_s, double climb_rate_mps);
  Kinematics sample(double t_s) const;
  double end_time() const { return end_time_s_; }
  Eigen::Vector3d target() const { return {p0_.x(), p0_.y(), target_z_}; }

 private:
  Eigen::Vector3d p0_;
  double target_z_, start_time_s_, climb_rate_, end_time_s_;
};

}  // namespace kestrel::fc
