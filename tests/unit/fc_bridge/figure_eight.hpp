// A figure-eight B-spline trajectory (the tracking scenario), built with the planner
// library's own fit: the lemniscate of Gerono p(th) = c + (A sin th, (A/2) sin 2th, 0) flown with
// a phase rate that rises smoothly from rest to its cruise value, holds it for the laps and falls
// back to rest at the centre. The peak speed is A sqrt(2) times the cruise phase rate (at the
// crossing point), so peak_speed_mps fixes it. Knot points every knot_span_s are fitted with
// planning::fit_knot_points, ends at rest: the last control points equal, so it ends at rest.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <vector>

#include "kestrel/planning/bspline_fit.hpp"
#include "kestrel/trajectory/trajectory.hpp"

namespace kestrel::fc::test {

struct FigureEight {
  Eigen::Vector3d centre_m = Eigen::Vector3d(0, 0, 1.5);
  double amplitude_m = 1.5;    // A: the lobes reach x = +-A, y = +-A/2
  double peak_speed_mps = 1.5;
  double laps = 2.0;
  double ramp_s = 3.0;          // phase-rate ramps at both ends (raised cosine)
  double knot_span_s = 0.1;

  double cruise_rate() const { return peak_speed_mps / (amplitude_m * std::sqrt(2.0)); }
  // Phase th(t), t from the start: ramp up, cruise, ramp down; returns also the duration.
  double duration_s() const { return 2.0 * M_PI * laps / cruise_rate() + ramp_s; }
  double phase(double t) const {
    const double w = cruise_rate(), T = duration_s(), r = ramp_s;
    // Integral of w * s(t) where s ramps 0 -> 1 over [0, r] as (1 - cos(pi t / r)) / 2.
    auto ramp_integral = [&](double tau) { return w * (tau / 2 - r / (2 * M_PI) * std::sin(M_PI * tau / r)); };
    if (t <= 0) return 0.0;
    if (t < r) return ramp_integral(t);
    if (t <= T - r) return ramp_integral(r) + w * (t - r);
    if (t < T) return ramp_integral(r) + w * (T - 2 * r) + (ramp_integral(r) - ramp_integral(T - t));
    return 2.0 * M_PI * laps;
  }
  Eigen::Vector3d position(double t) const {
    const double th = phase(t);
    return centre_m + Eigen::Vector3d(amplitude_m * std::sin(th), 0.5 * amplitude_m * std::sin(2 * th), 0.0);
  }

  trajectory::Trajectory trajectory(std::uint32_t id, double start_time_s) const {
    const int spans = static_cast<int>(std::ceil(duration_s() / knot_span_s));
    std::vector<Eigen::Vector3d> knots;
    for (int i = 0; i <= spans; ++i) knots.push_back(position(i * knot_span_s));
    planning::BoundaryState rest_start, rest_end;
    rest_start.position = knots.front();
    rest_end.position = knots.back();
    trajectory::Trajectory t;
    t.trajectory_id = id;
    t.start_time_s = start_time_s;
    t.degree = 3;
    t.knot_span_s = knot_span_s;
    t.control_points = planning::fit_knot_points(knots, rest_start, rest_end, knot_span_s);
    return t;
  }
};

}  // namespace kestrel::fc::test
