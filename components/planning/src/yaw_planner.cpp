#include "kestrel/planning/yaw_planner.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace kestrel::planning {

void YawConfig::validate() const {
  if (!(max_rate_radps > 0.0)) throw std::invalid_argument("YawConfig.max_rate_radps: must be positive");
  if (!(min_speed_mps >= 0.0)) throw std::invalid_argument("YawConfig.min_speed_mps: must be >= 0");
  if (!(turn_first_rad >= 0.0 && turn_first_rad <= M_PI))
    throw std::invalid_argument("YawConfig.turn_first_rad: must be in [0, pi]");
}

std::vector<double> turn_yaw_control_points(double yaw0, double rate0, double target, double max_rate, double dt) {
  if (!std::isfinite(yaw0)) yaw0 = 0.0;
  if (!std::isfinite(rate0)) rate0 = 0.0;
  const double delta = std::remainder(target - yaw0, 2.0 * M_PI);  // the shorter way, in [-pi, pi]
  const int k = std::max(1, static_cast<int>(std::ceil(std::abs(delta) / (max_rate * dt) - 1e-9)));
  std::vector<double> y = {yaw0 - rate0 * dt, yaw0, yaw0 + rate0 * dt};
  for (int j = 1; j <= k; ++j) y.push_back(yaw0 + delta * j / k);
  y.push_back(yaw0 + delta);
  y.push_back(yaw0 + delta);
  return y;
}

std::vector<double> yaw_control_points(const UniformBspline& position, double yaw0, double rate0,
                                       const YawConfig& cfg) {
  const int n = position.num_control_points();
  const double dt = position.knot_span();
  if (!std::isfinite(yaw0)) yaw0 = 0.0;
  if (!std::isfinite(rate0)) rate0 = 0.0;
  std::vector<double> y(n, yaw0);
  // Same boundary relations as the position (zero yaw acceleration): y1 = yaw0, y0/y2 = yaw0 -/+ rate dt.
  y[1] = yaw0;
  y[0] = yaw0 - rate0 * dt;
  if (n > 2) y[2] = yaw0 + rate0 * dt;
  const double step_max = cfg.max_rate_radps * dt;
  for (int i = 3; i < n; ++i) {
    const double t = std::clamp(position.control_point_time(i), position.start_time(), position.end_time());
    const Eigen::Vector3d v = position.velocity(t);
    double target = y[i - 1];
    if (v.head<2>().norm() >= cfg.min_speed_mps) {
      target = std::atan2(v.y(), v.x());
      target += 2.0 * M_PI * std::round((y[i - 1] - target) / (2.0 * M_PI));  // nearest turn
    }
    y[i] = y[i - 1] + std::clamp(target - y[i - 1], -step_max, step_max);
  }
  return y;
}

}  // namespace kestrel::planning
