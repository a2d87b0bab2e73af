#include "kestrel/planning/predicted_obstacles.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace kestrel::planning {

namespace {

// A point moving along an unbounded line, seen between lo and hi where it turns back at each end
// (a billiard in one dimension: period 2 (hi - lo)). *mirrored: after an odd number of turns.
double fold(double x, double lo, double hi, bool* mirrored) {
  *mirrored = false;
  if (x >= lo && x <= hi) return x;
  const double span = hi - lo;
  if (!(span > 0.0)) return lo;
  double s = std::fmod(x - lo, 2.0 * span);
  if (s < 0.0) s += 2.0 * span;
  *mirrored = s > span;
  return *mirrored ? lo + 2.0 * span - s : lo + s;
}

// The interval [*out_lo, *out_hi] that fold() maps [a, b] (a <= b) onto: the folded ends, and the
// bounds themselves where a turn (x = hi or x = lo modulo the period) lies between them.
void fold_interval(double a, double b, double lo, double hi, double* out_lo, double* out_hi) {
  const double span = hi - lo;
  bool m;
  const double fa = fold(a, lo, hi, &m), fb = fold(b, lo, hi, &m);
  *out_lo = std::min(fa, fb);
  *out_hi = std::max(fa, fb);
  if (!(span > 0.0)) return;
  const double period = 2.0 * span;
  if (b - a >= period) {
    *out_lo = lo;
    *out_hi = hi;
    return;
  }
  auto turn_between = [&](double at) { return at + period * std::ceil((a - at) / period) <= b; };
  if (turn_between(hi)) *out_hi = hi;
  if (turn_between(lo)) *out_lo = lo;
}

}  // namespace

Eigen::Vector3d PredictedObstacles::Item::reflected_center_at(double t, Eigen::Vector3d* mirror) const {
  const Eigen::Vector3d free = position + (t - stamp) * velocity;
  if (mirror) mirror->setOnes();
  Eigen::Vector3d c;
  for (int k = 0; k < 2; ++k) {
    bool mirrored;
    c[k] = fold(free[k], lo[k], hi[k], &mirrored);
    if (mirror && mirrored) (*mirror)[k] = -1.0;
  }
  c.z() = std::clamp(free.z(), lo.z(), hi.z());
  return c;
}

Eigen::Matrix3d PredictedObstacles::Item::theta_at(double t) const {
  const Eigen::Vector3d a = axes_at(t);
  Eigen::Vector3d mirror;
  center_at(t, &mirror);
  const Eigen::Matrix3d r = mirror.asDiagonal() * rotation;
  return r * a.cwiseProduct(a).cwiseInverse().asDiagonal() * r.transpose();
}

PredictedObstacles::PredictedObstacles(const std::vector<MovingEllipsoid>& ellipsoids, double extra_clearance_m,
                                       double horizon_end_s, double growth_mps, const PredictionBounds& bounds,
                                       const UncertaintyGrowth& uncertainty)
    : horizon_end_s_(horizon_end_s) {
  items_.reserve(ellipsoids.size());
  for (const MovingEllipsoid& e : ellipsoids) {
    Item item;
    item.position = e.position;
    item.velocity = e.velocity;
    item.stamp = e.stamp;
    item.rotation = e.rotation;
    item.axes = (e.semi_axes.array() + extra_clearance_m).max(1e-3);
    const double sigma = std::isfinite(e.velocity_sigma_mps) ? std::max(0.0, e.velocity_sigma_mps) : 0.0;
    item.growth = std::max(0.0, growth_mps);
    item.sigma_growth = std::max(0.0, uncertainty.velocity_sigmas) * sigma;
    item.sigma_growth_s = std::max(0.0, uncertainty.sigma_horizon_s);
    item.growth_max = std::max(0.0, uncertainty.max_m);
    // The centre keeps its body radius from the walls; one already outside stays where it is
    // measured (never teleported in).
    const double body = std::max(0.0, std::min(e.semi_axes.x(), e.semi_axes.y()) - bounds.body_inflation_m);
    Eigen::Vector3d lo = bounds.min, hi = bounds.max;
    lo.head<2>().array() += body;
    hi.head<2>().array() -= body;
    hi = hi.cwiseMax(lo);
    item.lo = lo.cwiseMin(e.position);
    item.hi = hi.cwiseMax(e.position);
    item.speed = e.velocity.norm();
    item.bound_growth_max = std::max(0.0, bounds.growth_max_m);
    item.reflect = bounds.reflect;
    item.bound_time = std::numeric_limits<double>::infinity();
    for (int k = 0; k < 3; ++k) {
      const double vk = e.velocity[k];
      if (vk > 0.0 && item.hi[k] < 1e299) item.bound_time = std::min(item.bound_time, e.stamp + (item.hi[k] - e.position[k]) / vk);
      if (vk < 0.0 && item.lo[k] > -1e299) item.bound_time = std::min(item.bound_time, e.stamp + (item.lo[k] - e.position[k]) / vk);
    }
    items_.push_back(item);
  }
}

bool PredictedObstacles::collides(const Eigen::Vector3d& p, double t, int* which) const {
  if (t > horizon_end_s_) return false;
  for (std::size_t j = 0; j < items_.size(); ++j) {
    if (collides(j, p, t)) {
      if (which) *which = static_cast<int>(j);
      return true;
    }
  }
  return false;
}

bool PredictedObstacles::collides(const Eigen::Vector3d& p, double t, const std::vector<int>& subset,
                                  int* which) const {
  if (t > horizon_end_s_) return false;
  for (int j : subset) {
    if (collides(static_cast<std::size_t>(j), p, t)) {
      if (which) *which = j;
      return true;
    }
  }
  return false;
}

PredictedObstacles::StartInside PredictedObstacles::start_inside(const Eigen::Vector3d& p, double t) const {
  StartInside out;
  out.t0 = t;
  for (std::size_t j = 0; j < items_.size(); ++j)
    if (collides(j, p, t)) {
      out.index.push_back(static_cast<int>(j));
      out.start_depth.push_back(mahalanobis_sq(j, p, t));
    }
  return out;
}

void PredictedObstacles::leave_if_outside(const Eigen::Vector3d& p, double t, StartInside* s) const {
  std::size_t kept = 0;
  for (std::size_t k = 0; k < s->index.size(); ++k) {
    if (!collides(static_cast<std::size_t>(s->index[k]), p, t) && t <= horizon_end_s_) continue;
    s->index[kept] = s->index[k];
    s->start_depth[kept] = s->start_depth[k];
    ++kept;
  }
  s->index.resize(kept);
  s->start_depth.resize(kept);
}

bool PredictedObstacles::blocks(const Eigen::Vector3d& p, double t, const StartInside& started,
                                const std::vector<int>* subset, int* which) const {
  if (started.index.empty()) return subset ? collides(p, t, *subset, which) : collides(p, t, which);
  if (t > horizon_end_s_) return false;
  const bool leaving_time = t - started.t0 <= kLeaveWithinS;
  auto blocked_by = [&](int j) {
    const auto uj = static_cast<std::size_t>(j);
    if (!collides(uj, p, t)) return false;
    if (!leaving_time) return true;
    const auto it = std::lower_bound(started.index.begin(), started.index.end(), j);
    if (it == started.index.end() || *it != j) return true;
    const double depth0 = started.start_depth[static_cast<std::size_t>(it - started.index.begin())];
    return mahalanobis_sq(uj, p, t) < depth0;  // deeper than at the start
  };
  const int n = subset ? static_cast<int>(subset->size()) : static_cast<int>(items_.size());
  for (int k = 0; k < n; ++k) {
    const int j = subset ? (*subset)[static_cast<std::size_t>(k)] : k;
    if (blocked_by(j)) {
      if (which) *which = j;
      return true;
    }
  }
  return false;
}

void PredictedObstacles::near(const Eigen::Vector3d& center, double radius, double t0, double t1,
                              std::vector<int>* out) const {
  out->clear();
  t1 = std::min(t1, horizon_end_s_);
  if (t1 < t0) return;
  for (std::size_t j = 0; j < items_.size(); ++j) {
    const Item& it = items_[j];
    const double reach = radius + it.radius_at(t1);
    const Eigen::Vector3d a = it.position + (t0 - it.stamp) * it.velocity;
    const Eigen::Vector3d b = it.position + (t1 - it.stamp) * it.velocity;
    const bool inside = (a.array() >= it.lo.array()).all() && (a.array() <= it.hi.array()).all() &&
                        (b.array() >= it.lo.array()).all() && (b.array() <= it.hi.array()).all();
    double d2;
    if (inside) {
      // Unclamped: closest approach of the centre's segment to `center`.
      const Eigen::Vector3d ab = b - a;
      const double len2 = ab.squaredNorm();
      const double s = len2 > 0.0 ? std::clamp((center - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
      d2 = (a + s * ab - center).squaredNorm();
    } else {
      // Clamped per axis, each coordinate stays monotone in t: the path lies in the box its
      // clamped end points span. Turned back at the bounds, each coordinate covers what its
      // unbounded interval folds onto.
      const Eigen::Vector3d ca = a.cwiseMax(it.lo).cwiseMin(it.hi), cb = b.cwiseMax(it.lo).cwiseMin(it.hi);
      Eigen::Vector3d lo = ca.cwiseMin(cb), hi = ca.cwiseMax(cb);
      if (it.reflect)
        for (int k = 0; k < 2; ++k) fold_interval(std::min(a[k], b[k]), std::max(a[k], b[k]), it.lo[k], it.hi[k], &lo[k], &hi[k]);
      d2 = (center - center.cwiseMax(lo).cwiseMin(hi)).squaredNorm();
    }
    if (d2 <= reach * reach) out->push_back(static_cast<int>(j));
  }
}

}  // namespace kestrel::planning
