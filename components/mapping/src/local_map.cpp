#include "kestrel/mapping/local_map.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <new>
#include <sstream>
#include <stdexcept>

#include "bit_rows.hpp"
#include "ray_walk.hpp"
#include "refree_cells.hpp"
#include "scan_rays.hpp"
#include "worker_pool.hpp"

namespace kestrel::mapping {

Eigen::Vector3i LocalMapConfig::size_voxels() const {
  const Eigen::Vector3d v = (size_m / resolution_m).array().round();
  return v.cast<int>();
}

void LocalMapConfig::validate() const {
  const auto fail = [](const std::string& what) { throw std::invalid_argument("local map: " + what); };
  if (!(std::isfinite(resolution_m) && resolution_m > 0.0)) fail("resolution_m must be positive and finite");
  if (!size_m.allFinite() || (size_m.array() <= 0.0).any()) fail("size_m must be positive and finite");
  if (!(std::isfinite(inflation_m) && inflation_m >= 0.0)) fail("inflation_m must be non-negative and finite");
  if (threads < 1 || threads > 16) fail("threads must be in [1, 16], got " + std::to_string(threads));
  if (!(std::isfinite(recenter_margin_m) && recenter_margin_m >= 0.0)) {
    fail("recenter_margin_m must be non-negative and finite");
  }
  occupancy.validate();
  if (max_voxels > LocalGrid::kDefaultMaxVoxels) {
    fail("max_voxels " + std::to_string(max_voxels) + " is over the LocalGrid limit of " +
         std::to_string(LocalGrid::kDefaultMaxVoxels));
  }
  const Eigen::Vector3d voxels = size_m / resolution_m;
  if ((voxels.array() < 1.0).any()) fail("size_m is smaller than one voxel along some axis");
  const double count = voxels.array().round().prod();
  if (!(count <= static_cast<double>(max_voxels))) {
    std::ostringstream os;
    os << "size_m " << size_m.x() << " x " << size_m.y() << " x " << size_m.z() << " m at " << resolution_m
       << " m is " << count << " voxels, over max_voxels = " << max_voxels;
    fail(os.str());
  }
  for (int k = 0; k < 3; ++k) {
    if (recenter_margin_m * 2.0 > size_m[k]) fail("recenter_margin_m must be at most half of size_m in every axis");
  }
}

namespace {

// Integer centre key -> origin key of a grid of `size` voxels.
Eigen::Vector3i origin_for(const Eigen::Vector3i& center_key, const Eigen::Vector3i& size) {
  return center_key - size / 2;
}

// Marks, with a byte per cell, every cell a ray crosses (phase 1 of a scan); stops on leaving
// the grid. A plain store of 1, with no test, no read-modify-write and no log-odds access, is the
// least a step can do: most steps revisit cells near the sensor, and a bit set would chain each
// step's store to the next step's load of the same word.
struct MarkWalker {
  std::uint8_t* marked;
  Eigen::Vector3i origin_key;
  Eigen::Vector3i size;
  int stride[3];
  Eigen::Vector3i local;
  int idx = 0;

  bool begin(const Eigen::Vector3i& key) {
    local = key - origin_key;
    for (int k = 0; k < 3; ++k) {
      if (static_cast<unsigned>(local[k]) >= static_cast<unsigned>(size[k])) return false;
    }
    idx = local.x() + stride[1] * local.y() + stride[2] * local.z();
    marked[idx] = 1;
    return true;
  }
  bool advance(int axis, int step) {
    local[axis] += step;
    if (static_cast<unsigned>(local[axis]) >= static_cast<unsigned>(size[axis])) return false;
    idx += step * stride[axis];
    marked[idx] = 1;
    return true;
  }
};

}  // namespace

LocalOccupancyMap::LocalOccupancyMap(const LocalMapConfig& config, const Eigen::Vector3d& center_m)
    : config_(config), model_((config.validate(), config.occupancy)), inv_res_(1.0 / config.resolution_m) {
  size_ = config_.size_voxels();
  stride_y_ = static_cast<std::size_t>(size_.x());
  stride_z_ = stride_y_ * static_cast<std::size_t>(size_.y());
  const std::size_t n = stride_z_ * static_cast<std::size_t>(size_.z());
  try {
    log_odds_.assign(n, kUnknown);
    scratch_.assign(n, kUnknown);
    hit_bits_.assign((n + 63) / 64, 0);
    ray_marks_.assign(((n + 63) / 64) * 64, 0);  // whole words, so phase 2 reads 8 at a time
    more_marks_.assign(static_cast<std::size_t>(config_.threads - 1), ray_marks_);
  } catch (const std::bad_alloc&) {
    std::ostringstream os;
    os << "local map: cannot allocate " << (n * 8) / (1024 * 1024) << " MiB for " << n << " voxels";
    throw std::runtime_error(os.str());
  }
  if (!center_m.allFinite() || (center_m.array().abs() * inv_res_ > kMaxKeyMagnitude / 2).any()) {
    throw std::invalid_argument("local map: centre must be finite and within the key range");
  }
  if (config_.threads > 1) pool_ = std::make_unique<WorkerPool>(config_.threads);
  origin_key_ = origin_for(mapping::key_of(center_m, inv_res_), size_);
}

LocalOccupancyMap::~LocalOccupancyMap() = default;
LocalOccupancyMap::LocalOccupancyMap(LocalOccupancyMap&&) noexcept = default;
LocalOccupancyMap& LocalOccupancyMap::operator=(LocalOccupancyMap&&) noexcept = default;

Eigen::Vector3i LocalOccupancyMap::key_of(const Eigen::Vector3d& p) const { return mapping::key_of(p, inv_res_); }

bool LocalOccupancyMap::contains_key(const Eigen::Vector3i& key) const {
  const Eigen::Vector3i local = key - origin_key_;
  return (local.array() >= 0).all() && (local.array() < size_.array()).all();
}

float LocalOccupancyMap::log_odds(const Eigen::Vector3i& key) const { return log_odds_[index(key - origin_key_)]; }

void LocalOccupancyMap::set_log_odds(const Eigen::Vector3i& key, float value) {
  log_odds_[index(key - origin_key_)] = value;
}

bool LocalOccupancyMap::occupied(const Eigen::Vector3d& p) const {
  if (!p.allFinite() || (p.array().abs() * inv_res_ > kMaxKeyMagnitude).any()) return false;
  const Eigen::Vector3i key = key_of(p);
  return contains_key(key) && model_.occupied(log_odds(key));
}

bool LocalOccupancyMap::known(const Eigen::Vector3d& p) const {
  if (!p.allFinite() || (p.array().abs() * inv_res_ > kMaxKeyMagnitude).any()) return false;
  const Eigen::Vector3i key = key_of(p);
  return contains_key(key) && log_odds(key) != kUnknown;
}

void LocalOccupancyMap::clear() { std::fill(log_odds_.begin(), log_odds_.end(), kUnknown); }

bool LocalOccupancyMap::recenter(const Eigen::Vector3d& vehicle_m) {
  if (!vehicle_m.allFinite() || (vehicle_m.array().abs() * inv_res_ > kMaxKeyMagnitude / 2).any()) return false;
  const Eigen::Vector3d center = (origin_key_.cast<double>() + size_.cast<double>() / 2.0) * config_.resolution_m;
  if (((vehicle_m - center).array().abs() <= config_.recenter_margin_m).all()) return false;
  scroll_to(origin_for(key_of(vehicle_m), size_));
  return true;
}

void LocalOccupancyMap::center_on(const Eigen::Vector3d& center_m) {
  if (!center_m.allFinite() || (center_m.array().abs() * inv_res_ > kMaxKeyMagnitude / 2).any()) return;
  scroll_to(origin_for(key_of(center_m), size_));
}

void LocalOccupancyMap::scroll_to(const Eigen::Vector3i& new_origin_key) {
  const Eigen::Vector3i shift = new_origin_key - origin_key_;
  if (shift.isZero()) return;
  std::fill(scratch_.begin(), scratch_.end(), kUnknown);
  // New local (x, y, z) was old local (x, y, z) + shift; copy the overlap row by row.
  const int x0 = std::max(0, -shift.x());
  const int x1 = std::min(size_.x(), size_.x() - shift.x());
  if (x0 < x1) {
    for (int z = 0; z < size_.z(); ++z) {
      const int oz = z + shift.z();
      if (oz < 0 || oz >= size_.z()) continue;
      for (int y = 0; y < size_.y(); ++y) {
        const int oy = y + shift.y();
        if (oy < 0 || oy >= size_.y()) continue;
        std::memcpy(&scratch_[index(Eigen::Vector3i(x0, y, z))],
                    &log_odds_[index(Eigen::Vector3i(x0 + shift.x(), oy, oz))],
                    sizeof(float) * static_cast<std::size_t>(x1 - x0));
      }
    }
  }
  log_odds_.swap(scratch_);
  origin_key_ = new_origin_key;
}

ScanResult LocalOccupancyMap::integrate(const Scan& scan) {
  ScanResult result;
  result.refusal = scan_refusal(scan);
  if (!result.refusal.empty()) return result;
  const Eigen::Vector3d& o = scan.sensor_origin_m;
  if ((o.array().abs() * inv_res_ > kMaxKeyMagnitude / 2).any() || !contains_key(key_of(o))) {
    std::ostringstream os;
    const Eigen::Vector3d lo = origin_m();
    const Eigen::Vector3d hi = lo + size_.cast<double>() * config_.resolution_m;
    os << "scan " << scan.frame_index << ": sensor origin (" << o.x() << ", " << o.y() << ", " << o.z()
       << ") is outside the local map [" << lo.x() << ", " << hi.x() << "] x [" << lo.y() << ", " << hi.y()
       << "] x [" << lo.z() << ", " << hi.z() << "]";
    result.refusal = os.str();
    return result;
  }
  result.accepted = true;
  prepare_rays(scan, inv_res_, &rays_, &result);

  // Phase 1: mark end cells (bits) and crossed cells (bytes). Phase 2: update each marked cell
  // once, in memory order: hit if an end point is in it (occupied wins, as in OctoMap), else miss.
  std::fill(hit_bits_.begin(), hit_bits_.end(), 0);
  for (const Ray& ray : rays_) {
    if (!ray.hit) continue;
    const Eigen::Vector3i local = ray.end_key - origin_key_;
    if ((local.array() < 0).any() || (local.array() >= size_.array()).any()) {
      ++result.hits_outside;
      continue;
    }
    const std::size_t i = index(local);
    hit_bits_[i >> 6] |= std::uint64_t{1} << (i & 63);
  }
  const Eigen::Vector3i key_origin = key_of(o);
  const auto mark_part = [&](int part) {
    std::vector<std::uint8_t>& marks = part == 0 ? ray_marks_ : more_marks_[static_cast<std::size_t>(part - 1)];
    std::fill(marks.begin(), marks.end(), 0);
    MarkWalker walker{marks.data(), origin_key_, size_, {1, static_cast<int>(stride_y_), static_cast<int>(stride_z_)},
                      Eigen::Vector3i::Zero()};
    const std::size_t parts = more_marks_.size() + 1;
    const std::size_t begin = rays_.size() * static_cast<std::size_t>(part) / parts;
    const std::size_t end = rays_.size() * static_cast<std::size_t>(part + 1) / parts;
    for (std::size_t r = begin; r < end; ++r) walk_ray(o, rays_[r].end, key_origin, rays_[r].end_key, inv_res_, walker);
  };
  if (pool_) {
    pool_->run(mark_part);
  } else {
    mark_part(0);
  }

  const float hit = model_.hit(), miss = model_.miss();
  const std::size_t n = log_odds_.size();
  const auto update = [&](std::size_t i, bool is_hit) {
    float v = log_odds_[i];
    if (v == kUnknown) v = 0.0f;
    log_odds_[i] = model_.updated(v, is_hit ? hit : miss);
    ++(is_hit ? result.cells_hit : result.cells_missed);
  };
  for (std::size_t w = 0; w < hit_bits_.size(); ++w) {
    const std::uint64_t hits = hit_bits_[w];
    std::uint64_t rays = 0;  // the 64 mark bytes of this word's cells as bits
    const std::size_t base = w << 6;
    for (std::size_t j = 0; j < 64 && base + j < n; j += 8) {
      std::uint64_t eight;
      std::memcpy(&eight, &ray_marks_[base + j], sizeof(eight));
      for (const auto& more : more_marks_) {
        std::uint64_t other;
        std::memcpy(&other, &more[base + j], sizeof(other));
        eight |= other;
      }
      if (eight == 0) continue;
      for (int b = 0; b < 8; ++b) rays |= static_cast<std::uint64_t>((eight >> (8 * b)) & 1u) << (j + b);
    }
    std::uint64_t any = hits | rays;
    while (any != 0) {
      const int b = __builtin_ctzll(any);
      any &= any - 1;
      update(base + static_cast<std::size_t>(b), (hits >> b) & 1u);
    }
  }
  return result;
}

RefreeResult LocalOccupancyMap::refree(const ObstacleList& list, const RefreeConfig& config) {
  RefreeResult result;
  result.obstacles = list.obstacles.size();
  const KeyBox clip{origin_key_, origin_key_ + size_ - Eigen::Vector3i::Ones()};
  const float free_value = model_.min();
  for (const TrackedObstacle& ob : list.obstacles) {
    if (!refree_applies(ob, config)) continue;
    ++result.dynamic_applied;
    for_each_refree_key(
        ob, list.stamp_s, config_.resolution_m, config, clip,
        [&](const Eigen::Vector3i& key) {
          float& v = log_odds_[index(key - origin_key_)];
          if (v == kUnknown || v <= free_value) return;  // Re-Free corrects beliefs, invents none
          if (model_.occupied(v)) ++result.occupied_freed;
          v = free_value;
          ++result.cells_freed;
        },
        &result);
  }
  return result;
}

LocalGrid LocalOccupancyMap::to_local_grid() const {
  const BitRowLayout layout(size_);
  const std::size_t words = layout.words_per_row();
  std::vector<uint64_t> occupied_rows(layout.total_words(), 0);
  std::vector<uint64_t> unknown_rows(layout.total_words(), 0);
  const float threshold = model_.threshold();
  for (int z = 0; z < size_.z(); ++z) {
    for (int y = 0; y < size_.y(); ++y) {
      const float* row = &log_odds_[index(Eigen::Vector3i(0, y, z))];
      uint64_t* occ = &occupied_rows[layout.row_of(y, z) * words];
      uint64_t* unk = &unknown_rows[layout.row_of(y, z) * words];
      for (int x = 0; x < size_.x(); ++x) {
        const float v = row[x];
        const uint64_t bit = uint64_t{1} << (x & 63);
        if (v >= threshold) occ[x >> 6] |= bit;  // kUnknown (-inf) is never >= threshold
        if (v == kUnknown) unk[x >> 6] |= bit;
      }
    }
  }
  std::vector<uint64_t> inflated_rows;
  dilate_rows_by_sphere(layout, occupied_rows, config_.inflation_m / config_.resolution_m, &inflated_rows);
  std::vector<uint8_t> occupied, inflated, unknown;
  layout.pack(occupied_rows, &occupied);
  layout.pack(inflated_rows, &inflated);
  layout.pack(unknown_rows, &unknown);
  return LocalGrid::from_bits(origin_m(), config_.resolution_m, size_, config_.inflation_m, std::move(occupied),
                              std::move(inflated), std::move(unknown));
}

}  // namespace kestrel::mapping
