// The planner-facing dense voxel grid around the vehicle, as carried by kestrel_msgs/LocalMap
// (map server issue, item 3; API agreed in LOCALGRID_API.md). Plain C++ + Eigen.
//
// Voxel (ix, iy, iz) covers origin + resolution * [ix, ix+1) x [iy, iy+1) x [iz, iz+1) (world, m).
// Bit index b = ix + size_x * (iy + size_y * iz); bit b is (bytes[b / 8] >> (b % 8)) & 1.
// Three bitsets: occupied (believed occupied), inflated (every voxel whose centre is within
// inflation_m of the centre of an occupied voxel, itself included), unknown (never observed).
// Padding bits past the last voxel are always 0.
//
// A LocalGrid owns its bitsets. Const methods may be called from several threads at once;
// writers need exclusive access.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <vector>

namespace kestrel::mapping {

class LocalGrid {
 public:
  static constexpr std::size_t kDefaultMaxVoxels = 64u * 1024u * 1024u;

  // size in voxels; all voxels start free and unknown. Throws std::invalid_argument on a
  // non-positive or non-finite resolution, a non-positive size, a negative or non-finite
  // inflation, a non-finite origin, or more than max_voxels voxels.
  LocalGrid(const Eigen::Vector3d& origin_m, double resolution_m, const Eigen::Vector3i& size, double inflation_m);
  LocalGrid(const Eigen::Vector3d& origin_m, double resolution_m, const Eigen::Vector3i& size, double inflation_m,
            std::size_t max_voxels);

  // From a message's parts; throws std::invalid_argument if a bitset's length isn't ceil(n/8)
  // (or for the constructor's reasons). Padding bits are cleared.
  static LocalGrid from_bits(const Eigen::Vector3d& origin_m, double resolution_m, const Eigen::Vector3i& size,
                             double inflation_m, std::vector<uint8_t> occupied, std::vector<uint8_t> inflated,
                             std::vector<uint8_t> unknown);

  const Eigen::Vector3d& origin() const { return origin_; }
  double resolution() const { return resolution_; }
  const Eigen::Vector3i& size() const { return size_; }
  double inflation() const { return inflation_; }
  std::size_t voxel_count() const { return count_; }
  Eigen::Vector3d max_corner() const { return origin_ + size_.cast<double>() * resolution_; }

  bool index_of(const Eigen::Vector3d& p, Eigen::Vector3i* idx) const;  // false outside (or NaN)
  Eigen::Vector3d center_of(const Eigen::Vector3i& idx) const;
  bool inside(const Eigen::Vector3d& p) const;
  bool contains(const Eigen::Vector3i& i) const {
    return i.x() >= 0 && i.y() >= 0 && i.z() >= 0 && i.x() < size_.x() && i.y() < size_.y() && i.z() < size_.z();
  }
  std::size_t linear_index(const Eigen::Vector3i& i) const {
    return static_cast<std::size_t>(i.x()) +
           static_cast<std::size_t>(size_.x()) * (static_cast<std::size_t>(i.y()) +
                                                  static_cast<std::size_t>(size_.y()) * static_cast<std::size_t>(i.z()));
  }

  // Queries by world point. Outside the grid: occupied/inflated false, unknown true.
  bool occupied(const Eigen::Vector3d& p) const;
  bool inflated(const Eigen::Vector3d& p) const;
  bool unknown(const Eigen::Vector3d& p) const;
  // Same by index (no bounds check in release; assert in debug).
  bool occupied(const Eigen::Vector3i& i) const;
  bool inflated(const Eigen::Vector3i& i) const;
  bool unknown(const Eigen::Vector3i& i) const;

  // True if no voxel the segment a->b passes through (exact voxel traversal, Amanatides & Woo)
  // is inflated (or, with unknown_is_occupied, unknown). Parts of the segment outside the grid
  // count as free. A segment with a non-finite end point is not free.
  bool segment_free(const Eigen::Vector3d& a, const Eigen::Vector3d& b, bool unknown_is_occupied = false) const;

  // Writers (map server, tests, truth rasterisation). set_occupied does not update `inflated`;
  // call update_inflation() after a batch.
  void set_occupied(const Eigen::Vector3i& i, bool occupied);
  void set_unknown(const Eigen::Vector3i& i, bool unknown);
  // Recomputes `inflated` from `occupied` (row-wise bit dilation by a sphere of inflation_m).
  void update_inflation();
  // Sets every voxel free and unknown (inflated cleared).
  void clear();

  const std::vector<uint8_t>& occupied_bits() const { return occupied_; }
  const std::vector<uint8_t>& inflated_bits() const { return inflated_; }
  const std::vector<uint8_t>& unknown_bits() const { return unknown_; }

 private:
  Eigen::Vector3d origin_;
  double resolution_;
  Eigen::Vector3i size_;
  double inflation_;
  std::size_t count_;
  std::vector<uint8_t> occupied_;
  std::vector<uint8_t> inflated_;
  std::vector<uint8_t> unknown_;
};

// Marks every voxel whose box intersects the static world as occupied and known, e.g. from the
// simulator's truth: occupied_box(min_corner, max_corner) answers "does anything static intersect
// this box". Other voxels are left as they are. Searches blocks coarse to fine (a block nothing
// intersects is skipped whole), then calls update_inflation().
void rasterize(LocalGrid* grid,
               const std::function<bool(const Eigen::Vector3d&, const Eigen::Vector3d&)>& occupied_box);

}  // namespace kestrel::mapping
