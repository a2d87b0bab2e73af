// The voxel traversal both maps use, so that they update the very same cells (private).
//
// Keys are integer lattice coordinates floor(x / resolution), OctoMap's coordToKey without its
// +32768 offset. A ray from o to e visits the cells from key(o) up to but not including key(e)
// (OctoMap's computeRayKeys: the end cell is marked or, for a max-range ray, left alone),
// stepping one axis at a time (Amanatides & Woo) in lattice units. An axis that has reached
// key(e) is never stepped again, so the walk is exactly |key(e) - key(o)|_1 - 1 steps long,
// stays in the box between the two keys, and ends next to key(e) whatever the rounding.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <cstdlib>
#include <limits>

namespace kestrel::mapping {

// Keys must stay well inside int; callers keep |x / resolution| below this.
constexpr double kMaxKeyMagnitude = 1 << 29;

inline Eigen::Vector3i key_of(const Eigen::Vector3d& p, double inv_res) {
  return Eigen::Vector3i(static_cast<int>(std::floor(p.x() * inv_res)), static_cast<int>(std::floor(p.y() * inv_res)),
                         static_cast<int>(std::floor(p.z() * inv_res)));
}

// Walker: bool begin(const Eigen::Vector3i& first_key); bool advance(int axis, int step).
// Returning false stops the walk (e.g. on leaving a bounded grid).
template <class Walker>
inline void walk_ray(const Eigen::Vector3d& origin, const Eigen::Vector3d& end, const Eigen::Vector3i& key_origin,
                     const Eigen::Vector3i& key_end, double inv_res, Walker& walker) {
  int remaining[3];
  int n = 0;
  for (int k = 0; k < 3; ++k) {
    remaining[k] = std::abs(key_end[k] - key_origin[k]);
    n += remaining[k];
  }
  if (n == 0) return;  // the ray ends in its own start cell: nothing to free
  int step[3];
  double tmax[3];
  double tdelta[3];
  for (int k = 0; k < 3; ++k) {
    const double u0 = origin[k] * inv_res;
    const double d = end[k] * inv_res - u0;
    if (remaining[k] == 0) {
      step[k] = 0;
      tmax[k] = std::numeric_limits<double>::infinity();
      tdelta[k] = 0.0;
    } else if (key_end[k] > key_origin[k]) {
      step[k] = 1;
      tmax[k] = (key_origin[k] + 1 - u0) / d;
      tdelta[k] = 1.0 / d;
    } else {
      step[k] = -1;
      tmax[k] = (key_origin[k] - u0) / d;
      tdelta[k] = -1.0 / d;
    }
  }
  if (!walker.begin(key_origin)) return;
  // Scalars and branches, measured 3x faster than a branch-free table lookup over the arrays
  // (whose stores and reloads of tmax[axis] lengthen the loop-carried dependency).
  constexpr double kInf = std::numeric_limits<double>::infinity();
  double t0 = tmax[0], t1 = tmax[1], t2 = tmax[2];
  int r0 = remaining[0], r1 = remaining[1], r2 = remaining[2];
  for (int i = 1; i < n; ++i) {
    bool go_on;
    if (t0 < t1 && t0 < t2) {
      t0 = --r0 == 0 ? kInf : t0 + tdelta[0];  // an axis that has reached key_end never steps again
      go_on = walker.advance(0, step[0]);
    } else if (t1 < t2) {
      t1 = --r1 == 0 ? kInf : t1 + tdelta[1];
      go_on = walker.advance(1, step[1]);
    } else {
      t2 = --r2 == 0 ? kInf : t2 + tdelta[2];
      go_on = walker.advance(2, step[2]);
    }
    if (!go_on) return;
  }
}

}  // namespace kestrel::mapping
