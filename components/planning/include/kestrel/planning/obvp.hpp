// The closed-form optimal boundary value problem of the double integrator (paper §IV-A, after
// Fast-Planner): p'' = u from (p0, v0) to (p1, v1) minimising J = ∫_0^T |u|^2 dt + rho T.
// For a fixed T the optimal p(t) is the cubic through both states and
//   ∫|u|^2 = 12 |dp|^2 / T^3 - 12 dp·(v0 + v1) / T^2 + 4 (|v0|^2 + v0·v1 + |v1|^2) / T,  dp = p1 - p0;
// the best T is a positive root of rho T^4 - 4 c1 T^2 + 24 c2 T - 36 c3 = 0 (dJ/dT = 0), solved
// in closed form (Ferrari). The kinodynamic search uses J(T*) as its heuristic and the cubic
// as its analytic expansion ("shot") to the goal. Units: m, m/s, s.
#pragma once

#include <Eigen/Core>

namespace kestrel::planning {

struct ObvpCubic {
  double duration_s = 0.0;
  double cost = 0.0;                        // ∫|u|^2 + rho T
  Eigen::Matrix<double, 3, 4> coefficients;  // p(t) = c0 + c1 t + c2 t^2 + c3 t^3, columns c0..c3
  Eigen::Vector3d position(double t) const;
  Eigen::Vector3d velocity(double t) const;
  Eigen::Vector3d acceleration(double t) const;
};

// ∫_0^T |u|^2 dt of the optimal cubic with duration T > 0.
double obvp_control_effort(const Eigen::Vector3d& p0, const Eigen::Vector3d& v0, const Eigen::Vector3d& p1,
                           const Eigen::Vector3d& v1, double duration_s);

// The optimal cubic for a fixed duration T > 0 (cost = effort + rho T).
ObvpCubic obvp_fixed_duration(const Eigen::Vector3d& p0, const Eigen::Vector3d& v0, const Eigen::Vector3d& p1,
                              const Eigen::Vector3d& v1, double duration_s, double rho);

// The duration minimising effort + rho T over T >= min_duration_s (rho > 0); min_duration_s is
// also a candidate, so a lower bound such as |dp| / v_max is honoured. Returns 0 when both
// states are equal.
double obvp_optimal_duration(const Eigen::Vector3d& p0, const Eigen::Vector3d& v0, const Eigen::Vector3d& p1,
                             const Eigen::Vector3d& v1, double rho, double min_duration_s = 0.0);

ObvpCubic obvp_optimal(const Eigen::Vector3d& p0, const Eigen::Vector3d& v0, const Eigen::Vector3d& p1,
                       const Eigen::Vector3d& v1, double rho, double min_duration_s = 0.0);

// The same with the end velocity free (a local target on the way to a farther goal): the optimal
// input then vanishes at T, u(t) = 3 d (1 - t/T) / T^2 with d = p1 - p0 - v0 T, so
//   ∫|u|^2 = 3 |d|^2 / T^3,  and dJ/dT = 0 is rho T^4 - 3 |v0|^2 T^2 + 12 dp·v0 T - 9 |dp|^2 = 0.
double obvp_free_end_effort(const Eigen::Vector3d& p0, const Eigen::Vector3d& v0, const Eigen::Vector3d& p1,
                            double duration_s);
ObvpCubic obvp_free_end_fixed_duration(const Eigen::Vector3d& p0, const Eigen::Vector3d& v0,
                                       const Eigen::Vector3d& p1, double duration_s, double rho);
double obvp_free_end_optimal_duration(const Eigen::Vector3d& p0, const Eigen::Vector3d& v0,
                                      const Eigen::Vector3d& p1, double rho, double min_duration_s = 0.0);

}  // namespace kestrel::planning
