// The terms of the B-spline objective J = J_s + λ_f J_f + λ_c J_c + λ_d J_d (paper §IV-B,
// eqs. 5-10), each with its analytic gradient. q are all N control points of a uniform cubic
// B-spline with knot span dt; each function returns the term's value and adds weight * dJ/dQ_i
// to (*grad)[i] (grad has N entries; nullptr skips the gradient). g(x) = max(x, 0)^3.
//
//   J_s = Σ_i |A_i|^2 + Σ_i |J_i|^2   (A_i, J_i: acceleration and jerk control points, eq. 4)
//   J_f = Σ_i g(|V_i|^2 - v_m^2) + Σ_i g(|A_i|^2 - a_m^2)
//   J_c = Σ_i Σ_j g((Q_i - p_ij) · v_ij)        anchor point p_ij, unit vector v_ij into the obstacle
//   J_d = Σ_i Σ_j g(1 - x_ij^T Θ_j x_ij),  x_ij = Q_i - c_j(t_i)
// For J_d the caller supplies, per pair, the obstacle centre at the control point's time t_i
// (its Greville abscissa, see UniformBspline::control_point_time) — the paper's
// p_j + i Δt v_j is this with t_i measured approximately; see bspline_optimizer.hpp.
#pragma once

#include <Eigen/Core>
#include <vector>

namespace kestrel::planning {

inline double penalty_g(double x) { return x > 0.0 ? x * x * x : 0.0; }
inline double penalty_g_derivative(double x) { return x > 0.0 ? 3.0 * x * x : 0.0; }

using ControlPoints = std::vector<Eigen::Vector3d>;

double smoothness_cost(const ControlPoints& q, double dt, ControlPoints* grad, double weight = 1.0);

double feasibility_cost(const ControlPoints& q, double dt, double max_velocity_mps, double max_acceleration_mps2,
                        ControlPoints* grad, double weight = 1.0);

struct Anchor {
  int index;                  // control point
  Eigen::Vector3d point;      // p_ij: on the obstacle surface, moved out by the clearance
  Eigen::Vector3d direction;  // v_ij: unit, pointing into the obstacle
};
double static_cost(const ControlPoints& q, const std::vector<Anchor>& anchors, ControlPoints* grad,
                   double weight = 1.0);

struct DynamicPair {
  int index;               // control point i
  Eigen::Vector3d center;  // c_j(t_i)
  Eigen::Matrix3d theta;   // Θ_j
};
double dynamic_cost(const ControlPoints& q, const std::vector<DynamicPair>& pairs, ControlPoints* grad,
                    double weight = 1.0);

}  // namespace kestrel::planning
