// Which cells Re-Free touches (paper §III-C), identically for both maps (private).
//   - the current ellipsoid (inflation included): every cell whose centre is inside it, unless
//     the obstacle is lost this frame (then the ellipsoid is only a prediction and is skipped);
//   - every history footprint box: every cell the closed box touches, so every cell that one
//     of the cluster's points (all inside its bounding box) could have marked is covered.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>

#include "kestrel/mapping/inputs.hpp"
#include "kestrel/mapping/map_types.hpp"

namespace kestrel::mapping {

struct KeyBox {
  Eigen::Vector3i lo;  // inclusive
  Eigen::Vector3i hi;  // inclusive
};

inline bool refree_applies(const TrackedObstacle& ob, const RefreeConfig& cfg) {
  return cfg.enabled && ob.classification == PointClass::kDynamic && (ob.class_final || !cfg.require_final_class);
}

namespace detail {
inline bool clip_keys(const Eigen::Vector3d& lo_m, const Eigen::Vector3d& hi_m, double inv_res, const KeyBox& clip,
                      KeyBox* out) {
  for (int k = 0; k < 3; ++k) {
    out->lo[k] = std::max(clip.lo[k], static_cast<int>(std::floor(lo_m[k] * inv_res)));
    out->hi[k] = std::min(clip.hi[k], static_cast<int>(std::floor(hi_m[k] * inv_res)));
    if (out->lo[k] > out->hi[k]) return false;
  }
  return true;
}
}  // namespace detail

// visit(key) for every Re-Free cell of `ob` within `clip` (cells may repeat across boxes).
// Geometry that is not finite, negative or larger than cfg.max_half_extent_m is skipped and
// counted in result->invalid_skipped. The clip box must lie within +-kMaxKeyMagnitude.
template <class Visit>
void for_each_refree_key(const TrackedObstacle& ob, double stamp_s, double resolution_m, const RefreeConfig& cfg,
                         const KeyBox& clip, Visit&& visit, RefreeResult* result) {
  const double inv_res = 1.0 / resolution_m;
  const auto sane = [&](const Eigen::Vector3d& center, const Eigen::Vector3d& half) {
    return center.allFinite() && half.allFinite() && (half.array() >= 0.0).all() &&
           (half.array() <= cfg.max_half_extent_m).all() && (center.array().abs() < 1e7).all();
  };
  if (!ob.lost) {
    const MovingEllipsoid& e = ob.ellipsoid;
    const Eigen::Vector3d c = e.center_at(stamp_s);
    const Eigen::Matrix3d& R = e.rotation;
    // Axis-aligned half extents of the rotated ellipsoid: sqrt(sum_j (R_kj a_j)^2).
    const Eigen::Vector3d half = (R.array().square().matrix() * e.semi_axes.array().square().matrix()).cwiseSqrt();
    if (sane(c, half) && R.allFinite() && (e.semi_axes.array() > 0.0).all()) {
      const Eigen::Matrix3d theta = e.theta();
      KeyBox box;
      if (detail::clip_keys(c - half, c + half, inv_res, clip, &box)) {
        for (int z = box.lo.z(); z <= box.hi.z(); ++z)
          for (int y = box.lo.y(); y <= box.hi.y(); ++y)
            for (int x = box.lo.x(); x <= box.hi.x(); ++x) {
              const Eigen::Vector3d q = (Eigen::Vector3d(x, y, z) + Eigen::Vector3d::Constant(0.5)) * resolution_m - c;
              if (q.dot(theta * q) <= 1.0) visit(Eigen::Vector3i(x, y, z));
            }
      }
    } else {
      ++result->invalid_skipped;
    }
  }
  for (const FootprintBox& f : ob.history) {
    if (!sane(f.center_m, f.half_extent_m)) {
      ++result->invalid_skipped;
      continue;
    }
    KeyBox box;
    if (!detail::clip_keys(f.center_m - f.half_extent_m, f.center_m + f.half_extent_m, inv_res, clip, &box)) continue;
    for (int z = box.lo.z(); z <= box.hi.z(); ++z)
      for (int y = box.lo.y(); y <= box.hi.y(); ++y)
        for (int x = box.lo.x(); x <= box.hi.x(); ++x) visit(Eigen::Vector3i(x, y, z));
  }
}

}  // namespace kestrel::mapping
