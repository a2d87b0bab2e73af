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

Trajectory brake_trajectory(const BoundaryState& s, double start_time_s, double decel) {
  if (!(decel > 0.0)) throw std::invalid_argument("brake_trajectory: deceleration must be positive");
  const double speed = s.velocity.norm();
  if (speed < 0.05 && s.acceleration.norm() < 0.05) return hold_trajectory(s.position, start_time_s);
  // Stopping time of the constant deceleration, plus room for the spline to absorb the jump
  // from the current acceleration.
  const double t_stop = speed / decel;
  const double total = std::max(0.6, 1.5 * t_stop + 0.3);
  const int n = 12;
  const double dt = total / (n - 3);
  const Eigen::Vector3d dir = speed > 1e-9 ? Eigen::Vector3d(s.velocity / speed) : Eigen::Vector3d::Zero();
  // Knot points of the reference: decelerate at `decel` to rest, then stay.
  const double stop_dist = speed * t_stop - 0.5 * decel * t_stop * t_stop;
  std::vector<Eigen::Vector3d> knots(n - 2);
  for (int k = 0; k < n - 2; ++k) {
    const double t = std::min(k * dt, t_stop);
    knots[k] = s.position + dir * (speed * t - 0.5 * decel * t * t);
  }
  BoundaryState end;
  end.position = s.position + dir * stop_dist;
  Trajectory out;
  out.start_time_s = start_time_s;
  out.degree = 3;
  out.knot_span_s = dt;
  out.control_points = fit_knot_points(knots, s, end, dt);
  return out;
}

namespace {

// A manoeuvre of constant acceleration `push` for push_s, then `decel` against the velocity
// until rest; returns positions at the knots 0, dt, ... (n - 3) dt and the stop state.
struct Manoeuvre {
  Eigen::Vector3d push;
  double push_s;
};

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

Trajectory fit_manoeuvre(const BoundaryState& s, const Manoeuvre& m, double decel, double start_time_s) {
  const double total = std::max(0.6, manoeuvre_duration(s, m, decel) + 0.3);
  const int n = 14;
  const double dt = total / (n - 3);
  std::vector<Eigen::Vector3d> knots(n - 2);
  Eigen::Vector3d p, v;
  for (int k = 0; k < n - 2; ++k) {
    simulate(s, m, decel, k * dt, &p, &v);
    knots[k] = p;
  }
  BoundaryState end;
  simulate(s, m, decel, 1e3, &end.position, &end.velocity);
  end.velocity.setZero();
  Trajectory out;
  out.start_time_s = start_time_s;
  out.degree = 3;
  out.knot_span_s = dt;
  out.control_points = fit_knot_points(knots, s, end, dt);
  return out;
}

}  // namespace

Trajectory evasive_brake_trajectory(const BoundaryState& s, double start_time_s, double decel,
                                    const mapping::LocalGrid* grid, const PredictedObstacles& obstacles,
                                    const TrajectoryCheckConfig& band, double max_speed_mps, double push_s) {
  if (!(decel > 0.0)) throw std::invalid_argument("evasive_brake_trajectory: deceleration must be positive");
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
    if (m.push_s > 0.0 && v_end.norm() > std::max(max_speed_mps, s.velocity.norm()) + 1e-9) continue;
    // (A push that reaches the speed limit sooner is covered by the shorter pushes.)
    const Trajectory t = fit_manoeuvre(s, m, decel, start_time_s);
    const UniformBspline b = t.position_spline();
    double score = std::numeric_limits<double>::infinity();
    for (double dt = 0.0; dt <= 2.5 + 1e-9 && score > -std::numeric_limits<double>::infinity(); dt += 0.02) {
      const double ts = start_time_s + dt;
      const Eigen::Vector3d p = b.position(ts);
      if (!band.inside_box(p) || (grid && grid->inflated(p))) {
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
