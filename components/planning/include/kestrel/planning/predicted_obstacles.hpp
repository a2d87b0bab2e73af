// Moving ellipsoids prepared for many collision queries at (point, time) (paper §IV-A eq. 3,
// §IV-B eq. 10). Each obstacle moves at constant velocity: c_j(t) = p_j + (t - stamp_j) v_j,
// and p collides with it at t when (p - c_j(t))^T Θ_j (p - c_j(t)) <= 1. The semi-axes given are
// already inflated (vehicle radius + margin, perception's job); extra_clearance_m is added to
// each of them here (a checker's extra safety), and growth_mps (t - stamp_j) + k σ_j min(t - stamp_j,
// T) more at time t (UncertaintyGrowth: k velocity sigmas for at most T seconds), the two together
// up to its max_m: the prediction's uncertainty grows with how far ahead it reaches (a walker may
// turn; a young track's velocity σ_j is a guess). T bounds the σ part by the track's own σ: a
// well tracked walker (σ ≈ 0.3 m/s) grows by ~0.3 m and still leaves room to pass him in a
// corridor, a track one frame old (σ ≈ 1 m/s) by up to 1 m. (kestrel-planner ships the growth off:
// every setting measured cost corridor_person or the hover dodge; planning README.)
// With bounds set, a predicted centre never leaves the bounds box, inset horizontally by the
// obstacle's own body radius (its smaller horizontal semi-axis less body_inflation_m, the
// inflation perception added): a walker heading into the room's walls stops there rather than
// walking on through them — and may then turn in any direction at its speed, so from the moment
// it reaches the bounds its semi-axes also grow by |v| per second (what it can reach), up to
// bound_growth_max_m: grown without a limit, one walker at a wall fills a corridor's end or a
// room's corner for the rest of the horizon, and a vehicle there has nowhere left to go.
// PredictionBounds::reflect turns it back there instead, horizontally: the centre goes on along the
// mirror image of its line (a billiard between the inset bounds), the ellipsoid mirrored with it —
// a walker at the end of a corridor walks back the way he came, as the simulator's walkers do
// (they reflect specularly at the arena bounds). The growth after the bounds still applies.
//
// Predictions are trusted up to horizon_end_s (absolute time): queries at a later time see no
// obstacle. The search, the optimiser and the checker share one horizon so that what one
// ignores, none verifies (the 10 Hz replanning re-examines the far part).
//
// Input must be sanitised (sanitize_obstacles in input_checks.hpp). Immutable after construction.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <limits>
#include <vector>

#include "kestrel/common/ellipsoid.hpp"

namespace kestrel::planning {

// How a prediction's semi-axes grow with the obstacle's velocity uncertainty σ (above).
struct UncertaintyGrowth {
  double velocity_sigmas = 0.0;                                      // k: sigmas per second ...
  double sigma_horizon_s = std::numeric_limits<double>::infinity();  // ... for at most T seconds
  double max_m = std::numeric_limits<double>::infinity();            // with growth_mps, at most this
};

// The box a predicted centre stays in (above); the default is no bounds.
struct PredictionBounds {
  Eigen::Vector3d min = Eigen::Vector3d::Constant(-1e300);
  Eigen::Vector3d max = Eigen::Vector3d::Constant(1e300);
  double body_inflation_m = 0.0;  // inflation perception added: the semi-axis less this is the body
  double growth_max_m = std::numeric_limits<double>::infinity();  // growth once at the bounds, at most
  bool reflect = false;           // turn back at the bounds (x, y) instead of stopping there
};

class PredictedObstacles {
 public:
  struct Item {
    Eigen::Vector3d position;  // centre at `stamp`
    Eigen::Vector3d velocity;
    double stamp;
    Eigen::Matrix3d rotation;  // world <- ellipsoid axes
    Eigen::Vector3d axes;      // semi-axes + clearance at `stamp`
    double growth;             // m of semi-axis per s after `stamp` ...
    double sigma_growth;       // ... plus this per s for at most sigma_growth_s ...
    double sigma_growth_s;
    double growth_max;         // ... up to this much
    Eigen::Vector3d lo, hi;    // the centre stays in [lo, hi]
    double bound_time;         // when the centre reaches [lo, hi]'s boundary (+inf: never)
    double speed;              // |velocity|
    double bound_growth_max;   // cap on the growth after bound_time, m
    bool reflect;              // x and y turn back at [lo, hi] (z stops there)
    // *mirror (if given): +1 or -1 per axis, -1 where the centre has turned back an odd number of times.
    Eigen::Vector3d center_at(double t, Eigen::Vector3d* mirror = nullptr) const {
      if (reflect) return reflected_center_at(t, mirror);
      if (mirror) mirror->setOnes();
      return (position + (t - stamp) * velocity).cwiseMax(lo).cwiseMin(hi);
    }
    Eigen::Vector3d reflected_center_at(double t, Eigen::Vector3d* mirror) const;
    double growth_at(double t) const {
      const double dt = std::max(0.0, t - stamp);
      return std::min(growth_max, growth * dt + sigma_growth * std::min(dt, sigma_growth_s)) +
             (t > bound_time ? std::min(bound_growth_max, speed * (t - bound_time)) : 0.0);
    }
    Eigen::Vector3d axes_at(double t) const { return axes.array() + growth_at(t); }
    double radius_at(double t) const { return axes.maxCoeff() + growth_at(t); }
    Eigen::Matrix3d theta_at(double t) const;  // M R diag(1 / axes_at(t)^2) R^T M, M the mirror at t
  };

  PredictedObstacles() = default;
  PredictedObstacles(const std::vector<MovingEllipsoid>& ellipsoids, double extra_clearance_m,
                     double horizon_end_s = std::numeric_limits<double>::infinity(), double growth_mps = 0.0,
                     const PredictionBounds& bounds = {}, const UncertaintyGrowth& uncertainty = {});

  std::size_t size() const { return items_.size(); }
  bool empty() const { return items_.empty(); }
  const Item& operator[](std::size_t j) const { return items_[j]; }
  double horizon_end() const { return horizon_end_s_; }

  double mahalanobis_sq(std::size_t j, const Eigen::Vector3d& p, double t) const {
    const Item& it = items_[j];
    Eigen::Vector3d mirror;
    const Eigen::Vector3d d = p - it.center_at(t, &mirror);
    return offset_mahalanobis_sq(it, d, mirror, t);
  }
  // True if p is inside (<= 1) obstacle j at t; false after the horizon. The centre (a fold
  // when reflecting) is computed once for the sphere test and the metric: the search's hot loop.
  bool collides(std::size_t j, const Eigen::Vector3d& p, double t) const {
    if (t > horizon_end_s_) return false;
    const Item& it = items_[j];
    Eigen::Vector3d mirror;
    const Eigen::Vector3d d = p - it.center_at(t, &mirror);
    const double r = it.radius_at(t);
    if (d.squaredNorm() > r * r) return false;
    return offset_mahalanobis_sq(it, d, mirror, t) <= 1.0;
  }
  // Any obstacle (or any of `subset`); *which (if given) receives the first one hit.
  bool collides(const Eigen::Vector3d& p, double t, int* which = nullptr) const;
  bool collides(const Eigen::Vector3d& p, double t, const std::vector<int>& subset, int* which = nullptr) const;

  // A motion that starts inside obstacles (a walker came at a hovering vehicle, or a prediction
  // grew over it) cannot undo having been there; what it can do is leave. So an obstacle the
  // motion starts inside does not block it for up to kLeaveWithinS after the start, as long as
  // the motion gets no deeper in it than at the start (in the obstacle's own metric at each
  // time); once out, it blocks as usual (the checker drops it from the set: leave_if_outside).
  // Still inside after kLeaveWithinS, or deeper: blocked. kLeaveWithinS is shorter than the
  // planner's 1 s hold check, so a vehicle holding still inside a walker is always unsafe.
  // (A ratio of 0.8 on the start's depth, to let an escape from rest lose a little to a walker
  // while it accelerates, let a hovering vehicle cut back through a passing walker's inflation:
  // with perception's errors, a collision in the corridor dodge, 3 of 5.)
  static constexpr double kLeaveWithinS = 0.8;
  struct StartInside {
    double t0 = 0.0;
    std::vector<int> index;           // ascending
    std::vector<double> start_depth;  // mahalanobis_sq at the start, per index
  };
  // The obstacles containing p at t (none after the horizon).
  StartInside start_inside(const Eigen::Vector3d& p, double t) const;
  // Drops from *s the obstacles p is outside at t: a motion that has left one may not re-enter.
  void leave_if_outside(const Eigen::Vector3d& p, double t, StartInside* s) const;
  // True when p at t is inside an obstacle (all, or those of `subset`), except one the motion
  // started inside and may still be leaving; *which receives the first one hit.
  bool blocks(const Eigen::Vector3d& p, double t, const StartInside& started, const std::vector<int>* subset = nullptr,
              int* which = nullptr) const;

  // Indices of obstacles whose bounding sphere may come within `radius` of `center` at some time
  // in [t0, t1] (clipped to the horizon). Clears *out first.
  void near(const Eigen::Vector3d& center, double radius, double t0, double t1, std::vector<int>* out) const;

 private:
  // (d in the ellipsoid's axes, mirrored as its line is at t) / semi-axes at t, squared.
  static double offset_mahalanobis_sq(const Item& it, const Eigen::Vector3d& d, const Eigen::Vector3d& mirror, double t) {
    const Eigen::Vector3d local = it.rotation.transpose() * d.cwiseProduct(mirror);
    return local.cwiseQuotient(it.axes_at(t)).squaredNorm();
  }

  std::vector<Item> items_;
  double horizon_end_s_ = std::numeric_limits<double>::infinity();
};

}  // namespace kestrel::planning
