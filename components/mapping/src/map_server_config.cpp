#include "kestrel/mapping/map_server_config.hpp"

#include <stdexcept>

namespace kestrel::mapping {

MapServerConfig read_map_server_config(const Config& cfg) {
  MapServerConfig c;
  const double res = cfg.get_double("resolution_m", 0.02, 1.0);
  OccupancyParams occ;
  occ.prob_hit = cfg.get_double("occupancy.prob_hit", 0.5, 1.0);
  occ.prob_miss = cfg.get_double("occupancy.prob_miss", 0.0, 0.5);
  occ.clamp_min = cfg.get_double("occupancy.clamp_min", 0.0, 1.0);
  occ.clamp_max = cfg.get_double("occupancy.clamp_max", 0.0, 1.0);
  occ.occupied_threshold = cfg.get_double("occupancy.occupied_threshold", 0.0, 1.0);
  try {
    occ.validate();
  } catch (const std::invalid_argument& e) {
    cfg.fail("occupancy", e.what());
  }

  const std::vector<double> size = cfg.get_doubles("local.size_m", 3);
  for (double s : size) {
    if (!(s >= res && s <= 100.0)) cfg.fail("local.size_m", "each extent must be in [resolution_m, 100] m");
  }
  c.vehicle_radius_m = cfg.get_double("local.vehicle_radius_m", 0.0, 2.0);
  c.inflation_margin_m = cfg.get_double("local.inflation_margin_m", 0.0, 2.0);
  c.local.resolution_m = res;
  c.local.size_m = Eigen::Vector3d(size[0], size[1], size[2]);
  c.local.inflation_m = c.vehicle_radius_m + c.inflation_margin_m;
  c.local.recenter_margin_m = cfg.get_double("local.recenter_margin_m", 0.0, 50.0);
  c.local.max_voxels = static_cast<std::size_t>(
      cfg.get_int("local.max_voxels", 1, static_cast<int>(LocalGrid::kDefaultMaxVoxels)));
  c.local.threads = cfg.get_int("local.threads", 1, 16);
  c.odometry_timeout_s = cfg.get_double("local.odometry_timeout_s", 0.01, 10.0);
  c.local.occupancy = occ;
  try {
    c.local.validate();
  } catch (const std::invalid_argument& e) {
    cfg.fail("local", e.what());
  }
  c.global.resolution_m = res;
  c.global.occupancy = occ;

  c.refree.enabled = cfg.get<bool>("refree.enabled");
  c.refree.require_final_class = cfg.get<bool>("refree.require_final_class");
  c.refree.max_half_extent_m = cfg.get_double("refree.max_half_extent_m", 0.1, 50.0);

  c.max_queued_scans = static_cast<std::size_t>(cfg.get_int("global.max_queued_scans", 1, 1000));

  c.prior_map_path = cfg.get<std::string>("persistence.prior_map");
  c.save_path = cfg.get<std::string>("persistence.save_path");
  c.save_on_exit = cfg.get<bool>("persistence.save_on_exit");
  if (c.save_on_exit && c.save_path.empty()) {
    cfg.fail("persistence.save_path", "must be set when save_on_exit is true");
  }

  c.local_rate_hz = cfg.get_double("publish.local_rate_hz", 0.1, 100.0);
  c.octomap_rate_hz = cfg.get_double("publish.octomap_rate_hz", 0.0, 10.0);
  return c;
}

}  // namespace kestrel::mapping
