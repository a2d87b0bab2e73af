#include "kestrel/evaluation/voxel_truth.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "kestrel/sim/occupancy.hpp"

namespace kestrel::evaluation {

bool agent_overlaps_box(const sim::AgentState& agent, const sim::Aabb& box, double dilate_m) {
  if (agent.shape == sim::AgentShape::kCylinder) {
    sim::Cylinder c = agent.cylinder();
    c.radius += dilate_m;
    c.z_min -= dilate_m;
    c.z_max += dilate_m;
    return sim::overlaps(box, c);
  }
  // Axis-aligned ellipsoid: scaling each axis by 1 / semi-axis maps it to the unit sphere and the
  // box to a box, so they overlap iff the box's nearest point to the centre is within 1.
  const Eigen::Vector3d a = agent.semi_axes + Eigen::Vector3d::Constant(dilate_m);
  const Eigen::Vector3d lo = (box.min - agent.position).cwiseQuotient(a);
  const Eigen::Vector3d hi = (box.max - agent.position).cwiseQuotient(a);
  const Eigen::Vector3d nearest = Eigen::Vector3d::Zero().cwiseMax(lo).cwiseMin(hi);
  return nearest.squaredNorm() <= 1.0;
}

VoxelTruth::VoxelTruth(const sim::World& world, double resolution_m, const Eigen::Vector3i& key_lo,
                       const Eigen::Vector3i& key_hi, double sweep_margin_m)
    : resolution_(resolution_m), key_lo_(key_lo), key_hi_(key_hi), sweep_margin_m_(sweep_margin_m) {
  if (!(resolution_m > 0.0) || (key_hi.array() < key_lo.array()).any()) {
    throw std::invalid_argument("VoxelTruth: need resolution > 0 and key_lo <= key_hi");
  }
  size_ = key_hi - key_lo + Eigen::Vector3i::Ones();
  const sim::VoxelGrid g = sim::rasterize_static_overlap(world, key_lo.cast<double>() * resolution_m, resolution_m, size_);
  flags_.resize(g.cells.size());
  for (std::size_t i = 0; i < g.cells.size(); ++i) flags_[i] = g.cells[i] ? kStatic : 0;
}

sim::Aabb VoxelTruth::box_of(const Eigen::Vector3i& key) const {
  sim::Aabb b;
  b.min = key.cast<double>() * resolution_;
  b.max = (key + Eigen::Vector3i::Ones()).cast<double>() * resolution_;
  return b;
}

bool VoxelTruth::near_static(const Eigen::Vector3i& key) const {
  for (int dz = -1; dz <= 1; ++dz)
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        const Eigen::Vector3i k = key + Eigen::Vector3i(dx, dy, dz);
        if (contains(k) && (flags(k) & kStatic)) return true;
      }
  return false;
}

bool VoxelTruth::agent_here(const std::vector<sim::AgentState>& agents, const Eigen::Vector3i& key) const {
  const sim::Aabb box = box_of(key);
  for (const sim::AgentState& a : agents) {
    if (agent_overlaps_box(a, box, sweep_margin_m_)) return true;
  }
  return false;
}

void VoxelTruth::add_agents(const std::vector<sim::AgentState>& agents) {
  const double inv = 1.0 / resolution_;
  for (const sim::AgentState& a : agents) {
    const Eigen::Vector3d half = a.semi_axes + Eigen::Vector3d::Constant(sweep_margin_m_);
    Eigen::Vector3i lo, hi;
    for (int k = 0; k < 3; ++k) {
      lo[k] = std::max(key_lo_[k], static_cast<int>(std::floor((a.position[k] - half[k]) * inv)));
      hi[k] = std::min(key_hi_[k], static_cast<int>(std::floor((a.position[k] + half[k]) * inv)));
    }
    for (int z = lo.z(); z <= hi.z(); ++z)
      for (int y = lo.y(); y <= hi.y(); ++y)
        for (int x = lo.x(); x <= hi.x(); ++x) {
          const Eigen::Vector3i key(x, y, z);
          std::uint8_t& f = flags_[index(key)];
          if (!(f & kSwept) && agent_overlaps_box(a, box_of(key), sweep_margin_m_)) f |= kSwept;
        }
  }
}

void VoxelTruth::add_view(const std::vector<float>& true_depth_m, const PinholeCamera& camera,
                          const Eigen::Isometry3d& T_world_camera, const DepthScanConfig& limits,
                          const KeyRange* grid) {
  if (true_depth_m.size() != static_cast<std::size_t>(camera.width) * camera.height) {
    throw std::invalid_argument("VoxelTruth::add_view: true depth does not match the camera");
  }
  const Eigen::Matrix3d R = T_world_camera.linear();
  const Eigen::Vector3d o = T_world_camera.translation();
  const double z_cut = limits.floor_z_m + limits.ground_cut_m;
  const double inv = 1.0 / resolution_;
  // Per pixel: is it a kept return (and where)? Marks kSeenSurface on the way.
  std::vector<float> kept_depth(true_depth_m.size(), 0.0f);  // 0 = no kept return
  for (int v = 0; v < camera.height; ++v) {
    for (int u = 0; u < camera.width; ++u) {
      const std::size_t i = static_cast<std::size_t>(v) * camera.width + u;
      const double d = true_depth_m[i];
      if (!(d >= limits.min_depth_m && d <= limits.max_depth_m)) continue;
      const Eigen::Vector3d p = o + R * (camera.ray(u, v) * d);
      if (p.z() < z_cut) continue;
      kept_depth[i] = static_cast<float>(d);
      const Eigen::Vector3i key(static_cast<int>(std::floor(p.x() * inv)), static_cast<int>(std::floor(p.y() * inv)),
                                static_cast<int>(std::floor(p.z() * inv)));
      if (contains(key)) flags_[index(key)] |= (grid && grid->contains(key)) ? kSeenSurface | kSeenSurfaceInGrid : kSeenSurface;
    }
  }
  // The view's box: the optical centre and the four corners of the far plane.
  sim::Aabb view;
  view.extend(o);
  for (int u : {0, camera.width - 1})
    for (int v : {0, camera.height - 1}) view.extend(o + R * (camera.ray(u, v) * limits.max_depth_m));
  Eigen::Vector3i lo, hi;
  for (int k = 0; k < 3; ++k) {
    lo[k] = std::max(key_lo_[k], static_cast<int>(std::floor(view.min[k] * inv)));
    hi[k] = std::min(key_hi_[k], static_cast<int>(std::floor(view.max[k] * inv)));
    if (lo[k] > hi[k]) return;
  }
  const double half_diagonal = 0.5 * std::sqrt(3.0) * resolution_;
  const Eigen::Matrix3d Rt = R.transpose();
  for (int z = lo.z(); z <= hi.z(); ++z)
    for (int y = lo.y(); y <= hi.y(); ++y)
      for (int x = lo.x(); x <= hi.x(); ++x) {
        const Eigen::Vector3d c = (Eigen::Vector3d(x, y, z) + Eigen::Vector3d::Constant(0.5)) * resolution_;
        const Eigen::Vector3d q = Rt * (c - o);
        if (!(q.z() > limits.min_depth_m && q.z() <= limits.max_depth_m)) continue;
        const long u = std::lround(camera.fx * q.x() / q.z() + camera.cx);
        const long v = std::lround(camera.fy * q.y() / q.z() + camera.cy);
        if (u < 0 || v < 0 || u >= camera.width || v >= camera.height) continue;
        const float d = kept_depth[static_cast<std::size_t>(v) * camera.width + static_cast<std::size_t>(u)];
        if (d > 0.0f && q.z() + half_diagonal < d) {
          const Eigen::Vector3i key(x, y, z);
          flags_[index(key)] |= (grid && grid->contains(key)) ? kSeenFree | kSeenFreeInGrid : kSeenFree;
        }
      }
}

}  // namespace kestrel::evaluation
