// Word-aligned bit rows of a voxel grid, for fast dilation (inflation).
//
// The message layout packs all voxels into one bit stream (b = x + sx * (y + sy * z)), so rows
// start at arbitrary bit offsets. Here each x-row (fixed y, z) gets its own ceil(sx / 64) words,
// bit x of a row being bit (x % 64) of word x / 64, which makes shifting a row a few word ops.
// Private to the mapping library.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace kestrel::mapping {

class BitRowLayout {
 public:
  explicit BitRowLayout(const Eigen::Vector3i& size);

  int size_x() const { return sx_; }
  int size_y() const { return sy_; }
  int size_z() const { return sz_; }
  std::size_t words_per_row() const { return words_; }
  std::size_t row_count() const { return static_cast<std::size_t>(sy_) * static_cast<std::size_t>(sz_); }
  std::size_t total_words() const { return words_ * row_count(); }
  std::size_t row_of(int y, int z) const {
    return static_cast<std::size_t>(y) + static_cast<std::size_t>(sy_) * static_cast<std::size_t>(z);
  }
  // Mask of the valid bits of a row's last word.
  uint64_t last_word_mask() const { return last_mask_; }

  // Packed message bytes <-> word rows. pack() overwrites `bytes` (resized to ceil(n / 8)).
  void unpack(const std::vector<uint8_t>& bytes, std::vector<uint64_t>* rows) const;
  void pack(const std::vector<uint64_t>& rows, std::vector<uint8_t>* bytes) const;

 private:
  int sx_, sy_, sz_;
  std::size_t words_;
  uint64_t last_mask_;
};

// The half-widths of a digital ball: for every (dy, dz) with dy^2 + dz^2 <= r^2, the largest w
// with w^2 + dy^2 + dz^2 <= r^2 (r in voxels; a relative tolerance of 1e-9 makes a radius that
// is an exact multiple of the voxel size inclusive despite rounding, e.g. 0.3 m / 0.1 m).
struct BallRow {
  int dy;
  int dz;
  int half_width;
};
std::vector<BallRow> ball_rows(double radius_voxels);

// out = in dilated by the ball of radius_voxels (in voxels); `out` is resized and overwritten.
void dilate_rows_by_sphere(const BitRowLayout& layout, const std::vector<uint64_t>& in, double radius_voxels,
                           std::vector<uint64_t>* out);

}  // namespace kestrel::mapping
