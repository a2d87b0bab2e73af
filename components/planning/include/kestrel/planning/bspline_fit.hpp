// From the searched path to the initial uniform cubic B-spline (paper §IV-B, "we reparameterize
// the searching result ... to B-spline as the initial guess").
//
// With N control points over a path of duration T the knot span is dt = T / (N - 3) (fewer
// points when that would be shorter than min_knot_span_s; never fewer than 7). The first three
// control points are fixed by the start state and the last three by the end state, exactly:
//   Q1 = p - a dt^2 / 6,  Q0 = Q1 - v dt + a dt^2 / 2,  Q2 = Q1 + v dt + a dt^2 / 2
// gives position p, velocity v and acceleration a at the curve's end (cubic B-spline end
// relations). The others are the least-squares fit of the curve's knot points
// (Q_k + 4 Q_{k+1} + Q_{k+2}) / 6 to the path sampled at the knots.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "kestrel/planning/kinodynamic_path.hpp"

namespace kestrel::planning {

struct BoundaryState {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
  Eigen::Vector3d acceleration = Eigen::Vector3d::Zero();
};

// The three cubic control points that put the curve at `state` at their middle knot.
void boundary_control_points(const BoundaryState& state, double knot_span_s, Eigen::Vector3d* q0,
                             Eigen::Vector3d* q1, Eigen::Vector3d* q2);

struct FittedBspline {
  std::vector<Eigen::Vector3d> control_points;
  double knot_span_s = 0.0;
};

// Throws std::invalid_argument for a path shorter than 1 ms or num_control_points < 7.
FittedBspline fit_path(const KinodynamicPath& path, const BoundaryState& start, int num_control_points,
                       double min_knot_span_s);

// The same from positions already sampled at the knots 0, dt, ..., (N - 3) dt (N - 2 of them),
// with the boundary states given.
std::vector<Eigen::Vector3d> fit_knot_points(const std::vector<Eigen::Vector3d>& knot_points,
                                             const BoundaryState& start, const BoundaryState& end,
                                             double knot_span_s);

}  // namespace kestrel::planning
