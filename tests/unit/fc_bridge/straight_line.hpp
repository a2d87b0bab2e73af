// A straight-line B-spline trajectory for the failsafe scenarios, fitted with the planner
// library: from rest at `from` along `direction`, accelerating at accel_mps2 to speed_mps, then
// either braking to rest at distance_m (end_at_rest) or still cruising at its end (a receding-
// horizon piece whose successor never comes).
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <vector>

#include "kestrel/planning/bspline_fit.hpp"
#include "kestrel/trajectory/trajectory.hpp"

namespace kestrel::fc::test {

struct StraightLine {
  Eigen::Vector3d from = Eigen::Vector3d(0, 0, 1.5);
  Eigen::Vector3d direction = Eigen::Vector3d::UnitX();
  double speed_mps = 1.0;
  double accel_mps2 = 1.5;
  double distance_m = 3.0;
  bool end_at_rest = true;
  double knot_span_s = 0.1;

  // Distance along the line at time t (trapezoid, or ramp then cruise).
  double s(double t) const {
    const double ta = speed_mps / accel_mps2, da = 0.5 * accel_mps2 * ta * ta;
    const double cruise = end_at_rest ? (distance_m - 2 * da) / speed_mps : (distance_m - da) / speed_mps;
    if (t <= 0) return 0.0;
    if (t < ta) return 0.5 * accel_mps2 * t * t;
    if (t < ta + cruise || !end_at_rest) return da + speed_mps * (t - ta);
    const double td = std::min(t - ta - cruise, ta);
    return da + speed_mps * cruise + speed_mps * td - 0.5 * accel_mps2 * td * td;
  }
  double duration_s() const {
    const double ta = speed_mps / accel_mps2, da = 0.5 * accel_mps2 * ta * ta;
    return end_at_rest ? 2 * ta + (distance_m - 2 * da) / speed_mps : ta + (distance_m - da) / speed_mps;
  }

  trajectory::Trajectory trajectory(std::uint32_t id, double start_time_s) const {
    const Eigen::Vector3d d = direction.normalized();
    const int spans = static_cast<int>(std::ceil(duration_s() / knot_span_s));
    std::vector<Eigen::Vector3d> knots;
    for (int i = 0; i <= spans; ++i) knots.push_back(from + d * s(i * knot_span_s));
    planning::BoundaryState start, end;
    start.position = knots.front();
    end.position = knots.back();
    if (!end_at_rest) end.velocity = d * speed_mps;
    trajectory::Trajectory t;
    t.trajectory_id = id;
    t.start_time_s = start_time_s;
    t.knot_span_s = knot_span_s;
    t.control_points = planning::fit_knot_points(knots, start, end, knot_span_s);
    return t;
  }
};

}  // namespace kestrel::fc::test
