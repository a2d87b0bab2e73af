#include "kestrel/evaluation/depth_scan.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "kestrel/common/hash.hpp"

namespace kestrel::evaluation {
namespace {

constexpr int kKeyBits = 21;
constexpr int kKeyOffset = 1 << (kKeyBits - 1);  // keys in [-2^20, 2^20): +-100 km at 0.1 m

std::uint64_t pack(const Eigen::Vector3i& k) {
  return static_cast<std::uint64_t>(k.x() + kKeyOffset) | (static_cast<std::uint64_t>(k.y() + kKeyOffset) << kKeyBits) |
         (static_cast<std::uint64_t>(k.z() + kKeyOffset) << (2 * kKeyBits));
}

}  // namespace

void DepthScanConfig::validate() const {
  const auto fail = [](const std::string& what) { throw std::invalid_argument("DepthScanConfig: " + what); };
  if (pixel_stride < 1) fail("pixel_stride must be >= 1");
  if (!(min_depth_m >= 0.0 && max_depth_m > min_depth_m && std::isfinite(max_depth_m))) {
    fail("need 0 <= min_depth_m < max_depth_m, finite");
  }
  if (!std::isfinite(floor_z_m) || !std::isfinite(ground_cut_m)) fail("floor_z_m and ground_cut_m must be finite");
  if (!(voxel_m > 0.0 && std::isfinite(voxel_m))) fail("voxel_m must be positive");
  if (min_points_per_voxel < 1) fail("min_points_per_voxel must be >= 1");
}

DepthScanBuilder::DepthScanBuilder(const DepthScanConfig& config) : config_(config) {
  config_.validate();
  slot_keys_.assign(1u << 16, 0);
  slot_cells_.assign(slot_keys_.size(), 0);
}

std::uint32_t DepthScanBuilder::cell_of(const Eigen::Vector3i& key) {
  if (2 * (cells_.size() + 1) > slot_keys_.size()) {  // keep the load under one half
    std::vector<std::uint64_t> keys(slot_keys_.size() * 2, 0);
    std::vector<std::uint32_t> cells(keys.size(), 0);
    const std::size_t mask = keys.size() - 1;
    std::vector<std::uint32_t> used;
    used.reserve(used_slots_.size());
    for (std::uint32_t s : used_slots_) {
      std::size_t i = splitmix64_mix(slot_keys_[s]) & mask;
      while (keys[i] != 0) i = (i + 1) & mask;
      keys[i] = slot_keys_[s];
      cells[i] = slot_cells_[s];
      used.push_back(static_cast<std::uint32_t>(i));
    }
    slot_keys_.swap(keys);
    slot_cells_.swap(cells);
    used_slots_.swap(used);
  }
  const std::uint64_t k = pack(key) + 1;
  const std::size_t mask = slot_keys_.size() - 1;
  std::size_t i = splitmix64_mix(k) & mask;
  while (slot_keys_[i] != 0) {
    if (slot_keys_[i] == k) return slot_cells_[i];
    i = (i + 1) & mask;
  }
  slot_keys_[i] = k;
  slot_cells_[i] = static_cast<std::uint32_t>(cells_.size());
  used_slots_.push_back(static_cast<std::uint32_t>(i));
  cells_.push_back(Cell{Eigen::Vector3d::Zero(), 0});
  return slot_cells_[i];
}

void DepthScanBuilder::build(const std::uint16_t* depth_mm, const PinholeCamera& camera,
                             const Eigen::Isometry3d& T_world_camera, std::uint32_t frame_index, double stamp_s,
                             mapping::Scan* scan) {
  for (std::uint32_t s : used_slots_) slot_keys_[s] = 0;
  used_slots_.clear();
  cells_.clear();
  raw_points_ = 0;

  const Eigen::Matrix3d R = T_world_camera.linear();
  const Eigen::Vector3d o = T_world_camera.translation();
  const double inv_voxel = 1.0 / config_.voxel_m;
  const double z_cut = config_.floor_z_m + config_.ground_cut_m;
  const double key_limit = static_cast<double>(kKeyOffset - 1);
  for (int v = 0; v < camera.height; v += config_.pixel_stride) {
    const std::uint16_t* row = depth_mm + static_cast<std::size_t>(v) * static_cast<std::size_t>(camera.width);
    const Eigen::Vector3d row_dir = R.col(1) * ((v - camera.cy) / camera.fy) + R.col(2);
    for (int u = 0; u < camera.width; u += config_.pixel_stride) {
      if (row[u] == 0) continue;
      const double z = 1e-3 * row[u];
      if (z < config_.min_depth_m || z > config_.max_depth_m) continue;
      const Eigen::Vector3d p = o + z * (row_dir + R.col(0) * ((u - camera.cx) / camera.fx));
      if (p.z() < z_cut) continue;
      const Eigen::Vector3d q = p * inv_voxel;
      if ((q.array().abs() >= key_limit).any()) continue;
      ++raw_points_;
      const Eigen::Vector3i key(static_cast<int>(std::floor(q.x())), static_cast<int>(std::floor(q.y())),
                                static_cast<int>(std::floor(q.z())));
      Cell& c = cells_[cell_of(key)];
      c.sum += p;
      ++c.count;
    }
  }

  scan->frame_index = frame_index;
  scan->stamp_s = stamp_s;
  scan->sensor_origin_m = o;
  // Every point kept is a real return: its ray must mark its cell. A point at optical depth
  // max_depth_m off the axis is farther than max_depth_m from the origin (x 1.22 in the D455's
  // corners), so the range is the longest ray a kept point can have (the voxel means lie within
  // it too: a ball is convex).
  double widest = 0.0;
  for (int u : {0, camera.width - 1})
    for (int v : {0, camera.height - 1}) widest = std::max(widest, camera.ray(u, v).norm());
  scan->max_range_m = config_.max_depth_m * widest * (1.0 + 1e-9);
  scan->classes.clear();
  scan->points_m.clear();
  for (const Cell& c : cells_) {
    if (c.count < static_cast<std::uint32_t>(config_.min_points_per_voxel)) continue;
    scan->points_m.push_back((c.sum / static_cast<double>(c.count)).cast<float>());
  }
}

}  // namespace kestrel::evaluation
