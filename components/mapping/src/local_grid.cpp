#include "kestrel/mapping/local_grid.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>

#include "bit_rows.hpp"

namespace kestrel::mapping {
namespace {

inline bool get_bit(const std::vector<uint8_t>& bits, std::size_t b) { return (bits[b >> 3] >> (b & 7)) & 1u; }

inline void put_bit(std::vector<uint8_t>* bits, std::size_t b, bool value) {
  const uint8_t mask = static_cast<uint8_t>(1u << (b & 7));
  if (value) {
    (*bits)[b >> 3] |= mask;
  } else {
    (*bits)[b >> 3] &= static_cast<uint8_t>(~mask);
  }
}

std::size_t checked_voxel_count(const Eigen::Vector3i& size, std::size_t max_voxels) {
  if (size.x() <= 0 || size.y() <= 0 || size.z() <= 0) {
    std::ostringstream os;
    os << "LocalGrid: size must be positive in every axis, got " << size.x() << " x " << size.y() << " x "
       << size.z();
    throw std::invalid_argument(os.str());
  }
  // Stepwise so that the product cannot overflow before it is compared.
  const std::size_t xy = static_cast<std::size_t>(size.x()) * static_cast<std::size_t>(size.y());
  const bool too_big = xy > max_voxels || xy * static_cast<std::size_t>(size.z()) > max_voxels;
  if (too_big) {
    std::ostringstream os;
    os << "LocalGrid: " << size.x() << " x " << size.y() << " x " << size.z() << " voxels exceed the limit of "
       << max_voxels << " voxels";
    throw std::invalid_argument(os.str());
  }
  return xy * static_cast<std::size_t>(size.z());
}

void clear_padding(std::vector<uint8_t>* bits, std::size_t count) {
  if (count % 8 != 0 && !bits->empty()) {
    bits->back() &= static_cast<uint8_t>((1u << (count % 8)) - 1u);
  }
}

}  // namespace

LocalGrid::LocalGrid(const Eigen::Vector3d& origin_m, double resolution_m, const Eigen::Vector3i& size,
                     double inflation_m)
    : LocalGrid(origin_m, resolution_m, size, inflation_m, kDefaultMaxVoxels) {}

LocalGrid::LocalGrid(const Eigen::Vector3d& origin_m, double resolution_m, const Eigen::Vector3i& size,
                     double inflation_m, std::size_t max_voxels)
    : origin_(origin_m), resolution_(resolution_m), size_(size), inflation_(inflation_m), count_(0) {
  if (!(std::isfinite(resolution_m) && resolution_m > 0.0)) {
    throw std::invalid_argument("LocalGrid: resolution_m must be positive and finite, got " +
                                std::to_string(resolution_m));
  }
  if (!(std::isfinite(inflation_m) && inflation_m >= 0.0)) {
    throw std::invalid_argument("LocalGrid: inflation_m must be non-negative and finite, got " +
                                std::to_string(inflation_m));
  }
  if (!origin_m.allFinite()) {
    throw std::invalid_argument("LocalGrid: origin_m must be finite");
  }
  count_ = checked_voxel_count(size, max_voxels);
  const std::size_t bytes = (count_ + 7) / 8;
  occupied_.assign(bytes, 0);
  inflated_.assign(bytes, 0);
  unknown_.assign(bytes, 0xFF);
  clear_padding(&unknown_, count_);
}

LocalGrid LocalGrid::from_bits(const Eigen::Vector3d& origin_m, double resolution_m, const Eigen::Vector3i& size,
                               double inflation_m, std::vector<uint8_t> occupied, std::vector<uint8_t> inflated,
                               std::vector<uint8_t> unknown) {
  LocalGrid grid(origin_m, resolution_m, size, inflation_m);
  const std::size_t expected = (grid.count_ + 7) / 8;
  const auto check = [&](const std::vector<uint8_t>& bits, const char* name) {
    if (bits.size() != expected) {
      std::ostringstream os;
      os << "LocalGrid::from_bits: bitset '" << name << "' has " << bits.size() << " bytes, expected " << expected
         << " for " << size.x() << " x " << size.y() << " x " << size.z() << " voxels";
      throw std::invalid_argument(os.str());
    }
  };
  check(occupied, "occupied");
  check(inflated, "inflated");
  check(unknown, "unknown");
  grid.occupied_ = std::move(occupied);
  grid.inflated_ = std::move(inflated);
  grid.unknown_ = std::move(unknown);
  clear_padding(&grid.occupied_, grid.count_);
  clear_padding(&grid.inflated_, grid.count_);
  clear_padding(&grid.unknown_, grid.count_);
  return grid;
}

bool LocalGrid::index_of(const Eigen::Vector3d& p, Eigen::Vector3i* idx) const {
  Eigen::Vector3i out;
  for (int k = 0; k < 3; ++k) {
    const double f = (p[k] - origin_[k]) / resolution_;
    // Written so that NaN fails; compared as double before the cast so huge values cannot overflow.
    if (!(f >= 0.0 && f < static_cast<double>(size_[k]))) return false;
    out[k] = std::min(static_cast<int>(f), size_[k] - 1);
  }
  if (idx != nullptr) *idx = out;
  return true;
}

Eigen::Vector3d LocalGrid::center_of(const Eigen::Vector3i& idx) const {
  return origin_ + (idx.cast<double>() + Eigen::Vector3d::Constant(0.5)) * resolution_;
}

bool LocalGrid::inside(const Eigen::Vector3d& p) const { return index_of(p, nullptr); }

bool LocalGrid::occupied(const Eigen::Vector3d& p) const {
  Eigen::Vector3i i;
  return index_of(p, &i) && occupied(i);
}
bool LocalGrid::inflated(const Eigen::Vector3d& p) const {
  Eigen::Vector3i i;
  return index_of(p, &i) && inflated(i);
}
bool LocalGrid::unknown(const Eigen::Vector3d& p) const {
  Eigen::Vector3i i;
  return !index_of(p, &i) || unknown(i);
}

bool LocalGrid::occupied(const Eigen::Vector3i& i) const {
  assert(contains(i));
  return get_bit(occupied_, linear_index(i));
}
bool LocalGrid::inflated(const Eigen::Vector3i& i) const {
  assert(contains(i));
  return get_bit(inflated_, linear_index(i));
}
bool LocalGrid::unknown(const Eigen::Vector3i& i) const {
  assert(contains(i));
  return get_bit(unknown_, linear_index(i));
}

void LocalGrid::set_occupied(const Eigen::Vector3i& i, bool occupied) {
  assert(contains(i));
  put_bit(&occupied_, linear_index(i), occupied);
}
void LocalGrid::set_unknown(const Eigen::Vector3i& i, bool unknown) {
  assert(contains(i));
  put_bit(&unknown_, linear_index(i), unknown);
}

void LocalGrid::clear() {
  std::fill(occupied_.begin(), occupied_.end(), 0);
  std::fill(inflated_.begin(), inflated_.end(), 0);
  std::fill(unknown_.begin(), unknown_.end(), 0xFF);
  clear_padding(&unknown_, count_);
}

bool LocalGrid::segment_free(const Eigen::Vector3d& a, const Eigen::Vector3d& b, bool unknown_is_occupied) const {
  if (!a.allFinite() || !b.allFinite()) return false;
  const Eigen::Vector3d d = b - a;
  const Eigen::Vector3d hi = max_corner();

  // Clip the parameter range [0, 1] of a + t d to the grid's box (slab method).
  double t0 = 0.0;
  double t1 = 1.0;
  for (int k = 0; k < 3; ++k) {
    if (d[k] == 0.0) {
      if (a[k] < origin_[k] || a[k] >= hi[k]) return true;  // parallel to this slab and outside it
      continue;
    }
    double ta = (origin_[k] - a[k]) / d[k];
    double tb = (hi[k] - a[k]) / d[k];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
  }
  if (t0 > t1) return true;  // the segment misses the grid

  // Amanatides & Woo from the entry point; tmax/tdelta are in units of t along a -> b.
  const Eigen::Vector3d entry = a + t0 * d;
  Eigen::Vector3i idx;
  int step[3];
  double tmax[3];
  double tdelta[3];
  for (int k = 0; k < 3; ++k) {
    const double f = std::floor((entry[k] - origin_[k]) / resolution_);
    idx[k] = static_cast<int>(std::clamp(f, 0.0, static_cast<double>(size_[k] - 1)));
    if (d[k] > 0.0) {
      step[k] = 1;
      tmax[k] = (origin_[k] + (idx[k] + 1) * resolution_ - a[k]) / d[k];
      tdelta[k] = resolution_ / d[k];
    } else if (d[k] < 0.0) {
      step[k] = -1;
      tmax[k] = (origin_[k] + idx[k] * resolution_ - a[k]) / d[k];
      tdelta[k] = -resolution_ / d[k];
    } else {
      step[k] = 0;
      tmax[k] = std::numeric_limits<double>::infinity();
      tdelta[k] = std::numeric_limits<double>::infinity();
    }
  }
  // A traversal crosses at most size_x + size_y + size_z voxels; the guard only protects
  // against a floating-point pathology turning into an endless loop.
  const long max_steps = static_cast<long>(size_.x()) + size_.y() + size_.z() + 3;
  for (long n = 0; n < max_steps; ++n) {
    const std::size_t li = linear_index(idx);
    if (get_bit(inflated_, li)) return false;
    if (unknown_is_occupied && get_bit(unknown_, li)) return false;
    int k = 0;
    if (tmax[1] < tmax[k]) k = 1;
    if (tmax[2] < tmax[k]) k = 2;
    if (tmax[k] > t1) break;
    idx[k] += step[k];
    if (idx[k] < 0 || idx[k] >= size_[k]) break;
    tmax[k] += tdelta[k];
  }
  return true;
}

void LocalGrid::update_inflation() {
  const BitRowLayout layout(size_);
  std::vector<uint64_t> occupied_rows;
  layout.unpack(occupied_, &occupied_rows);
  std::vector<uint64_t> inflated_rows;
  dilate_rows_by_sphere(layout, occupied_rows, inflation_ / resolution_, &inflated_rows);
  layout.pack(inflated_rows, &inflated_);
}

void rasterize(LocalGrid* grid,
               const std::function<bool(const Eigen::Vector3d&, const Eigen::Vector3d&)>& occupied_box) {
  const double res = grid->resolution();
  const Eigen::Vector3d& origin = grid->origin();
  // Depth-first over blocks [lo, hi) of voxel indices, halving the longest axis: a block nothing
  // intersects is skipped whole, so the cost follows the obstacles' surface, not the grid's volume.
  std::vector<std::pair<Eigen::Vector3i, Eigen::Vector3i>> stack;
  stack.emplace_back(Eigen::Vector3i::Zero(), grid->size());
  while (!stack.empty()) {
    const auto [lo, hi] = stack.back();
    stack.pop_back();
    const Eigen::Vector3d box_min = origin + lo.cast<double>() * res;
    const Eigen::Vector3d box_max = origin + hi.cast<double>() * res;
    if (!occupied_box(box_min, box_max)) continue;
    const Eigen::Vector3i extent = hi - lo;
    int axis = 0;
    if (extent[1] > extent[axis]) axis = 1;
    if (extent[2] > extent[axis]) axis = 2;
    if (extent[axis] == 1) {
      grid->set_occupied(lo, true);
      grid->set_unknown(lo, false);
      continue;
    }
    const int mid = lo[axis] + extent[axis] / 2;
    Eigen::Vector3i hi_a = hi;
    hi_a[axis] = mid;
    Eigen::Vector3i lo_b = lo;
    lo_b[axis] = mid;
    stack.emplace_back(lo_b, hi);
    stack.emplace_back(lo, hi_a);
  }
  grid->update_inflation();
}

}  // namespace kestrel::mapping
