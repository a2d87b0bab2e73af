#include "kestrel/mapping/map_server_config.hpp"

#include <string>

namespace kestrel::mapping {

// One entry per key, in the file's order: a table (what each key means and where it goes), so it
// stays one function however long the table grows.
void declare_parameters(ParameterDeclarations& d, MapServerConfig& c) {
  d.title("kestrel-map (map server) parameters (components/mapping/README.md). SI units.",
          {"A bad value stops start-up with one line naming this file and the key (DESIGN.md §5).",
           "Override with --set key=value."});

  LocalMapConfig& local = c.local;
  d.number("resolution_m", &local.resolution_m, {0.02, 1.0}, "m",
           "voxel edge of both the local grid (map/local) and the OctoMap (map/octomap); 0.1 m is the paper's grid and "
           "perception's voxel-filter leaf, so one filtered point per voxel");

  OccupancyParams& occ = local.occupancy;
  d.section("occupancy",
            "per-voxel occupancy: each scan adds the hit log-odds to the voxel its ray ends in and the miss log-odds "
            "to each voxel it crosses (each voxel once per scan, hit winning), the sum clamped, as OctoMap does. These "
            "are OctoMap's defaults, kept on purpose (components/mapping/README.md, Algorithm, \"Update rule\", says "
            "why)");
  d.number("occupancy.prob_hit", &occ.prob_hit, {0.5, 1.0}, "",
           "P(occupied) for the voxel a ray ends in, strictly inside the range");
  d.rule("occupancy.prob_hit", [&occ] { return occ.prob_hit > 0.5 && occ.prob_hit < 1.0; }, "must be in (0.5, 1)");
  d.number("occupancy.prob_miss", &occ.prob_miss, {0.0, 0.5}, "",
           "P(occupied) for a voxel a ray crosses, strictly inside the range");
  d.rule("occupancy.prob_miss", [&occ] { return occ.prob_miss > 0.0 && occ.prob_miss < 0.5; }, "must be in (0, 0.5)");
  d.number("occupancy.clamp_min", &occ.clamp_min, {0.0, 1.0}, "",
           "lower clamping bound of P, strictly inside the range");
  d.rule("occupancy.clamp_min", [&occ] { return occ.clamp_min > 0.0 && occ.clamp_min < 1.0; }, "must be in (0, 1)");
  d.number("occupancy.clamp_max", &occ.clamp_max, {0.0, 1.0}, "",
           "upper clamping bound of P, strictly inside the range");
  d.rule("occupancy.clamp_max", [&occ] { return occ.clamp_max > 0.0 && occ.clamp_max < 1.0; }, "must be in (0, 1)");
  d.number("occupancy.occupied_threshold", &occ.occupied_threshold, {0.0, 1.0}, "",
           "a voxel is occupied when P >= this (OctoMap's rule); strictly between clamp_min and clamp_max");
  d.rule("occupancy.occupied_threshold",
         [&occ] { return occ.occupied_threshold > occ.clamp_min && occ.occupied_threshold < occ.clamp_max; },
         "must be in (clamp_min, clamp_max)");

  d.section("local", "the planner's dense grid around the vehicle (map/local), moving with it");
  d.numbers("local.size_m", &c.local_size_m, 3, {}, "m", "extent along x, y, z; 10 x 10 x 4 m = 400k voxels at 0.1 m");
  d.rule("local.size_m",
         [&c] {
           for (double s : c.local_size_m)
             if (!(s >= c.local.resolution_m && s <= 100.0)) return false;
           return true;
         },
         "each extent must be in [resolution_m, 100] m");
  d.number("local.vehicle_radius_m", &c.vehicle_radius_m, {0.0, 2.0}, "m", "the quadrotor's radius (props included)");
  d.number("local.inflation_margin_m", &c.inflation_margin_m, {0.0, 2.0}, "m",
           "added to the radius; obstacles are inflated by radius + margin");
  d.number("local.recenter_margin_m", &local.recenter_margin_m, {0.0, 50.0}, "m",
           "re-centre on the vehicle when it is this far from the grid centre along an axis");
  d.rule("local.recenter_margin_m",
         [&local] { return (local.size_m.array() >= 2.0 * local.recenter_margin_m).all(); },
         "must be at most half of local.size_m in every axis");
  d.integer_as("local.max_voxels", &local.max_voxels, {1, static_cast<double>(LocalGrid::kDefaultMaxVoxels)}, "voxels",
               "a larger local grid is refused at start-up");
  d.rule("local.size_m",
         [&local] { return local.size_voxels().cast<double>().prod() <= static_cast<double>(local.max_voxels); },
         "at resolution_m must come to at most local.max_voxels voxels");
  d.integer("local.threads", &local.threads, {1, 16}, "",
            "threads casting one scan's rays into the local grid (same result for any count)");
  d.number("local.odometry_timeout_s", &c.odometry_timeout_s, {0.01, 10.0}, "s",
           "re-centre on vehicle/odometry; with none for this long, on each scan's sensor origin");

  d.section("refree",
            "Re-Free (paper §III-C): once perception confirms an obstacle dynamic, every known voxel inside its current "
            "ellipsoid and every voxel its history footprint boxes touch is set free");
  d.flag("refree.enabled", &c.refree.enabled, "false fuses dynamic obstacles like static ones (for comparison only)");
  d.flag("refree.require_final_class", &c.refree.require_final_class,
         "also require perception's class_final flag; false acts on classification == dynamic");
  d.number("refree.max_half_extent_m", &c.refree.max_half_extent_m, {0.1, 50.0}, "m",
           "an ellipsoid semi-axis or footprint half extent above this is treated as corrupt");

  d.section("global", "the OctoMap runs on its own thread (it must never delay the local grid)");
  d.integer_as("global.max_queued_scans", &c.max_queued_scans, {1, 1000}, "",
               "scans waiting for the OctoMap thread; when full the oldest is dropped (counted)");

  d.section("persistence", "");
  d.text("persistence.prior_map", &c.prior_map_path,
         "OctoMap .bt loaded at start (\"\" = start empty); unreadable, corrupt or another resolution stops start-up "
         "(one line naming the file)");
  d.text("persistence.save_path", &c.save_path,
         "where a SAVE command without a path, SIGUSR1 and the exit save write (relative: to the working directory)");
  d.flag("persistence.save_on_exit", &c.save_on_exit, "write save_path when the process exits");
  d.rule("persistence.save_path", [&c] { return !(c.save_on_exit && c.save_path.empty()); },
         "must be set when save_on_exit is true");

  d.section("publish", "");
  d.number("publish.local_rate_hz", &c.local_rate_hz, {0.1, 100.0}, "Hz", "map/local");
  d.number("publish.octomap_rate_hz", &c.octomap_rate_hz, {0.0, 10.0}, "Hz", "map/octomap (0: never)");

  // The file's form becomes the maps' settings: one resolution and one occupancy rule for both
  // maps, the local grid's extent and its inflation (radius + margin).
  d.derive([&c] {
    c.local.size_m = Eigen::Vector3d(c.local_size_m[0], c.local_size_m[1], c.local_size_m[2]);
    c.local.inflation_m = c.vehicle_radius_m + c.inflation_margin_m;
    c.global.resolution_m = c.local.resolution_m;
    c.global.occupancy = c.local.occupancy;
  });
}

MapServerConfig read_map_server_config(const Config& cfg) {
  return load_declared<MapServerConfig>(cfg, declare_parameters);
}

MapServerConfig default_map_server_config() { return declared_defaults<MapServerConfig>("map", declare_parameters); }

ParameterDocs map_server_parameter_docs() { return declared_docs<MapServerConfig>("map", declare_parameters); }

}  // namespace kestrel::mapping
