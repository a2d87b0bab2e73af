// Heading of the setpoint stream (ENU yaw, rad, from +x toward +y). The forward-looking depth
// camera should see where the vehicle goes, so by default the nose follows the direction of
// travel: yaw = atan2(vy, vx), with the analytic rate (vx ay - vy ax) / (vx^2 + vy^2); below
// min_speed_mps the heading is kept (the direction of a near-zero velocity is noise). Modes:
//   trajectory: the trajectory's yaw spline when it has one, else the direction of travel
//   travel:     the direction of travel
//   fixed:      fixed_yaw_rad
// Whatever the target, YawRateLimiter moves the commanded yaw toward it by at most
// max_rate_radps * dt per step along the shorter way round.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <optional>

namespace kestrel::fc {

enum class YawMode { Trajectory, Travel, Fixed };

struct YawConfig {
  YawMode mode = YawMode::Trajectory;
  double fixed_yaw_rad = 0.0;
  double max_rate_radps = 60.0 * (M_PI / 180.0);  // 60 deg/s
  double min_speed_mps = 0.3;
  void validate() const;  // throws std::invalid_argument naming the field
};

struct YawTarget {
  double yaw_rad = 0.0;
  double rate_radps = 0.0;
};

// The direction of travel of a horizontal velocity (and its rate from the acceleration), or
// nullopt below min_speed_mps.
std::optional<YawTarget> travel_yaw(const Eigen::Vector3d& velocity, const Eigen::Vector3d& acceleration,
                                    double min_speed_mps);

class YawRateLimiter {
 public:
  explicit YawRateLimiter(double max_rate_radps);
  void reset(double yaw_rad);
  bool initialised() const { return initialised_; }
  // Advances by dt_s toward target; returns the commanded yaw (wrapped) and its rate. The rate is
  // the target's feed-forward rate (clamped) while the target is reached, else +-max_rate.
  YawTarget step(const YawTarget& target, double dt_s);
  double yaw() const { return yaw_; }

 private:
  double max_rate_;
  double yaw_ = 0.0;
  bool initialised_ = false;
};

}  // namespace kestrel::fc
