// An axis-aligned box in the world frame (ENU, metres) the vehicle must stay in. Disabled, it
// contains everything.
#pragma once

#include <Eigen/Core>

namespace kestrel::fc {

struct Geofence {
  bool enabled = false;
  Eigen::Vector3d min_m = Eigen::Vector3d::Constant(-1e6);
  Eigen::Vector3d max_m = Eigen::Vector3d::Constant(1e6);

  bool contains(const Eigen::Vector3d& p) const {
    return !enabled || ((p.array() >= min_m.array()).all() && (p.array() <= max_m.array()).all());
  }
  void validate() const;  // throws std::invalid_argument unless min < max on every axis, finite
};

}  // namespace kestrel::fc
