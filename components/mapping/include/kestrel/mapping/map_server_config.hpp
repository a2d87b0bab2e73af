// The map server's parameters. Each key of config/map.yaml is declared once
// (declare_parameters, map_server_config.cpp) with its unit, range and meaning; its default is
// the field's initializer in these structs. The loader reads every key strictly (DESIGN.md §5),
// checks ranges and the rules across keys, and fails with one line naming file and key; the
// shipped file and the README's table are rendered from the same declarations.
#pragma once

#include <string>
#include <vector>

#include "kestrel/common/config.hpp"
#include "kestrel/common/parameters.hpp"
#include "kestrel/mapping/global_map.hpp"
#include "kestrel/mapping/local_map.hpp"
#include "kestrel/mapping/map_types.hpp"

namespace kestrel::mapping {

struct MapServerConfig {
  LocalMapConfig local;    // local.size_m and local.inflation_m come from the file's form below
  GlobalMapConfig global;  // same resolution and occupancy as local (copied when loading)
  RefreeConfig refree;
  std::vector<double> local_size_m = {10.0, 10.0, 4.0};  // local.size_m as the file writes it, m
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

// Every key of config/map.yaml, bound to the fields of `c` (parameters.hpp).
void declare_parameters(ParameterDeclarations& d, MapServerConfig& c);
// Reads every key of config/map.yaml from `cfg` (the caller calls cfg.finish() afterwards).
MapServerConfig read_map_server_config(const Config& cfg);
// The declared defaults, with the values derived from them (what config/map.yaml ships).
MapServerConfig default_map_server_config();
// The declarations, for the shipped file and the README (kestrel-map --print-params).
ParameterDocs map_server_parameter_docs();

}  // namespace kestrel::mapping
