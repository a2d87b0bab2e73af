// Internal: the ray-shape kernels, in a prepared form (cos/sin, reciprocal axes computed once).
// Every caller — the public intersect() functions, the BVH ray cast, the brute-force ray cast
// and the depth renderer — goes through these, so the fast and the exact paths compute
// bit-identical hit distances and a test can demand equality rather than a tolerance.
#pragma once

#include <algorithm>
#include <cmath>

#include <Eigen/Core>

#include "kestrel/sim/primitives.hpp"

namespace kestrel::sim::detail {

// Real roots of a x^2 + 2 b x + c = 0 with a > 0, in order, without cancellation.
inline bool solve_quadratic_half(double a, double b, double c, double* r0, double* r1) {
  const double disc = b * b - a * c;
  if (disc < 0.0) return false;
  const double sq = std::sqrt(disc);
  const double q = (b >= 0.0) ? -(b + sq) : (-b + sq);
  if (q == 0.0) {  // b == 0 and c == 0: a double root at 0
    *r0 = *r1 = 0.0;
    return true;
  }
  double x0 = q / a, x1 = c / q;
  if (x0 > x1) std::swap(x0, x1);
  *r0 = x0;
  *r1 = x1;
  return true;
}

// Clips [*t0, *t1] by the slab lo <= o + t d <= hi; false when it becomes empty.
inline bool clip_slab(double o, double d, double lo, double hi, double* t0, double* t1) {
  if (d == 0.0) return o >= lo && o <= hi;
  const double inv = 1.0 / d;
  double ta = (lo - o) * inv, tb = (hi - o) * inv;
  if (ta > tb) std::swap(ta, tb);
  if (ta > *t0) *t0 = ta;
  if (tb < *t1) *t1 = tb;
  return *t0 <= *t1;
}

struct BoxKernel {
  Eigen::Vector3d center, half;
  double c = 1.0, s = 0.0;  // cos, sin of yaw
  explicit BoxKernel(const Box& b)
      : center(b.center), half(b.half_extents), c(std::cos(b.yaw_rad)), s(std::sin(b.yaw_rad)) {}
  BoxKernel() = default;

  bool hit(const Eigen::Vector3d& o, const Eigen::Vector3d& d, double t_max, double* t) const {
    const double px = o.x() - center.x(), py = o.y() - center.y(), pz = o.z() - center.z();
    const double lx = c * px + s * py, ly = -s * px + c * py;
    const double dx = c * d.x() + s * d.y(), dy = -s * d.x() + c * d.y();
    double t0 = 0.0, t1 = t_max;
    if (!clip_slab(lx, dx, -half.x(), half.x(), &t0, &t1)) return false;
    if (!clip_slab(ly, dy, -half.y(), half.y(), &t0, &t1)) return false;
    if (!clip_slab(pz, d.z(), -half.z(), half.z(), &t0, &t1)) return false;
    *t = t0;
    return true;
  }
};

struct CylinderKernel {
  double cx = 0, cy = 0, r2 = 1, z0 = 0, z1 = 1;
  explicit CylinderKernel(const Cylinder& k)
      : cx(k.center_xy.x()), cy(k.center_xy.y()), r2(k.radius * k.radius), z0(k.z_min), z1(k.z_max) {}
  CylinderKernel() = default;

  bool hit(const Eigen::Vector3d& o, const Eigen::Vector3d& d, double t_max, double* t) const {
    const double ox = o.x() - cx, oy = o.y() - cy;
    const double a = d.x() * d.x() + d.y() * d.y();
    const double b = ox * d.x() + oy * d.y();
    const double c = ox * ox + oy * oy - r2;
    double t0 = 0.0, t1 = t_max;
    if (a == 0.0) {
      if (c > 0.0) return false;
    } else {
      double ra, rb;
      if (!solve_quadratic_half(a, b, c, &ra, &rb)) return false;
      if (ra > t0) t0 = ra;
      if (rb < t1) t1 = rb;
      if (t0 > t1) return false;
    }
    if (!clip_slab(o.z(), d.z(), z0, z1, &t0, &t1)) return false;
    *t = t0;
    return true;
  }
};

struct EllipsoidKernel {
  Eigen::Vector3d center, inv_axes;
  explicit EllipsoidKernel(const Ellipsoid& e) : center(e.center), inv_axes(e.semi_axes.cwiseInverse()) {}
  EllipsoidKernel() = default;

  bool hit(const Eigen::Vector3d& o, const Eigen::Vector3d& d, double t_max, double* t) const {
    const Eigen::Vector3d op = (o - center).cwiseProduct(inv_axes);
    const Eigen::Vector3d dp = d.cwiseProduct(inv_axes);
    const double a = dp.squaredNorm();
    if (a == 0.0) return false;
    double ra, rb;
    if (!solve_quadratic_half(a, op.dot(dp), op.squaredNorm() - 1.0, &ra, &rb)) return false;
    const double t0 = std::max(ra, 0.0), t1 = std::min(rb, t_max);
    if (t0 > t1) return false;
    *t = t0;
    return true;
  }
};

inline bool hit_floor(const Eigen::Vector3d& o, const Eigen::Vector3d& d, double t_max, double* t) {
  if (o.z() <= 0.0) {
    *t = 0.0;
    return true;
  }
  if (d.z() >= 0.0) return false;
  const double th = -o.z() / d.z();
  if (th > t_max) return false;
  *t = th;
  return true;
}

}  // namespace kestrel::sim::detail
