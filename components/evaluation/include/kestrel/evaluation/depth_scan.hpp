// A depth image as the Scan perception sends the map server (paper §III, first steps; map
// server issue: "its tests may feed those from the simulator's ground truth until perception
// lands"). For the map server's tests, benchmarks and the truth-fed scan publisher only.
//
// What it does, in perception's order and with its defaults (config/perception.yaml):
//   1. every pixel_stride-th pixel (u = column, v = row; integer coordinates are pixel centres)
//      with a depth in [min_depth_m, max_depth_m] is back-projected with the pinhole model and
//      moved into the world with T_world_camera; farther returns are dropped, not cut;
//   2. points lower than floor_z_m + ground_cut_m are ground and dropped;
//   3. a voxel filter: space is cut into cubes of voxel_m aligned to the world origin, each cube
//      with at least min_points_per_voxel points becomes one point, their mean (output in the
//      order cubes are first hit: deterministic).
// The Scan's sensor origin is the camera's optical centre; its max_range_m is the longest ray a
// kept point can have (max_depth_m times the ray length of the image's corner pixel), so every
// point sent marks its cell; classes are left empty (TruthObstacles fills them).
// Not thread safe (buffers are reused: no allocation once warm).
#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Geometry>

#include "kestrel/common/camera.hpp"
#include "kestrel/mapping/inputs.hpp"

namespace kestrel::evaluation {

struct DepthScanConfig {
  int pixel_stride = 1;         // 1 = all 848 x 480 pixels
  double min_depth_m = 0.3;     // along the optical axis
  double max_depth_m = 5.0;     // farther returns are dropped
  double floor_z_m = 0.0;
  double ground_cut_m = 0.15;   // points below floor_z_m + this are ground
  double voxel_m = 0.1;
  int min_points_per_voxel = 2;
  void validate() const;        // throws std::invalid_argument naming the field
};

class DepthScanBuilder {
 public:
  explicit DepthScanBuilder(const DepthScanConfig& config);

  // depth_mm: camera.width x camera.height, row-major, millimetres, 0 = no return.
  void build(const std::uint16_t* depth_mm, const PinholeCamera& camera, const Eigen::Isometry3d& T_world_camera,
             std::uint32_t frame_index, double stamp_s, mapping::Scan* scan);

  // Of the last build: back-projected points kept before the voxel filter.
  std::size_t raw_points() const { return raw_points_; }
  const DepthScanConfig& config() const { return config_; }

 private:
  struct Cell {
    Eigen::Vector3d sum;
    std::uint32_t count;
  };
  std::uint32_t cell_of(const Eigen::Vector3i& key);

  DepthScanConfig config_;
  std::vector<std::uint64_t> slot_keys_;     // open addressing, key + 1 (0 = empty)
  std::vector<std::uint32_t> slot_cells_;
  std::vector<std::uint32_t> used_slots_;    // to reset only what was used
  std::vector<Cell> cells_;
  std::size_t raw_points_ = 0;
};

}  // namespace kestrel::evaluation
