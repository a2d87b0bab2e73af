#include "kestrel/fc/yaw.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "kestrel/fc/angles.hpp"

namespace kestrel::fc {

void YawConfig::validate() const {
  if (!std::isfinite(fixed_yaw_rad)) throw std::invalid_argument("yaw: fixed_yaw_rad must be finite");
  if (!(max_rate_radps > 0.0 && max_rate_radps <= 20.0))
    throw std::invalid_argument("yaw: max_rate_radps must be in (0, 20]");
  if (!(min_speed_mps >= 0.0 && min_speed_mps <= 10.0))
    throw std::invalid_argument("yaw: min_speed_mps must be in [0, 10]");
}

std::optional<YawTarget> travel_yaw(const Eigen::Vector3d& v, const Eigen::Vector3d& a, double min_speed_mps) {
  const double speed_sq = v.x() * v.x() + v.y() * v.y();
  if (speed_sq < min_speed_mps * min_speed_mps || speed_sq <= 1e-12) return std::nullopt;
  YawTarget t;
  t.yaw_rad = std::atan2(v.y(), v.x());
  t.rate_radps = (v.x() * a.y() - v.y() * a.x()) / speed_sq;
  return t;
}

YawRateLimiter::YawRateLimiter(double max_rate_radps) : max_rate_(max_rate_radps) {
  if (!(max_rate_radps > 0.0)) throw std::invalid_argument("yaw limiter: max rate must be positive");
}

void YawRateLimiter::reset(double yaw_rad) {
  yaw_ = wrap_angle(yaw_rad);
  initialised_ = true;
}

YawTarget YawRateLimiter::step(const YawTarget& target, double dt_s) {
  if (!initialised_) reset(target.yaw_rad);
  const double error = wrap_angle(target.yaw_rad - yaw_);
  const double max_step = max_rate_ * std::max(0.0, dt_s);
  YawTarget out;
  if (std::abs(error) <= max_step) {
    yaw_ = wrap_angle(target.yaw_rad);
    out.rate_radps = std::clamp(target.rate_radps, -max_rate_, max_rate_);
  } else {
    const double sign = error > 0.0 ? 1.0 : -1.0;
    yaw_ = wrap_angle(yaw_ + sign * max_step);
    out.rate_radps = sign * max_rate_;
  }
  out.yaw_rad = yaw_;
  return out;
}

}  // namespace kestrel::fc
