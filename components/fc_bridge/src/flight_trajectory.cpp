#include "kestrel/fc/flight_trajectory.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace kestrel::fc {
namespace {

std::string fmt(const char* format, double a, double b = 0.0) {
  char buf[160];
  std::snprintf(buf, sizeof buf, format, a, b);
  return buf;
}

TrajectoryCheck refuse(const trajectory::Trajectory& t, TrajectoryRefusal r, const std::string& why) {
  TrajectoryCheck c;
  c.refusal = r;
  c.message = "trajectory " + std::to_string(t.trajectory_id) + " refused (" + to_string(r) + "): " + why;
  return c;
}

}  // namespace

void TrajectoryLimits::validate() const {
  auto positive = [](double v, const char* name) {
    if (!(v > 0.0) || !std::isfinite(v)) throw std::invalid_argument(std::string("trajectory: ") + name + " must be positive");
  };
  positive(max_start_age_s, "max_start_age_s");
  positive(max_start_lead_s, "max_start_lead_s");
  positive(max_duration_s, "max_duration_s");
  positive(max_velocity_mps, "max_velocity_mps");
  positive(max_acceleration_mps2, "max_acceleration_mps2");
  positive(rest_speed_mps, "rest_speed_mps");
}

const char* to_string(TrajectoryRefusal r) {
  switch (r) {
    case TrajectoryRefusal::None: return "none";
    case TrajectoryRefusal::NonFinite: return "non-finite";
    case TrajectoryRefusal::BadShape: return "bad-shape";
    case TrajectoryRefusal::TooOld: return "too-old";
    case TrajectoryRefusal::TooEarly: return "too-early";
    case TrajectoryRefusal::TooLong: return "too-long";
    case TrajectoryRefusal::TooFast: return "too-fast";
    case TrajectoryRefusal::OutsideFence: return "outside-fence";
    case TrajectoryRefusal::Jump: return "jump";
  }
  return "?";
}

Kinematics FlightTrajectory::sample(double t) const {
  Kinematics k;
  k.position = position_.position(t);
  // Clamped semantics would give the end's derivatives after the end; a trajectory that does not
  // end at rest is never sampled past its end (the bridge brakes), so this is exact where used.
  k.velocity = position_.velocity(t);
  k.acceleration = position_.acceleration(t);
  return k;
}

double FlightTrajectory::yaw(double t) const { return yaw_ ? yaw_->evaluate(t, 0) : 0.0; }
double FlightTrajectory::yaw_rate(double t) const {
  if (!yaw_ || t < start_time() || t > end_time()) return 0.0;
  return yaw_->evaluate(t, 1);
}

TrajectoryCheck check_trajectory(const trajectory::Trajectory& t, double received_s, const TrajectoryLimits& limits,
                                 const Geofence& fence) {
  using R = TrajectoryRefusal;
  if (!std::isfinite(t.start_time_s) || !std::isfinite(t.knot_span_s)) return refuse(t, R::NonFinite, "start time or knot span is not finite");
  for (std::size_t i = 0; i < t.control_points.size(); ++i)
    if (!t.control_points[i].allFinite()) return refuse(t, R::NonFinite, "control point " + std::to_string(i) + " is not finite");
  for (std::size_t i = 0; i < t.yaw_control_points.size(); ++i)
    if (!std::isfinite(t.yaw_control_points[i])) return refuse(t, R::NonFinite, "yaw control point " + std::to_string(i) + " is not finite");
  if (t.degree < 1 || t.degree > 7) return refuse(t, R::BadShape, "degree " + std::to_string(t.degree) + " is outside [1, 7]");
  if (!(t.knot_span_s > 0.0)) return refuse(t, R::BadShape, "knot span must be positive");
  if (t.control_points.size() < static_cast<std::size_t>(t.degree) + 1)
    return refuse(t, R::BadShape, std::to_string(t.control_points.size()) + " control points, degree " +
                                      std::to_string(t.degree) + " needs at least " + std::to_string(t.degree + 1));
  if (!t.yaw_control_points.empty() && t.yaw_control_points.size() != t.control_points.size())
    return refuse(t, R::BadShape, "yaw control points (" + std::to_string(t.yaw_control_points.size()) +
                                      ") must be as many as position control points (" +
                                      std::to_string(t.control_points.size()) + ")");

  const double duration = t.end_time_s() - t.start_time_s;
  if (duration > limits.max_duration_s) return refuse(t, R::TooLong, fmt("lasts %.1f s > %.1f s", duration, limits.max_duration_s));
  if (t.end_time_s() <= received_s) return refuse(t, R::TooOld, fmt("ended %.3f s before it arrived", received_s - t.end_time_s()));
  if (t.start_time_s < received_s - limits.max_start_age_s)
    return refuse(t, R::TooOld, fmt("starts %.3f s before its arrival (limit %.3f s)", received_s - t.start_time_s, limits.max_start_age_s));
  if (t.start_time_s > received_s + limits.max_start_lead_s)
    return refuse(t, R::TooEarly, fmt("starts %.3f s after its arrival (limit %.3f s)", t.start_time_s - received_s, limits.max_start_lead_s));

  // Everything below can no longer throw: shape and values are checked.
  trajectory::UniformBspline position(t.control_points, t.degree, t.knot_span_s, t.start_time_s);
  std::optional<trajectory::ScalarBspline> yaw;
  if (!t.yaw_control_points.empty()) yaw.emplace(t.yaw_control_points, t.degree, t.knot_span_s, t.start_time_s);

  const auto& v = position.derivative_control_points(1);
  for (std::size_t i = 0; i < v.size(); ++i)
    if (v[i].norm() > limits.max_velocity_mps)
      return refuse(t, R::TooFast, "velocity control point " + std::to_string(i) +
                                       fmt(" is %.2f m/s > %.2f", v[i].norm(), limits.max_velocity_mps));
  if (t.degree >= 2) {
    const auto& a = position.derivative_control_points(2);
    for (std::size_t i = 0; i < a.size(); ++i)
      if (a[i].norm() > limits.max_acceleration_mps2)
        return refuse(t, R::TooFast, "acceleration control point " + std::to_string(i) +
                                         fmt(" is %.2f m/s^2 > %.2f", a[i].norm(), limits.max_acceleration_mps2));
  }
  for (std::size_t i = 0; i < t.control_points.size(); ++i)
    if (!fence.contains(t.control_points[i]))
      return refuse(t, R::OutsideFence, "control point " + std::to_string(i) + " is outside the geofence");

  const bool at_rest = position.velocity(position.end_time()).norm() <= limits.rest_speed_mps;
  TrajectoryCheck c;
  c.trajectory.reset(new FlightTrajectory(t.trajectory_id, std::move(position), std::move(yaw), received_s, at_rest));
  return c;
}

}  // namespace kestrel::fc
