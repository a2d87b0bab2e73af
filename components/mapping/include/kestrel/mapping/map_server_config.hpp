// The map server's parameters, as config/map.yaml spells them (DESIGN.md §5): every key
// required, ranges checked, one-line kestrel::ConfigError naming file and key otherwise.
#pragma once

#include <string>

#include "kestrel/common/config.hpp"
#include "kestrel/mapping/global_map.hpp"
#include "kestrel/mapping/local_map.hpp"
#include "kestrel/mapping/map_types.hpp"

namespace kestrel::mapping {

struct MapServerConfig {
  LocalMapConfig local;    // local.inflation_m = vehicle_radius_m + inflation_margin_m
  GlobalMapConfig global;  // same resolution and occupancy as local
  RefreeConfig refree;
  double vehicle_radius_m = 0.25;
  double inflation_margin_m = 0.15;
  std::size_t max_queued_scans = 8;
  std::string prior_map_path;          // "" = start empty
  std::string save_path = "map.bt";    // SAVE without a path, and save_on_exit
  bool save_on_exit = true;
  double local_rate_hz = 20.0;         // map/local
  double octomap_rate_hz = 1.0;        // map/octomap, 0 = never
  // The process re-centres the local grid on vehicle/odometry; with no odometry for this long
  // it re-centres on each scan's sensor origin instead (s).
  double odometry_timeout_s = 0.5;
};

// Reads every key of config/map.yaml from `cfg` (the caller calls cfg.finish() afterwards).
MapServerConfig read_map_server_config(const Config& cfg);

}  // namespace kestrel::mapping
