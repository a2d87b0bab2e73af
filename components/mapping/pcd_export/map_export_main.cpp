// kestrel-map-export: an OctoMap .bt (what kestrel-map saves) -> a PCD of its occupied voxel
// centres, for CloudCompare or pcl_viewer. An offline tool: PCD writing links PCL's I/O (and
// VTK), which the flight processes do without (components/mapping/README.md, "PCD export").
//
//   kestrel-map-export [--config config/map.yaml] [--set key=value] [--ascii] MAP.bt OUT.pcd
//
// The resolution and the occupancy threshold are the map server's (the same file kestrel-map
// reads); a .bt of another resolution is refused with its name. Exit 0 written, 1 on a bad map
// or an unwritable output, 2 on a configuration error.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "kestrel/common/config.hpp"
#include "kestrel/mapping/map_server_config.hpp"
#include "kestrel/mapping_export/occupied_voxels.hpp"
#include "kestrel/perception_pcl/conversions.hpp"
#include "kestrel/perception_pcl/pcd_file.hpp"

int main(int argc, char** argv) {
  std::string config_path = "config/map.yaml", bt_path, pcd_path;
  std::vector<std::string> sets;
  bool ascii = false;
  CLI::App app{"Write the occupied voxels of a kestrel-map .bt file as a PCD point cloud", "kestrel-map-export"};
  app.add_option("--config", config_path, "the map server's parameters (resolution, occupancy threshold)");
  app.add_option("--set", sets, "override a parameter: key=value");
  app.add_flag("--ascii", ascii, "ASCII PCD (default: binary)");
  app.add_option("map", bt_path, "OctoMap .bt file")->required();
  app.add_option("out", pcd_path, "PCD file to write")->required();
  CLI11_PARSE(app, argc, argv);

  kestrel::mapping::MapServerConfig config;
  try {
    kestrel::Config file = kestrel::Config::from_file(config_path);
    for (const std::string& s : sets) file.apply_override(s);
    config = kestrel::mapping::read_map_server_config(file);
    file.finish();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "kestrel-map-export: %s\n", e.what());
    return 2;
  }
  kestrel::mapping::GlobalMap map(config.global);
  const kestrel::mapping::IoResult loaded = map.load_bt(bt_path);
  if (!loaded.ok) {
    std::fprintf(stderr, "kestrel-map-export: %s\n", loaded.message.c_str());
    return 1;
  }
  std::vector<Eigen::Vector3f> centres;
  try {
    centres = kestrel::mapping::occupied_voxel_centres(map);
  } catch (const std::length_error& e) {
    std::fprintf(stderr, "kestrel-map-export: %s: %s\n", bt_path.c_str(), e.what());
    return 1;
  }
  namespace pb = kestrel::perception::pcl_bridge;
  const std::string error =
      pb::save_pcd(pb::to_pcl(centres), pcd_path, ascii ? pb::PcdEncoding::kAscii : pb::PcdEncoding::kBinary);
  if (!error.empty()) {
    std::fprintf(stderr, "kestrel-map-export: %s\n", error.c_str());
    return 1;
  }
  std::printf("%s: %zu occupied voxels of %.3g m (%zu leaves) -> %s\n", bt_path.c_str(), centres.size(),
              config.global.resolution_m, map.leaf_count(), pcd_path.c_str());
  return 0;
}
