#include "kestrel/perception/voxel_filter.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "kestrel/common/hash.hpp"

namespace kestrel::perception {
namespace {

// 21 bits per axis around an offset: +-1 048 575 voxels, i.e. +-104 km at 0.1 m.
constexpr std::int64_t kOffset = 1 << 20;

inline std::uint64_t pack(std::int64_t ix, std::int64_t iy, std::int64_t iz) {
  return (static_cast<std::uint64_t>(ix + kOffset) << 42) | (static_cast<std::uint64_t>(iy + kOffset) << 21) |
         static_cast<std::uint64_t>(iz + kOffset);
}

}  // namespace

VoxelFilter::VoxelFilter(const VoxelFilterConfig& config) : config_(config) {
  if (!(config.voxel_size_m > 0.0)) throw std::invalid_argument("VoxelFilter: voxel_size_m must be positive");
  if (config.min_points_per_voxel < 1) throw std::invalid_argument("VoxelFilter: min_points_per_voxel must be >= 1");
  inverse_size_ = static_cast<float>(1.0 / config.voxel_size_m);
}

void VoxelFilter::filter(const std::vector<Eigen::Vector3f>& points, std::vector<Eigen::Vector3f>* centroids,
                         std::vector<std::uint32_t>* counts, std::vector<Eigen::Vector2f>* z_ranges) {
  centroids->clear();
  counts->clear();
  if (z_ranges != nullptr) z_ranges->clear();
  cells_.clear();
  std::size_t capacity = 1024;
  while (capacity < 2 * points.size()) capacity *= 2;
  if (table_.size() < capacity) {
    table_.assign(capacity, Slot{});
    generation_ = 0;
  }
  const std::size_t mask = table_.size() - 1;
  if (++generation_ == 0) {  // wrapped: stale generations could alias, so clear once
    table_.assign(table_.size(), Slot{});
    generation_ = 1;
  }

  // Depth images are scanned row by row, so consecutive points usually share a voxel.
  std::uint64_t last_key = ~0ULL;
  std::uint32_t last_cell = 0;
  for (const Eigen::Vector3f& p : points) {
    const auto ix = static_cast<std::int64_t>(std::floor(p.x() * inverse_size_));
    const auto iy = static_cast<std::int64_t>(std::floor(p.y() * inverse_size_));
    const auto iz = static_cast<std::int64_t>(std::floor(p.z() * inverse_size_));
    const std::uint64_t key = pack(ix, iy, iz);
    std::uint32_t cell;
    if (key == last_key) {
      cell = last_cell;
    } else {
      std::size_t s = splitmix64_mix(key) & mask;
      while (true) {
        Slot& slot = table_[s];
        if (slot.generation != generation_) {
          slot.generation = generation_;
          slot.key = key;
          slot.cell = static_cast<std::uint32_t>(cells_.size());
          cells_.push_back(Cell{Eigen::Vector3d::Zero(), 0, p.z(), p.z()});
          cell = slot.cell;
          break;
        }
        if (slot.key == key) {
          cell = slot.cell;
          break;
        }
        s = (s + 1) & mask;
      }
      last_key = key;
      last_cell = cell;
    }
    Cell& c = cells_[cell];
    c.sum += p.cast<double>();
    ++c.count;
    c.z_lo = std::min(c.z_lo, p.z());
    c.z_hi = std::max(c.z_hi, p.z());
  }

  const auto min_count = static_cast<std::uint32_t>(config_.min_points_per_voxel);
  centroids->reserve(cells_.size());
  counts->reserve(cells_.size());
  for (const Cell& c : cells_) {
    if (c.count < min_count) continue;
    centroids->push_back((c.sum / c.count).cast<float>());
    counts->push_back(c.count);
    if (z_ranges != nullptr) z_ranges->emplace_back(c.z_lo, c.z_hi);
  }
}

}  // namespace kestrel::perception
