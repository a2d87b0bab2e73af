#include "kestrel/planning/obvp.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace kestrel::planning {
namespace {

struct Coeffs {
  double c1, c2, c3;  // Σ|v0|^2 + v0·v1 + |v1|^2, Σ dp·(v0 + v1), Σ |dp|^2
};

Coeffs coeffs(const Eigen::Vector3d& p0, const Eigen::Vector3d& v0, const Eigen::Vector3d& p1,
              const Eigen::Vector3d& v1) {
  const Eigen::Vector3d dp = p1 - p0;
  return {v0.squaredNorm() + v0.dot(v1) + v1.squaredNorm(), dp.dot(v0 + v1), dp.squaredNorm()};
}

double effort(const Coeffs& c, double t) {
  const double t2 = t * t;
  return 12.0 * c.c3 / (t2 * t) - 12.0 * c.c2 / t2 + 4.0 * c.c1 / t;
}

// Largest real root of x^3 + a x^2 + b x + c (a cubic always has one).
double largest_cubic_root(double a, double b, double c) {
  const double q = (a * a - 3.0 * b) / 9.0;
  const double r = (2.0 * a * a * a - 9.0 * a * b + 27.0 * c) / 54.0;
  double x;
  if (q > 0.0 && r * r < q * q * q) {
    const double theta = std::acos(std::clamp(r / std::sqrt(q * q * q), -1.0, 1.0));
    const double sq = -2.0 * std::sqrt(q);
    x = std::max({sq * std::cos(theta / 3.0), sq * std::cos((theta + 2.0 * M_PI) / 3.0),
                  sq * std::cos((theta - 2.0 * M_PI) / 3.0)}) -
        a / 3.0;
  } else {
    const double big_a = -std::copysign(std::cbrt(std::fabs(r) + std::sqrt(std::max(0.0, r * r - q * q * q))), r);
    const double big_b = big_a != 0.0 ? q / big_a : 0.0;
    x = big_a + big_b - a / 3.0;
  }
  for (int i = 0; i < 2; ++i) {  // polish
    const double f = ((x + a) * x + b) * x + c;
    const double df = (3.0 * x + 2.0 * a) * x + b;
    if (df == 0.0) break;
    x -= f / df;
  }
  return x;
}

void push_quadratic_roots(double b, double c, std::array<double, 4>* roots, int* n) {
  const double disc = b * b - 4.0 * c;
  if (disc < 0.0) return;
  const double s = std::sqrt(disc);
  (*roots)[(*n)++] = 0.5 * (-b + s);
  (*roots)[(*n)++] = 0.5 * (-b - s);
}

// Real roots of y^4 + P y^2 + Q y + R = 0 by Ferrari's method.
int depressed_quartic_roots(double P, double Q, double R, std::array<double, 4>* roots) {
  int n = 0;
  // y has the unit of a time: P ~ s^2, Q ~ s^3, R ~ s^4. Q negligible -> biquadratic.
  const double q_scale = std::max(std::pow(std::fabs(P), 1.5), std::pow(std::fabs(R), 0.75));
  if (std::fabs(Q) <= 1e-12 * q_scale) {
    std::array<double, 4> z{};
    int nz = 0;
    push_quadratic_roots(P, R, &z, &nz);
    for (int i = 0; i < nz; ++i) {
      if (z[i] < 0.0) continue;
      (*roots)[n++] = std::sqrt(z[i]);
      (*roots)[n++] = -std::sqrt(z[i]);
    }
    return n;
  }
  const double m = largest_cubic_root(P, 0.25 * P * P - R, -0.125 * Q * Q);
  if (!(m > 0.0)) return 0;
  const double s = std::sqrt(2.0 * m);
  push_quadratic_roots(-s, 0.5 * P + m + Q / (2.0 * s), roots, &n);
  push_quadratic_roots(s, 0.5 * P + m - Q / (2.0 * s), roots, &n);
  return n;
}

}  // namespace

Eigen::Vector3d ObvpCubic::position(double t) const {
  return coefficients.col(0) + t * (coefficients.col(1) + t * (coefficients.col(2) + t * coefficients.col(3)));
}
Eigen::Vector3d ObvpCubic::velocity(double t) const {
  return coefficients.col(1) + t * (2.0 * coefficients.col(2) + 3.0 * t * coefficients.col(3));
}
Eigen::Vector3d ObvpCubic::acceleration(double t) const {
  return 2.0 * coefficients.col(2) + 6.0 * t * coefficients.col(3);
}

double obvp_control_effort(const Eigen::Vector3d& p0, const Eigen::Vector3d& v0, const Eigen::Vector3d& p1,
                           const Eigen::Vector3d& v1, double duration_s) {
  if (!(duration_s > 0.0)) throw std::invalid_argument("obvp: duration must be positive");
  return effort(coeffs(p0, v0, p1, v1), duration_s);
}

ObvpCubic obvp_fixed_duration(const Eigen::Vector3d& p0, const Eigen::Vector3d& v0, const Eigen::Vector3d& p1,
                              const Eigen::Vector3d& v1, double duration_s, double rho) {
  if (!(duration_s > 0.0)) throw std::invalid_argument("obvp: duration must be positive");
  const double t = duration_s;
  const Eigen::Vector3d d = p1 - p0 - v0 * t;  // what the cubic part must add to the position
  const Eigen::Vector3d e = v1 - v0;           // ... and to the velocity
  ObvpCubic out;
  out.duration_s = t;
  out.coefficients.col(0) = p0;
  out.coefficients.col(1) = v0;
  out.coefficients.col(2) = (3.0 * d - e * t) / (t * t);
  out.coefficients.col(3) = (e * t - 2.0 * d) / (t * t * t);
  out.cost = effort(coeffs(p0, v0, p1, v1), t) + rho * t;
  return out;
}

namespace {

// Effort of the form k3 a / T^3 - k2 b / T^2 + k1 c / T (a, b, c from the boundary states);
// returns the T >= t_min minimising effort + rho T. Its stationarity condition
// rho T^4 - k1 c T^2 + 2 k2 b T - 3 k3 a = 0 is a depressed quartic.
struct EffortForm {
  double a, b, c;     // |dp|^2-like, dp·v-like, |v|^2-like
  double k3, k2, k1;  // fixed end: 12, 12, 4; free end velocity: 3, 6, 3
  double operator()(double t) const { return k3 * a / (t * t * t) - k2 * b / (t * t) + k1 * c / t; }
};

double optimal_duration(const EffortForm& e, double rho, double min_duration_s) {
  if (!(rho > 0.0)) throw std::invalid_argument("obvp: rho must be positive");
  const double t_min = std::max(0.0, min_duration_s);
  if (e.a == 0.0 && e.c == 0.0) return t_min;
  const double qa = -e.k1 * e.c, qb = 2.0 * e.k2 * e.b, qc = -3.0 * e.k3 * e.a;
  std::array<double, 4> roots{};
  const int n = depressed_quartic_roots(qa / rho, qb / rho, qc / rho, &roots);
  double best_t = 0.0;
  double best_cost = std::numeric_limits<double>::infinity();
  auto consider = [&](double t) {
    if (!(t > 0.0) || t < t_min) return;
    const double cost = e(t) + rho * t;
    if (cost < best_cost) {
      best_cost = cost;
      best_t = t;
    }
  };
  for (int i = 0; i < n; ++i) {
    double t = roots[i];
    for (int k = 0; k < 2 && t > 0.0; ++k) {  // Newton polish on the quartic
      const double f = rho * t * t * t * t + qa * t * t + qb * t + qc;
      const double df = 4.0 * rho * t * t * t + 2.0 * qa * t + qb;
      if (df == 0.0) break;
      t -= f / df;
    }
    consider(t);
  }
  consider(t_min);
  if (best_cost == std::numeric_limits<double>::infinity()) {
    // Cannot happen for c3 > 0 (the quartic is negative at 0 and positive at infinity); keep a
    // finite answer regardless.
    best_t = std::max(t_min, std::sqrt(std::sqrt(-qc / rho)));
  }
  return best_t;
}

}  // namespace

double obvp_optimal_duration(const Eigen::Vector3d& p0, const Eigen::Vector3d& v0, const Eigen::Vector3d& p1,
                             const Eigen::Vector3d& v1, double rho, double min_duration_s) {
  const Coeffs c = coeffs(p0, v0, p1, v1);
  return optimal_duration({c.c3, c.c2, c.c1, 12.0, 12.0, 4.0}, rho, min_duration_s);
}

double obvp_free_end_effort(const Eigen::Vector3d& p0, const Eigen::Vector3d& v0, const Eigen::Vector3d& p1,
                            double duration_s) {
  if (!(duration_s > 0.0)) throw std::invalid_argument("obvp: duration must be positive");
  const double t = duration_s;
  return 3.0 * (p1 - p0 - v0 * t).squaredNorm() / (t * t * t);
}

ObvpCubic obvp_free_end_fixed_duration(const Eigen::Vector3d& p0, const Eigen::Vector3d& v0,
                                       const Eigen::Vector3d& p1, double duration_s, double rho) {
  if (!(duration_s > 0.0)) throw std::invalid_argument("obvp: duration must be positive");
  const double t = duration_s;
  const Eigen::Vector3d d = p1 - p0 - v0 * t;
  ObvpCubic out;
  out.duration_s = t;
  out.coefficients.col(0) = p0;
  out.coefficients.col(1) = v0;
  out.coefficients.col(2) = 1.5 * d / (t * t);
  out.coefficients.col(3) = -0.5 * d / (t * t * t);
  out.cost = 3.0 * d.squaredNorm() / (t * t * t) + rho * t;
  return out;
}

double obvp_free_end_optimal_duration(const Eigen::Vector3d& p0, const Eigen::Vector3d& v0,
                                      const Eigen::Vector3d& p1, double rho, double min_duration_s) {
  const Eigen::Vector3d dp = p1 - p0;
  // 3 |dp - v0 T|^2 / T^3 = 3 |dp|^2 / T^3 - 6 dp·v0 / T^2 + 3 |v0|^2 / T
  return optimal_duration({dp.squaredNorm(), dp.dot(v0), v0.squaredNorm(), 3.0, 6.0, 3.0}, rho, min_duration_s);
}

ObvpCubic obvp_optimal(const Eigen::Vector3d& p0, const Eigen::Vector3d& v0, const Eigen::Vector3d& p1,
                       const Eigen::Vector3d& v1, double rho, double min_duration_s) {
  const double t = obvp_optimal_duration(p0, v0, p1, v1, rho, min_duration_s);
  if (!(t > 0.0)) {
    ObvpCubic out;
    out.coefficients.setZero();
    out.coefficients.col(0) = p0;
    return out;
  }
  return obvp_fixed_duration(p0, v0, p1, v1, t, rho);
}

}  // namespace kestrel::planning
