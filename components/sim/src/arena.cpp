#include "arena.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace kestrel::sim {

namespace {

constexpr double kSampleTravelM = 0.02;
constexpr int kBisections = 64;

Eigen::Vector2d at(const Eigen::Vector2d& p0, const Eigen::Vector2d& v, const Eigen::Vector2d& a, double t) {
  return p0 + v * t + 0.5 * t * t * a;
}

// Smallest root tau in [0, limit] of alpha t^2 + beta t + gamma = 0 with derivative < 0 there
// (the clearance to a line going from positive to negative).
bool first_leaving_root(double alpha, double beta, double gamma, double limit, double* tau) {
  if (gamma <= 0.0 && beta < 0.0) {  // on (or, by rounding, just past) the line and moving out
    *tau = 0.0;
    return true;
  }
  double roots[2];
  int n = 0;
  if (alpha == 0.0) {
    if (beta != 0.0) roots[n++] = -gamma / beta;
  } else {
    const double disc = beta * beta - 4.0 * alpha * gamma;
    if (disc < 0.0) return false;
    const double sq = std::sqrt(disc);
    const double q = -0.5 * (beta + (beta >= 0.0 ? sq : -sq));
    if (q != 0.0) {
      roots[n++] = q / alpha;
      roots[n++] = gamma / q;
    } else {
      roots[n++] = 0.0;
    }
  }
  bool found = false;
  for (int i = 0; i < n; ++i) {
    const double r = roots[i];
    if (!(r >= 0.0 && r <= limit)) continue;
    if (2.0 * alpha * r + beta >= 0.0) continue;  // entering free space, not leaving it
    if (!found || r < *tau) {
      *tau = r;
      found = true;
    }
  }
  return found;
}

}  // namespace

double Footprint::sdf(const Eigen::Vector2d& p, Eigen::Vector2d* gradient) const {
  const Eigen::Vector2d d = p - center;
  if (circle) {
    const double n = d.norm();
    if (gradient) *gradient = n > 0.0 ? Eigen::Vector2d(d / n) : Eigen::Vector2d::UnitX();
    return n - radius;
  }
  const Eigen::Vector2d l(c * d.x() + s * d.y(), -s * d.x() + c * d.y());
  const Eigen::Vector2d q = l.cwiseAbs() - half;
  Eigen::Vector2d g;
  double value;
  if (q.x() > 0.0 || q.y() > 0.0) {
    const Eigen::Vector2d out = q.cwiseMax(0.0);
    value = out.norm();
    g = Eigen::Vector2d(std::copysign(out.x(), l.x()), std::copysign(out.y(), l.y())) / value;
  } else {
    value = std::max(q.x(), q.y());
    g = q.x() > q.y() ? Eigen::Vector2d(std::copysign(1.0, l.x()), 0.0) : Eigen::Vector2d(0.0, std::copysign(1.0, l.y()));
  }
  if (gradient) *gradient = Eigen::Vector2d(c * g.x() - s * g.y(), s * g.x() + c * g.y());
  return value;
}

bool first_contact(const AgentArena::Impl& arena, double r, double h, const Eigen::Vector2d& p0,
                   const Eigen::Vector2d& v, const Eigen::Vector2d& a, double duration, Contact* contact) {
  bool found = false;
  double best = duration;
  // Bound lines: x = min + r (normal +x), x = max - r (normal -x), and the same in y.
  for (int k = 0; k < 2; ++k) {
    for (int side = 0; side < 2; ++side) {
      const double sign = side == 0 ? 1.0 : -1.0;
      const double line = side == 0 ? arena.min_xy[k] + r : arena.max_xy[k] - r;
      double tau;
      if (first_leaving_root(0.5 * sign * a[k], sign * v[k], sign * (p0[k] - line), best, &tau) &&
          (!found || tau < best)) {
        best = tau;
        found = true;
        contact->tau = tau;
        contact->normal = Eigen::Vector2d::Zero();
        contact->normal[k] = sign;
      }
    }
  }
  // Footprints near the path: its bounding rectangle over [0, duration], grown by r.
  Eigen::Vector2d lo = p0.cwiseMin(at(p0, v, a, duration)), hi = p0.cwiseMax(at(p0, v, a, duration));
  for (int k = 0; k < 2; ++k) {
    if (a[k] != 0.0) {
      const double t_ext = -v[k] / a[k];
      if (t_ext > 0.0 && t_ext < duration) {
        const double e = at(p0, v, a, t_ext)[k];
        lo[k] = std::min(lo[k], e);
        hi[k] = std::max(hi[k], e);
      }
    }
  }
  lo.array() -= r;
  hi.array() += r;
  const double speed_bound = v.norm() + a.norm() * duration;
  for (const Footprint& f : arena.footprints) {
    if (f.z_min >= h) continue;  // overhead: the agent walks under it
    if ((f.min_xy.array() > hi.array()).any() || (f.max_xy.array() < lo.array()).any()) continue;
    const double span = best;  // only an earlier contact matters
    if (span <= 0.0 && found) continue;
    const int n = std::max(2, static_cast<int>(std::ceil(speed_bound * span / kSampleTravelM)));
    double t_prev = 0.0;
    bool armed = f.sdf(p0, nullptr) - r > 0.0;
    if (!armed) {
      // Starting on the surface (a contact just handled, or rounding): moving in is a contact
      // now; moving out, the search arms once the disc is clear.
      Eigen::Vector2d g;
      f.sdf(p0, &g);
      if (g.dot(v) < 0.0) {
        best = 0.0;
        found = true;
        contact->tau = 0.0;
        contact->normal = g;
        continue;
      }
    }
    for (int i = 1; i <= n; ++i) {
      const double t = span * i / n;
      const double fv = f.sdf(at(p0, v, a, t), nullptr) - r;
      if (fv > 0.0) {
        armed = true;
        t_prev = t;
        continue;
      }
      if (!armed) continue;
      double t_free = t_prev, t_hit = t;
      for (int b = 0; b < kBisections && t_hit - t_free > 1e-13; ++b) {
        const double tm = 0.5 * (t_free + t_hit);
        if (f.sdf(at(p0, v, a, tm), nullptr) - r > 0.0) t_free = tm; else t_hit = tm;
      }
      if (!found || t_free < best) {
        best = t_free;
        found = true;
        contact->tau = t_free;
        f.sdf(at(p0, v, a, t_free), &contact->normal);
      }
      break;
    }
  }
  return found;
}

Footprint footprint_of(const StaticObstacle& o) {
  Footprint f;
  const Aabb b = o.bounds();
  f.min_xy = b.min.head<2>();
  f.max_xy = b.max.head<2>();
  f.z_min = b.min.z();
  f.z_max = b.max.z();
  if (o.kind == StaticObstacle::Kind::kCylinder) {
    f.circle = true;
    f.center = o.cylinder.center_xy;
    f.radius = o.cylinder.radius;
  } else {
    f.circle = false;
    f.center = o.box.center.head<2>();
    f.half = o.box.half_extents.head<2>();
    f.c = std::cos(o.box.yaw_rad);
    f.s = std::sin(o.box.yaw_rad);
  }
  return f;
}

namespace {

std::array<Eigen::Vector2d, 4> corners(const Footprint& f) {
  const Eigen::Vector2d u(f.c * f.half.x(), f.s * f.half.x()), v(-f.s * f.half.y(), f.c * f.half.y());
  return {f.center + u + v, f.center + u - v, f.center - u - v, f.center - u + v};
}

// Separating-axis test of two rectangles.
bool rectangles_overlap(const Footprint& a, const Footprint& b) {
  const auto ca = corners(a), cb = corners(b);
  const Eigen::Vector2d axes[4] = {{a.c, a.s}, {-a.s, a.c}, {b.c, b.s}, {-b.s, b.c}};
  for (const auto& axis : axes) {
    double amin = 1e300, amax = -1e300, bmin = 1e300, bmax = -1e300;
    for (int i = 0; i < 4; ++i) {
      const double pa = axis.dot(ca[i]), pb = axis.dot(cb[i]);
      amin = std::min(amin, pa);
      amax = std::max(amax, pa);
      bmin = std::min(bmin, pb);
      bmax = std::max(bmax, pb);
    }
    if (amax < bmin || bmax < amin) return false;
  }
  return true;
}

}  // namespace

double footprint_gap(const Footprint& a, const Footprint& b) {
  if (a.circle && b.circle) return (a.center - b.center).norm() - a.radius - b.radius;
  if (a.circle) return b.sdf(a.center, nullptr) - a.radius;
  if (b.circle) return a.sdf(b.center, nullptr) - b.radius;
  if (rectangles_overlap(a, b)) return -1.0;
  // Disjoint convex polygons: the closest pair includes a vertex of one of them.
  double gap = 1e300;
  for (const auto& p : corners(a)) gap = std::min(gap, b.sdf(p, nullptr));
  for (const auto& p : corners(b)) gap = std::min(gap, a.sdf(p, nullptr));
  return gap;
}

AgentArena::AgentArena(const Eigen::Vector2d& min_xy, const Eigen::Vector2d& max_xy,
                       const std::vector<StaticObstacle>& obstacles) {
  auto impl = std::make_shared<Impl>();
  impl->min_xy = min_xy;
  impl->max_xy = max_xy;
  for (const auto& o : obstacles) impl->footprints.push_back(footprint_of(o));
  impl_ = impl;
}

double AgentArena::clearance(const Eigen::Vector2d& p, double radius_m, double height_m) const {
  double best = std::numeric_limits<double>::infinity();
  for (int k = 0; k < 2; ++k) best = std::min({best, p[k] - impl_->min_xy[k], impl_->max_xy[k] - p[k]});
  for (const Footprint& f : impl_->footprints) {
    if (f.z_min >= height_m) continue;
    best = std::min(best, f.sdf(p, nullptr));
  }
  return best - radius_m;
}

}  // namespace kestrel::sim
