#include "kestrel/sim/primitives.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "shape_kernels.hpp"

namespace kestrel::sim {

double Aabb::distance(const Eigen::Vector3d& p) const {
  const Eigen::Vector3d d = (min - p).cwiseMax(p - max).cwiseMax(0.0);
  return d.norm();
}

bool intersect(const Ray& ray, const Box& box, double t_max, double* t) {
  return detail::BoxKernel(box).hit(ray.origin, ray.direction, t_max, t);
}
bool intersect(const Ray& ray, const Cylinder& cylinder, double t_max, double* t) {
  return detail::CylinderKernel(cylinder).hit(ray.origin, ray.direction, t_max, t);
}
bool intersect(const Ray& ray, const Ellipsoid& ellipsoid, double t_max, double* t) {
  return detail::EllipsoidKernel(ellipsoid).hit(ray.origin, ray.direction, t_max, t);
}
bool intersect_floor(const Ray& ray, double t_max, double* t) {
  return detail::hit_floor(ray.origin, ray.direction, t_max, t);
}

double signed_distance(const Eigen::Vector3d& p, const Box& box) {
  const double c = std::cos(box.yaw_rad), s = std::sin(box.yaw_rad);
  const Eigen::Vector3d d = p - box.center;
  const Eigen::Vector3d local(c * d.x() + s * d.y(), -s * d.x() + c * d.y(), d.z());
  const Eigen::Vector3d q = local.cwiseAbs() - box.half_extents;
  return q.cwiseMax(0.0).norm() + std::min(q.maxCoeff(), 0.0);
}

double signed_distance(const Eigen::Vector3d& p, const Cylinder& k) {
  const double radial = (p.head<2>() - k.center_xy).norm() - k.radius;
  const double half_h = 0.5 * (k.z_max - k.z_min);
  const double axial = std::abs(p.z() - 0.5 * (k.z_min + k.z_max)) - half_h;
  const double outside = std::hypot(std::max(radial, 0.0), std::max(axial, 0.0));
  return outside + std::min(std::max(radial, axial), 0.0);
}

namespace {

// Eberly, "Distance from a Point to an Ellipse, an Ellipsoid, or a Hyperellipsoid" (2013):
// the closest point is x_i = r_i y_i / (s + r_i) for the unique root s of
// F(s) = sum (r_i z_i / (s + r_i))^2 - 1, found by bisection on a bracket that holds for
// points inside (s < 0) and outside (s > 0). Inputs are sorted e0 >= e1 (>= e2), y_i >= 0.
constexpr int kMaxBisections = 200;

double root2(double r0, double z0, double z1, double g) {
  const double n0 = r0 * z0;
  double s0 = z1 - 1.0;
  double s1 = (g < 0.0) ? 0.0 : std::hypot(n0, z1) - 1.0;
  double s = 0.0;
  for (int i = 0; i < kMaxBisections; ++i) {
    s = 0.5 * (s0 + s1);
    if (s == s0 || s == s1) break;
    const double a = n0 / (s + r0), b = z1 / (s + 1.0);
    const double gs = a * a + b * b - 1.0;
    if (gs > 0.0) s0 = s; else if (gs < 0.0) s1 = s; else break;
  }
  return s;
}

double root3(double r0, double r1, double z0, double z1, double z2, double g) {
  const double n0 = r0 * z0, n1 = r1 * z1;
  double s0 = z2 - 1.0;
  double s1 = (g < 0.0) ? 0.0 : std::sqrt(n0 * n0 + n1 * n1 + z2 * z2) - 1.0;
  double s = 0.0;
  for (int i = 0; i < kMaxBisections; ++i) {
    s = 0.5 * (s0 + s1);
    if (s == s0 || s == s1) break;
    const double a = n0 / (s + r0), b = n1 / (s + r1), c = z2 / (s + 1.0);
    const double gs = a * a + b * b + c * c - 1.0;
    if (gs > 0.0) s0 = s; else if (gs < 0.0) s1 = s; else break;
  }
  return s;
}

// Closest point on the ellipse (e0 >= e1 > 0) to (y0, y1), y >= 0.
void closest_ellipse(double e0, double e1, double y0, double y1, double* x0, double* x1) {
  if (y1 > 0.0) {
    if (y0 > 0.0) {
      const double z0 = y0 / e0, z1 = y1 / e1;
      const double g = z0 * z0 + z1 * z1 - 1.0;
      if (g != 0.0) {
        const double r0 = (e0 / e1) * (e0 / e1);
        const double s = root2(r0, z0, z1, g);
        *x0 = r0 * y0 / (s + r0);
        *x1 = y1 / (s + 1.0);
      } else {
        *x0 = y0;
        *x1 = y1;
      }
    } else {
      *x0 = 0.0;
      *x1 = e1;
    }
    return;
  }
  const double numer0 = e0 * y0, denom0 = e0 * e0 - e1 * e1;
  if (numer0 < denom0) {
    const double xde0 = numer0 / denom0;
    *x0 = e0 * xde0;
    *x1 = e1 * std::sqrt(std::max(0.0, 1.0 - xde0 * xde0));
  } else {
    *x0 = e0;
    *x1 = 0.0;
  }
}

// Closest point on the ellipsoid (e0 >= e1 >= e2 > 0) to y >= 0.
void closest_ellipsoid(const std::array<double, 3>& e, const std::array<double, 3>& y, std::array<double, 3>* x) {
  auto& o = *x;
  if (y[2] > 0.0) {
    if (y[1] > 0.0) {
      if (y[0] > 0.0) {
        const double z0 = y[0] / e[0], z1 = y[1] / e[1], z2 = y[2] / e[2];
        const double g = z0 * z0 + z1 * z1 + z2 * z2 - 1.0;
        if (g != 0.0) {
          const double r0 = (e[0] / e[2]) * (e[0] / e[2]), r1 = (e[1] / e[2]) * (e[1] / e[2]);
          const double s = root3(r0, r1, z0, z1, z2, g);
          o[0] = r0 * y[0] / (s + r0);
          o[1] = r1 * y[1] / (s + r1);
          o[2] = y[2] / (s + 1.0);
        } else {
          o = y;
        }
      } else {
        o[0] = 0.0;
        closest_ellipse(e[1], e[2], y[1], y[2], &o[1], &o[2]);
      }
    } else {
      o[1] = 0.0;
      if (y[0] > 0.0) {
        closest_ellipse(e[0], e[2], y[0], y[2], &o[0], &o[2]);
      } else {
        o[0] = 0.0;
        o[2] = e[2];
      }
    }
    return;
  }
  const double denom0 = e[0] * e[0] - e[2] * e[2], denom1 = e[1] * e[1] - e[2] * e[2];
  const double numer0 = e[0] * y[0], numer1 = e[1] * y[1];
  if (numer0 < denom0 && numer1 < denom1) {
    const double xde0 = numer0 / denom0, xde1 = numer1 / denom1;
    const double discr = 1.0 - xde0 * xde0 - xde1 * xde1;
    if (discr > 0.0) {
      o[0] = e[0] * xde0;
      o[1] = e[1] * xde1;
      o[2] = e[2] * std::sqrt(discr);
      return;
    }
  }
  o[2] = 0.0;
  closest_ellipse(e[0], e[1], y[0], y[1], &o[0], &o[1]);
}

}  // namespace

Eigen::Vector3d closest_surface_point(const Eigen::Vector3d& p, const Ellipsoid& el) {
  const Eigen::Vector3d rel = p - el.center;
  // Sort the axes in decreasing length and fold the point into the first octant.
  std::array<int, 3> order{0, 1, 2};
  std::sort(order.begin(), order.end(), [&](int a, int b) { return el.semi_axes[a] > el.semi_axes[b]; });
  std::array<double, 3> e{}, y{}, x{};
  for (int i = 0; i < 3; ++i) {
    e[i] = el.semi_axes[order[i]];
    y[i] = std::abs(rel[order[i]]);
  }
  closest_ellipsoid(e, y, &x);
  Eigen::Vector3d out;
  for (int i = 0; i < 3; ++i) out[order[i]] = std::copysign(x[i], rel[order[i]]);
  return out + el.center;
}

double signed_distance(const Eigen::Vector3d& p, const Ellipsoid& el) {
  const double d = (closest_surface_point(p, el) - p).norm();
  const double m = (p - el.center).cwiseQuotient(el.semi_axes).squaredNorm();
  return m < 1.0 ? -d : d;
}

Aabb bounding_box(const Box& b) {
  const double c = std::abs(std::cos(b.yaw_rad)), s = std::abs(std::sin(b.yaw_rad));
  const Eigen::Vector3d h(c * b.half_extents.x() + s * b.half_extents.y(),
                          s * b.half_extents.x() + c * b.half_extents.y(), b.half_extents.z());
  Aabb a;
  a.min = b.center - h;
  a.max = b.center + h;
  return a;
}

Aabb bounding_box(const Cylinder& k) {
  Aabb a;
  a.min = Eigen::Vector3d(k.center_xy.x() - k.radius, k.center_xy.y() - k.radius, k.z_min);
  a.max = Eigen::Vector3d(k.center_xy.x() + k.radius, k.center_xy.y() + k.radius, k.z_max);
  return a;
}

Aabb bounding_box(const Ellipsoid& e) {
  Aabb a;
  a.min = e.center - e.semi_axes;
  a.max = e.center + e.semi_axes;
  return a;
}

bool overlaps(const Aabb& aabb, const Box& box) {
  if (aabb.max.z() < box.center.z() - box.half_extents.z() || aabb.min.z() > box.center.z() + box.half_extents.z())
    return false;
  // Separating-axis test of two rectangles in the xy plane: the AABB's axes and the box's.
  const double c = std::cos(box.yaw_rad), s = std::sin(box.yaw_rad);
  const Eigen::Vector2d ac = 0.5 * (aabb.min.head<2>() + aabb.max.head<2>());
  const Eigen::Vector2d ah = 0.5 * (aabb.max.head<2>() - aabb.min.head<2>());
  const Eigen::Vector2d d = box.center.head<2>() - ac;
  const Eigen::Vector2d u(c, s), v(-s, c);  // the box's axes in the world
  const double hx = box.half_extents.x(), hy = box.half_extents.y();
  // World x and y axes.
  if (std::abs(d.x()) > ah.x() + hx * std::abs(u.x()) + hy * std::abs(v.x())) return false;
  if (std::abs(d.y()) > ah.y() + hx * std::abs(u.y()) + hy * std::abs(v.y())) return false;
  // The box's axes.
  if (std::abs(d.dot(u)) > hx + ah.x() * std::abs(u.x()) + ah.y() * std::abs(u.y())) return false;
  if (std::abs(d.dot(v)) > hy + ah.x() * std::abs(v.x()) + ah.y() * std::abs(v.y())) return false;
  return true;
}

bool overlaps(const Aabb& aabb, const Cylinder& k) {
  if (aabb.max.z() < k.z_min || aabb.min.z() > k.z_max) return false;
  const Eigen::Vector2d nearest = k.center_xy.cwiseMax(aabb.min.head<2>()).cwiseMin(aabb.max.head<2>());
  return (nearest - k.center_xy).squaredNorm() <= k.radius * k.radius;
}

}  // namespace kestrel::sim

namespace kestrel::sim {

StaticObstacle StaticObstacle::make_box(const Box& b, std::string key) {
  StaticObstacle o;
  o.kind = Kind::kBox;
  o.box = b;
  o.key = std::move(key);
  return o;
}

StaticObstacle StaticObstacle::make_cylinder(const Cylinder& c, std::string key) {
  StaticObstacle o;
  o.kind = Kind::kCylinder;
  o.cylinder = c;
  o.key = std::move(key);
  return o;
}

Aabb StaticObstacle::bounds() const { return kind == Kind::kBox ? bounding_box(box) : bounding_box(cylinder); }

double StaticObstacle::signed_distance(const Eigen::Vector3d& p) const {
  return kind == Kind::kBox ? sim::signed_distance(p, box) : sim::signed_distance(p, cylinder);
}

bool StaticObstacle::intersect(const Ray& ray, double t_max, double* t) const {
  return kind == Kind::kBox ? sim::intersect(ray, box, t_max, t) : sim::intersect(ray, cylinder, t_max, t);
}

bool StaticObstacle::overlaps(const Aabb& aabb) const {
  return kind == Kind::kBox ? sim::overlaps(aabb, box) : sim::overlaps(aabb, cylinder);
}

}  // namespace kestrel::sim
