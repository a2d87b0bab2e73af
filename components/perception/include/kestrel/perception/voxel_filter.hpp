// Voxel-grid down-sampling with a point-count outlier test (paper §III: "filter to reduce
// sensor noise and lower computational overhead").
//
// Space is cut into cubes of voxel_size_m aligned to the world origin; each cube holding at
// least min_points_per_voxel input points becomes one output point, the mean of its points,
// with that count as its weight. A cube hit by fewer points (a lone flying pixel, speckle) is
// dropped. Output order is the order in which cubes are first hit, so the result is
// deterministic. The hash table and buffers are reused between calls (no allocation once
// warm). Not thread safe. Hashing instead of PCL's VoxelGrid, which sorts every point each
// frame, costs one table probe per point and keeps PCL out of this library's build.
#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Core>

namespace kestrel::perception {

struct VoxelFilterConfig {
  double voxel_size_m = 0.1;
  int min_points_per_voxel = 2;
};

class VoxelFilter {
 public:
  explicit VoxelFilter(const VoxelFilterConfig& config);  // throws std::invalid_argument

  // Points must be finite and within +-100 km of the origin. z_ranges (optional): the lowest
  // and highest z of each output voxel's points, for cluster heights finer than a voxel.
  void filter(const std::vector<Eigen::Vector3f>& points, std::vector<Eigen::Vector3f>* centroids,
              std::vector<std::uint32_t>* counts, std::vector<Eigen::Vector2f>* z_ranges = nullptr);

 private:
  struct Slot {
    std::uint64_t key = 0;
    std::uint32_t generation = 0;
    std::uint32_t cell = 0;
  };
  struct Cell {
    Eigen::Vector3d sum;
    std::uint32_t count;
    float z_lo;
    float z_hi;
  };
  VoxelFilterConfig config_;
  float inverse_size_;
  std::vector<Slot> table_;
  std::vector<Cell> cells_;
  std::uint32_t generation_ = 0;
};

}  // namespace kestrel::perception
