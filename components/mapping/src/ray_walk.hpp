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
  for (int i = 1; i < n; ++i) {
    int axis = tmax[0] <= tmax[1] ? 0 : 1;
    if (tmax[2] < tmax[axis]) axis = 2;
    if (--remaining[axis] == 0) {
      tmax[axis] = std::numeric_limits<double>::infinity();
    } else {
      tmax[axis] += tdelta[axis];
    }
    if (!walker.advance(axis, step[axis])) return;
  }
}

}  // namespace kestrel::mapping
