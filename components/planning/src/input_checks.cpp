#include "kestrel/planning/input_checks.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>

namespace kestrel::planning {

bool all_finite(const Eigen::Vector3d& v) { return std::isfinite(v.x()) && std::isfinite(v.y()) && std::isfinite(v.z()); }

std::string ObstacleSanitizeReport::describe() const {
  if (total() == 0) return {};
  std::string s = "obstacles:";
  if (dropped) s += " " + std::to_string(dropped) + " dropped (no finite position)";
  if (repaired_axes) s += " " + std::to_string(repaired_axes) + " with degenerate axes enlarged";
  if (repaired_rotation) s += " " + std::to_string(repaired_rotation) + " with a bad rotation made spheres";
  if (unknown_velocity) s += " " + std::to_string(unknown_velocity) + " with a bad velocity held still";
  return s;
}

std::vector<MovingEllipsoid> sanitize_obstacles(const std::vector<MovingEllipsoid>& in,
                                                const ObstacleSanitizeConfig& cfg, ObstacleSanitizeReport* report) {
  ObstacleSanitizeReport local;
  ObstacleSanitizeReport& r = report ? *report : local;
  r = ObstacleSanitizeReport{};
  std::vector<MovingEllipsoid> out;
  out.reserve(in.size());
  for (MovingEllipsoid e : in) {
    if (!all_finite(e.position) || !std::isfinite(e.stamp)) {
      ++r.dropped;
      continue;
    }
    // Axes.
    bool axes_bad = false;
    double largest_valid = 0.0;
    for (int k = 0; k < 3; ++k)
      if (std::isfinite(e.semi_axes[k])) largest_valid = std::max(largest_valid, e.semi_axes[k]);
    for (int k = 0; k < 3; ++k) {
      const double a = e.semi_axes[k];
      if (!std::isfinite(a)) {
        e.semi_axes[k] = std::max(cfg.min_semi_axis_m, largest_valid);
        axes_bad = true;
      } else if (a < cfg.min_semi_axis_m) {
        e.semi_axes[k] = cfg.min_semi_axis_m;
        axes_bad = true;
      }
    }
    if (axes_bad) ++r.repaired_axes;
    // Rotation: finite, orthonormal, right-handed.
    const Eigen::Matrix3d& rot = e.rotation;
    const bool rot_ok = rot.allFinite() && (rot.transpose() * rot - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() < 1e-3 &&
                        rot.determinant() > 0.0;
    if (!rot_ok) {
      e.rotation.setIdentity();
      e.semi_axes.setConstant(e.semi_axes.maxCoeff());
      ++r.repaired_rotation;
    }
    if (!all_finite(e.velocity) || e.velocity.norm() > cfg.max_speed_mps) {
      e.velocity.setZero();
      ++r.unknown_velocity;
    }
    out.push_back(e);
  }
  return out;
}

}  // namespace kestrel::planning
