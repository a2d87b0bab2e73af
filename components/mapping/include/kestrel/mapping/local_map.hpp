// The dense local occupancy map around the vehicle (map server issue, item 1): log-odds per
// voxel updated by ray casting every scan from its sensor origin (free along the ray, occupied
// at the end point, rays beyond max range clear but do not mark; each cell updated once per scan,
// occupied winning, as OctoMap's insertPointCloud does), Re-Free of confirmed dynamic obstacles
// (paper §III-C), scrolling with the vehicle, and export to the planner's inflated LocalGrid.
//
// Cells are lattice keys floor(x / resolution) shared with the global OctoMap, so both maps
// update the very same cells with the same rule (occupancy_model.hpp). The grid covers keys
// origin_key .. origin_key + size - 1. Not thread safe: one thread integrates, scrolls and
// exports (the map server's local thread); to_local_grid() returns an independent copy. With
// config.threads > 1, integrate() casts rays on that many threads and returns when all are done.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <limits>
#include <memory>
#include <vector>

#include "kestrel/mapping/inputs.hpp"
#include "kestrel/mapping/local_grid.hpp"
#include "kestrel/mapping/map_types.hpp"
#include "kestrel/mapping/occupancy_model.hpp"

namespace kestrel::mapping {

struct Ray;         // src/scan_rays.hpp
class WorkerPool;   // src/worker_pool.hpp

struct LocalMapConfig {
  double resolution_m = 0.1;                           // voxel edge, m
  Eigen::Vector3d size_m = Eigen::Vector3d(10, 10, 4);  // extent, m (rounded to whole voxels)
  double inflation_m = 0.4;                            // vehicle radius + margin, m
  double recenter_margin_m = 1.0;                      // scroll when the vehicle is this far off centre
  OccupancyParams occupancy;
  std::size_t max_voxels = 16u * 1000u * 1000u;  // refuse a grid larger than this
  int threads = 1;  // threads casting one scan's rays (the result does not depend on it), [1, 16]
  // Throws std::invalid_argument naming the field (a grid over max_voxels included).
  void validate() const;
  Eigen::Vector3i size_voxels() const;
};

class LocalOccupancyMap {
 public:
  static constexpr float kUnknown = -std::numeric_limits<float>::infinity();

  // Centred on `center_m`. Throws std::invalid_argument on a bad config, std::runtime_error if
  // the memory cannot be had.
  explicit LocalOccupancyMap(const LocalMapConfig& config, const Eigen::Vector3d& center_m = Eigen::Vector3d::Zero());
  ~LocalOccupancyMap();
  LocalOccupancyMap(LocalOccupancyMap&&) noexcept;
  LocalOccupancyMap& operator=(LocalOccupancyMap&&) noexcept;
  LocalOccupancyMap(const LocalOccupancyMap&) = delete;
  LocalOccupancyMap& operator=(const LocalOccupancyMap&) = delete;

  // Scrolls so the grid is centred on the vehicle when it is more than recenter_margin_m off
  // centre along any axis. Cells that stay inside keep their values; new cells are unknown.
  // Returns true if it scrolled; a non-finite position is ignored (false).
  bool recenter(const Eigen::Vector3d& vehicle_m);
  void center_on(const Eigen::Vector3d& center_m);  // scrolls unconditionally

  // Integrates one scan. Refused (nothing changes) when the scan is malformed or its sensor
  // origin is outside the grid (re-centre on the vehicle first).
  ScanResult integrate(const Scan& scan);
  // Re-Free every confirmed dynamic obstacle of the list; call after integrating the scan of
  // the same frame, so that its points are fused first (paper §III-C).
  RefreeResult refree(const ObstacleList& obstacles, const RefreeConfig& config);

  // The planner's grid: occupied (log-odds >= threshold), inflated by inflation_m, unknown.
  LocalGrid to_local_grid() const;

  const LocalMapConfig& config() const { return config_; }
  const LogOddsModel& model() const { return model_; }
  const Eigen::Vector3i& origin_key() const { return origin_key_; }
  const Eigen::Vector3i& size() const { return size_; }
  Eigen::Vector3d origin_m() const { return origin_key_.cast<double>() * config_.resolution_m; }
  Eigen::Vector3i key_of(const Eigen::Vector3d& p) const;
  bool contains_key(const Eigen::Vector3i& key) const;
  // Log-odds of a cell inside the grid (kUnknown if never observed).
  float log_odds(const Eigen::Vector3i& key) const;
  // Sets a cell inside the grid (e.g. seeding from a prior map).
  void set_log_odds(const Eigen::Vector3i& key, float value);
  bool occupied(const Eigen::Vector3d& p) const;  // false outside or unknown
  bool known(const Eigen::Vector3d& p) const;     // false outside
  void clear();                                    // every cell unknown

 private:
  std::size_t index(const Eigen::Vector3i& local) const {
    return static_cast<std::size_t>(local.x()) + stride_y_ * local.y() + stride_z_ * local.z();
  }
  void scroll_to(const Eigen::Vector3i& new_origin_key);

  LocalMapConfig config_;
  LogOddsModel model_;
  double inv_res_;
  Eigen::Vector3i size_;
  std::size_t stride_y_, stride_z_;
  Eigen::Vector3i origin_key_;
  std::vector<float> log_odds_;
  std::vector<float> scratch_;         // the other buffer while scrolling
  std::vector<std::uint64_t> hit_bits_;  // a bit per cell: an end point of the current scan is in it
  std::vector<std::uint8_t> ray_marks_;  // a byte per cell: a ray of the current scan crosses it
  std::vector<std::vector<std::uint8_t>> more_marks_;  // the same for each further thread
  std::unique_ptr<WorkerPool> pool_;                    // threads > 1
  std::vector<Ray> rays_;       // reused
};

}  // namespace kestrel::mapping
