// The map server's logic without DDS (map server issue; paper §III-C): what kestrel-map's
// main.cpp will call from its callbacks and timers.
//   perception/scan      -> on_scan        local grid now, OctoMap queued (AsyncGlobalMap)
//   perception/obstacles -> on_obstacles   Re-Free, once the scan of its frame is fused
//   vehicle/odometry     -> on_odometry    scroll the local grid (seeded from the prior map)
//   map/command          -> save / clear
//   map/local (20 Hz)    <- local_grid()
//   map/octomap (1 Hz)   <- octomap_snapshot()
//
// Re-Free pairing: an obstacle list of frame k is applied right away if the scan of frame k
// (or a later one) has been integrated, otherwise held and applied just after that scan, so a
// frame's points are always fused before its dynamic obstacles are freed.
//
// Threads: call on_* / local_grid / save / clear from one thread (the process's map thread);
// the OctoMap runs on AsyncGlobalMap's worker. counters() may be read from any thread.
#pragma once

#include <atomic>
#include <functional>
#include <future>
#include <memory>
#include <optional>
#include <string>

#include "kestrel/mapping/async_global_map.hpp"
#include "kestrel/mapping/local_map.hpp"
#include "kestrel/mapping/map_server_config.hpp"

namespace kestrel::mapping {

struct MapServerCounters {
  std::uint64_t scans = 0;
  std::uint64_t scans_refused = 0;   // by the local map (malformed, origin outside the grid)
  std::uint64_t points_invalid = 0;  // NaN / infinite points skipped
  std::uint64_t obstacle_lists = 0;
  std::uint64_t obstacle_lists_superseded = 0;  // a held list replaced by a newer one before its scan came
  std::uint64_t refree_obstacles = 0;           // dynamic obstacles Re-Freed (local map)
  std::uint64_t recenters = 0;
};

class MapServer {
 public:
  // Throws std::invalid_argument on a bad config. Does not load the prior: call load_prior().
  explicit MapServer(const MapServerConfig& config);
  ~MapServer();

  // Loads config.prior_map_path (no-op success when empty) into the global map and keeps a
  // read-only copy that seeds local cells as they come into view. On failure nothing changes.
  IoResult load_prior();

  void on_odometry(const Eigen::Vector3d& position_m);
  ScanResult on_scan(std::shared_ptr<const Scan> scan);
  // The local map's Re-Free result, or nullopt while the list waits for its scan.
  std::optional<RefreeResult> on_obstacles(std::shared_ptr<const ObstacleList> obstacles);

  LocalGrid local_grid() const;
  std::future<OctomapSnapshot> octomap_snapshot();
  // Writes the OctoMap to `path` (config.save_path when empty) without stopping fusion.
  std::future<IoResult> save(const std::string& path = "");
  // The same without a future: done(result) runs on the OctoMap worker once the file is written
  // (or refused), so the caller's thread never waits for the write. done must be thread safe.
  void save_async(const std::string& path, std::function<void(const IoResult&)> done);
  // MapCommand CLEAR: both maps empty, the prior forgotten.
  void clear();
  // At exit: finishes the queued OctoMap work and, with save_on_exit, saves to save_path
  // (blocking). Returns the save's result (ok with a note when nothing was to be saved).
  IoResult shutdown();

  MapServerCounters counters() const;
  AsyncGlobalMap& global() { return *global_; }
  const LocalOccupancyMap& local() const { return local_; }
  const MapServerConfig& config() const { return config_; }

 private:
  RefreeResult apply_refree(const std::shared_ptr<const ObstacleList>& list);
  void seed_from_prior(const Eigen::Vector3i& old_origin_key, bool whole_grid);

  MapServerConfig config_;
  LocalOccupancyMap local_;
  std::unique_ptr<AsyncGlobalMap> global_;
  std::unique_ptr<GlobalMap> prior_;  // read-only after load_prior
  bool have_odometry_ = false;
  std::optional<std::uint32_t> last_scan_frame_;
  std::shared_ptr<const ObstacleList> pending_;
  struct AtomicCounters {
    std::atomic<std::uint64_t> scans{0}, scans_refused{0}, points_invalid{0}, obstacle_lists{0},
        obstacle_lists_superseded{0}, refree_obstacles{0}, recenters{0};
  } counters_;
};

}  // namespace kestrel::mapping
