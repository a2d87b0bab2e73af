#include "bit_rows.hpp"

#include <algorithm>
#include <cmath>

namespace kestrel::mapping {
namespace {

// n (<= 64) bits of a little-endian bit stream starting at bit `bit`.
uint64_t read_bits(const std::vector<uint8_t>& bytes, std::size_t bit, int n) {
  const std::size_t first = bit >> 3;
  const int shift = static_cast<int>(bit & 7);
  const int needed = (shift + n + 7) / 8;  // bytes that hold the n bits, at most 9
  uint64_t low = 0;
  for (int i = 0; i < needed && i < 8; ++i) low |= static_cast<uint64_t>(bytes[first + i]) << (8 * i);
  uint64_t value = low >> shift;
  if (needed == 9) value |= static_cast<uint64_t>(bytes[first + 8]) << (64 - shift);
  return n == 64 ? value : value & ((uint64_t{1} << n) - 1);
}

// ORs the n low bits of value into the stream at bit `bit`.
void or_bits(std::vector<uint8_t>* bytes, std::size_t bit, uint64_t value, int n) {
  if (value == 0) return;
  const std::size_t first = bit >> 3;
  const int shift = static_cast<int>(bit & 7);
  const int needed = (shift + n + 7) / 8;
  const uint64_t low = value << shift;
  for (int i = 0; i < needed && i < 8; ++i) (*bytes)[first + i] |= static_cast<uint8_t>(low >> (8 * i));
  if (needed == 9) (*bytes)[first + 8] |= static_cast<uint8_t>(value >> (64 - shift));
}

// dst |= src shifted by s bits towards higher x (s > 0) or lower x (s < 0), within one row.
void or_shifted(const uint64_t* src, std::size_t words, int s, uint64_t* dst) {
  const std::size_t q = static_cast<std::size_t>(std::abs(s)) / 64;
  const int b = std::abs(s) % 64;
  if (q >= words) return;
  if (s > 0) {
    for (std::size_t i = words; i-- > q;) {
      uint64_t v = src[i - q] << b;
      if (b != 0 && i - q >= 1) v |= src[i - q - 1] >> (64 - b);
      dst[i] |= v;
    }
  } else {
    for (std::size_t i = 0; i + q < words; ++i) {
      uint64_t v = src[i + q] >> b;
      if (b != 0 && i + q + 1 < words) v |= src[i + q + 1] << (64 - b);
      dst[i] |= v;
    }
  }
}

bool in_ball(long n_sq, double r_sq) { return static_cast<double>(n_sq) <= r_sq + 1e-9 * std::max(1.0, r_sq); }

}  // namespace

BitRowLayout::BitRowLayout(const Eigen::Vector3i& size)
    : sx_(size.x()), sy_(size.y()), sz_(size.z()), words_((static_cast<std::size_t>(size.x()) + 63) / 64) {
  const int tail = sx_ % 64;
  last_mask_ = tail == 0 ? ~uint64_t{0} : (uint64_t{1} << tail) - 1;
}

void BitRowLayout::unpack(const std::vector<uint8_t>& bytes, std::vector<uint64_t>* rows) const {
  rows->assign(total_words(), 0);
  const std::size_t n_rows = row_count();
  for (std::size_t r = 0; r < n_rows; ++r) {
    const std::size_t start = r * static_cast<std::size_t>(sx_);
    for (std::size_t w = 0; w < words_; ++w) {
      const int n = std::min<int>(64, sx_ - static_cast<int>(64 * w));
      (*rows)[r * words_ + w] = read_bits(bytes, start + 64 * w, n);
    }
  }
}

void BitRowLayout::pack(const std::vector<uint64_t>& rows, std::vector<uint8_t>* bytes) const {
  const std::size_t count = static_cast<std::size_t>(sx_) * row_count();
  bytes->assign((count + 7) / 8, 0);
  const std::size_t n_rows = row_count();
  for (std::size_t r = 0; r < n_rows; ++r) {
    const std::size_t start = r * static_cast<std::size_t>(sx_);
    for (std::size_t w = 0; w < words_; ++w) {
      const int n = std::min<int>(64, sx_ - static_cast<int>(64 * w));
      const uint64_t mask = n == 64 ? ~uint64_t{0} : (uint64_t{1} << n) - 1;
      or_bits(bytes, start + 64 * w, rows[r * words_ + w] & mask, n);
    }
  }
}

std::vector<BallRow> ball_rows(double radius_voxels) {
  std::vector<BallRow> rows;
  const double r_sq = radius_voxels * radius_voxels;
  const int reach = static_cast<int>(std::floor(radius_voxels + 1e-9)) + 1;
  for (int dz = -reach; dz <= reach; ++dz) {
    for (int dy = -reach; dy <= reach; ++dy) {
      const long base = static_cast<long>(dy) * dy + static_cast<long>(dz) * dz;
      if (!in_ball(base, r_sq)) continue;
      int w = 0;
      while (in_ball(base + static_cast<long>(w + 1) * (w + 1), r_sq)) ++w;
      rows.push_back({dy, dz, w});
    }
  }
  return rows;
}

void dilate_rows_by_sphere(const BitRowLayout& layout, const std::vector<uint64_t>& in, double radius_voxels,
                           std::vector<uint64_t>* out) {
  const std::size_t words = layout.words_per_row();
  out->assign(layout.total_words(), 0);
  const std::vector<BallRow> ball = ball_rows(radius_voxels);
  int max_w = 0;
  for (const BallRow& r : ball) max_w = std::max(max_w, r.half_width);

  // dilated[w] = the source row dilated by [-w, w] along x, built once per source row.
  std::vector<uint64_t> dilated(static_cast<std::size_t>(max_w + 1) * words);
  const int sy = layout.size_y();
  const int sz = layout.size_z();
  for (int z = 0; z < sz; ++z) {
    for (int y = 0; y < sy; ++y) {
      const uint64_t* src = in.data() + layout.row_of(y, z) * words;
      bool any = false;
      for (std::size_t i = 0; i < words; ++i) any = any || src[i] != 0;
      if (!any) continue;
      std::copy(src, src + words, dilated.begin());
      for (int w = 1; w <= max_w; ++w) {
        uint64_t* cur = dilated.data() + static_cast<std::size_t>(w) * words;
        std::copy(cur - words, cur, cur);
        or_shifted(src, words, w, cur);
        or_shifted(src, words, -w, cur);
        cur[words - 1] &= layout.last_word_mask();
      }
      for (const BallRow& r : ball) {
        const int ty = y + r.dy;
        const int tz = z + r.dz;
        if (ty < 0 || ty >= sy || tz < 0 || tz >= sz) continue;
        uint64_t* dst = out->data() + layout.row_of(ty, tz) * words;
        const uint64_t* d = dilated.data() + static_cast<std::size_t>(r.half_width) * words;
        for (std::size_t i = 0; i < words; ++i) dst[i] |= d[i];
      }
    }
  }
}

}  // namespace kestrel::mapping
