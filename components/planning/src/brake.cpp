#include "kestrel/planning/brake.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

namespace kestrel::planning {

Trajectory hold_trajectory(const Eigen::Vector3d& position, double start_time_s) {
  Trajectory t;
  t.start_time_s = start_time_s;
  t.degree = 3;
  t.knot_span_s = 0.1;
  t.control_points.assign(7, position);
  return t;
}

namespace {

// A manoeuvre of acceleration `push` for push_s, then `decel` against the velocity until rest.
struct Manoeuvre {
  Eigen::Vector3d push;
  double push_s;
};

// Ramps tried, shortest first (brake.hpp): the reference's acceleration turns from the current
// one (and from a push to its brake) linearly over this long.
constexpr double kRampsS[] = {0.0, 0.05, 0.1, 0.15, 0.25, 0.4};
constexpr double kStepS = 0.002;

// Integrates the manoeuvre from s and samples it at t = 0, dt, ..., (count - 1) dt; *rest is
// where it comes to rest.
void reference_knots(const BoundaryState& s, const Manoeuvre& m, double decel, double ramp_s, double dt, int count,
                     std::vector<Eigen::Vector3d>* knots, Eigen::Vector3d* rest) {
  knots->assign(count, s.position);
  Eigen::Vector3d p = s.position, v = s.velocity, a_from = s.acceleration, a = s.acceleration;
  bool braking = !(m.push_s > 0.0), stopped = false;
  double t = 0.0, t_phase = 0.0;
  int next = 1;
  while ((next < count || !stopped) && t < 30.0) {
    if (!braking && t >= m.push_s - 1e-12) {
      braking = true;
      a_from = a;
      t_phase = t;
    }
    double h = kStepS;
    if (next < count) h = std::min(h, next * dt - t);
    if (!braking) h = std::min(h, m.push_s - t);
    h = std::max(h, 1e-9);
    if (!stopped) {
      const double speed = v.norm();
      const Eigen::Vector3d target =
          !braking ? m.push : speed > 1e-9 ? Eigen::Vector3d(-decel * v / speed) : Eigen::Vector3d::Zero();
      const double w = ramp_s > 0.0 ? std::min((t - t_phase) / ramp_s, 1.0) : 1.0;
      a = a_from + w * (target - a_from);
      const Eigen::Vector3d v_next = v + a * h;
      if (braking && w >= 1.0 && (v_next.dot(v) <= 0.0 || v_next.norm() < 1e-6)) {
        // Comes to rest within the step: stop where constant deceleration stops.
        p += v * (speed / (2.0 * decel));
        v.setZero();
        a.setZero();
        stopped = true;
      } else {
        p += 0.5 * (v + v_next) * h;
        v = v_next;
      }
    }
    t += h;
    while (next < count && t >= next * dt - 1e-9) (*knots)[next++] = p;
  }
  *rest = p;
}

// Position and velocity at t of the same manoeuvre without the ramp (closed form): durations and
// the speed filter.
void simulate(const BoundaryState& s, const Manoeuvre& m, double decel, double t, Eigen::Vector3d* p,
              Eigen::Vector3d* v) {
  const double tp = std::min(t, m.push_s);
  Eigen::Vector3d p1 = s.position + s.velocity * tp + 0.5 * m.push * tp * tp;
  Eigen::Vector3d v1 = s.velocity + m.push * tp;
  if (t <= m.push_s) {
    *p = p1;
    *v = v1;
    return;
  }
  const double speed = v1.norm();
  const double t_stop = speed / decel;
  const double tb = std::min(t - m.push_s, t_stop);
  const Eigen::Vector3d dir = speed > 1e-9 ? Eigen::Vector3d(v1 / speed) : Eigen::Vector3d::Zero();
  *p = p1 + dir * (speed * tb - 0.5 * decel * tb * tb);
  *v = dir * std::max(0.0, speed - decel * tb);
}

double manoeuvre_duration(const BoundaryState& s, const Manoeuvre& m, double decel) {
  Eigen::Vector3d p, v;
  simulate(s, m, decel, m.push_s, &p, &v);
  return m.push_s + v.norm() / decel;
}

// The fit with the shortest ramp whose acceleration control points stay within the limit (the
// longest ramp when none does). `total` is the duration without a ramp; each ramp adds its own.
Trajectory fit_reference(const BoundaryState& s, const Manoeuvre& m, double decel, double start_time_s, double total,
                         int n, double max_control_accel) {
  Trajectory out;
  for (double ramp : kRampsS) {
    const double dt = (total + ramp) / (n - 3);
    std::vector<Eigen::Vector3d> knots;
    BoundaryState end;
    reference_knots(s, m, decel, ramp, dt, n - 2, &knots, &end.position);
    out.start_time_s = start_time_s;
    out.degree = 3;
    out.knot_span_s = dt;
    out.control_points = fit_knot_points(knots, s, end, dt);
    if (max_control_acceleration(out) <= max_control_accel) break;
  }
  return out;
}

Trajectory fit_manoeuvre(const BoundaryState& s, const Manoeuvre& m, double decel, double start_time_s,
                         double max_control_accel) {
  const double total = std::max(0.6, manoeuvre_duration(s, m, decel) + 0.3);
  return fit_reference(s, m, decel, start_time_s, total, 14, max_control_accel);
}

}  // namespace

double max_control_acceleration(const Trajectory& t) {
  const double dt2 = t.knot_span_s * t.knot_span_s;
  double worst = 0.0;
  for (std::size_t i = 0; i + 2 < t.control_points.size(); ++i)
    worst = std::max(worst, (t.control_points[i] - 2.0 * t.control_points[i + 1] + t.control_points[i + 2]).norm() / dt2);
  return worst;
}

Trajectory brake_trajectory(const BoundaryState& s, double start_time_s, const BrakeLimits& limits) {
  const double decel = limits.deceleration_mps2;
  if (!(decel > 0.0)) throw std::invalid_argument("brake_trajectory: deceleration must be positive");
  const double speed = s.velocity.norm();
  if (speed < 0.05 && s.acceleration.norm() < 0.05) return hold_trajectory(s.position, start_time_s);
  // Stopping time of the constant deceleration, plus room for the spline to absorb the jump
  // from the current acceleration.
  const double t_stop = speed / decel;
  const double total = std::max(0.6, 1.5 * t_stop + 0.3);
  return fit_reference(s, Manoeuvre{Eigen::Vector3d::Zero(), 0.0}, decel, start_time_s, total, 12,
                       limits.max_control_acceleration_mps2);
}

Trajectory evasive_brake_trajectory(const BoundaryState& s, double start_time_s, const BrakeOptions& o) {
  const double decel = o.limits.deceleration_mps2;
  if (!(decel > 0.0)) throw std::invalid_argument("evasive_brake_trajectory: deceleration must be positive");
  static const PredictedObstacles kNone;
  const PredictedObstacles& obstacles = o.obstacles ? *o.obstacles : kNone;
  const double push_s = o.push_s;
  std::vector<Manoeuvre> candidates;
  candidates.push_back({Eigen::Vector3d::Zero(), 0.0});  // the straight brake
  for (double push : {0.5 * push_s, push_s, 2.0 * push_s}) {
    for (int k = 0; k < 16; ++k) {
      const double a = 2.0 * M_PI * k / 16.0;
      candidates.push_back({decel * Eigen::Vector3d(std::cos(a), std::sin(a), 0.0), push});
    }
    candidates.push_back({decel * Eigen::Vector3d::UnitZ(), push});
    candidates.push_back({-decel * Eigen::Vector3d::UnitZ(), push});
  }
  double best_score = -std::numeric_limits<double>::infinity();
  Trajectory best;
  bool have = false;
  for (const Manoeuvre& m : candidates) {
    // A push may not speed the vehicle up beyond what it has or max_speed_mps.
    Eigen::Vector3d p_end, v_end;
    simulate(s, m, decel, m.push_s, &p_end, &v_end);
    if (m.push_s > 0.0 && v_end.norm() > std::max(o.max_speed_mps, s.velocity.norm()) + 1e-9) continue;
    // (A push that reaches the speed limit sooner is covered by the shorter pushes.)
    const Trajectory t = fit_manoeuvre(s, m, decel, start_time_s, o.limits.max_control_acceleration_mps2);
    const UniformBspline b = t.position_spline();
    double score = std::numeric_limits<double>::infinity();
    for (double dt = 0.0; dt <= 2.5 + 1e-9 && score > -std::numeric_limits<double>::infinity(); dt += 0.02) {
      const double ts = start_time_s + dt;
      const Eigen::Vector3d p = b.position(ts);
      if (!o.band.inside_box(p) || (o.grid && o.grid->inflated(p))) {
        score = -std::numeric_limits<double>::infinity();
        break;
      }
      if (ts > obstacles.horizon_end()) continue;
      for (std::size_t j = 0; j < obstacles.size(); ++j) score = std::min(score, obstacles.mahalanobis_sq(j, p, ts));
    }
    // The straight brake wins ties (and is kept whenever nothing is near).
    if (!have || score > best_score + 1e-9) {
      best_score = score;
      best = t;
      have = true;
    }
    if (obstacles.empty() && have) break;
  }
  return best;
}

}  // namespace kestrel::planning
