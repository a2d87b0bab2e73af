// The global map (map server issue, items 1 and 4): an OctoMap OcTree fed with exactly the
// cells and the update rule of the dense local map (same traversal, same float log-odds), plus
// .bt persistence and the binary stream for map/octomap. OctoMap stays behind a pimpl.
//
// Not thread safe: one thread owns it (AsyncGlobalMap runs it on its own worker). Loading
// replaces the map only once the whole file has been checked, so a bad file never costs the
// map already built.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "kestrel/mapping/inputs.hpp"
#include "kestrel/mapping/map_types.hpp"
#include "kestrel/mapping/occupancy_model.hpp"

namespace kestrel::mapping {

struct GlobalMapConfig {
  double resolution_m = 0.1;
  OccupancyParams occupancy;
  void validate() const;  // throws std::invalid_argument
};

struct IoResult {
  bool ok = false;
  std::string message;  // one line naming the file
};

// Mirrors kestrel_msgs/Octomap (octomap_msgs/Octomap) with binary = true: `data` is
// OcTree::writeBinaryData, what octomap_msgs::binaryMapToMsg puts there.
struct OctomapSnapshot {
  std::string id = "OcTree";
  double resolution_m = 0.0;
  std::vector<std::int8_t> data;
  std::size_t leaf_count = 0;
};

class GlobalMap {
 public:
  // OctoMap keys are 16 bits: the map spans keys -32768 .. 32767 (+-3276.8 m at 0.1 m).
  static constexpr int kMinKey = -32768;
  static constexpr int kMaxKey = 32767;

  explicit GlobalMap(const GlobalMapConfig& config);
  ~GlobalMap();
  GlobalMap(GlobalMap&&) noexcept;
  GlobalMap& operator=(GlobalMap&&) noexcept;

  // Refused when malformed or when the sensor origin is outside the key range.
  ScanResult integrate(const Scan& scan);
  RefreeResult refree(const ObstacleList& obstacles, const RefreeConfig& config);

  // Prunes (lossless), writes `<path>.tmp`, then renames it over `path`.
  IoResult save_bt(const std::string& path);
  // Replaces the map with the file's if it is a complete OcTree .bt at this resolution.
  IoResult load_bt(const std::string& path);
  IoResult load_bt_bytes(const std::string& bytes, const std::string& source_name);
  std::string bt_bytes();      // the .bt file content (header + data); prunes first
  OctomapSnapshot snapshot();  // prunes first

  Eigen::Vector3i key_of(const Eigen::Vector3d& p) const;
  // Log-odds of a cell; nullopt when never observed or outside the key range.
  std::optional<float> log_odds(const Eigen::Vector3i& key) const;
  bool occupied(const Eigen::Vector3d& p) const;
  bool known(const Eigen::Vector3d& p) const;
  // visit(lowest key, edge in cells, log-odds) for every leaf meeting keys lo..hi (inclusive).
  void for_each_leaf(const Eigen::Vector3i& lo, const Eigen::Vector3i& hi,
                     const std::function<void(const Eigen::Vector3i&, int, float)>& visit) const;

  std::size_t leaf_count() const;
  std::size_t memory_bytes() const;
  void prune();
  void clear();
  const GlobalMapConfig& config() const;
  const LogOddsModel& model() const;

 private:
  IoResult read_bt_file(const std::string& path);
  IoResult parse_bt(const std::string& bytes, const std::string& source_name);
  IoResult write_bt_file(const std::string& path);
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace kestrel::mapping
