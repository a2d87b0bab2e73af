// kestrel-map: the map server (paper §III-C; components/mapping/README.md).
//   kestrel-map [--config config/map.yaml] [--set key=value] ...
// Fuses perception/scan into the local grid (map/local) and the OctoMap (map/octomap),
// Re-Frees confirmed dynamic obstacles, saves on map/command SAVE, on SIGUSR1 and at exit.
#include "kestrel/mapping/map_server_config.hpp"
#include "kestrel/runtime/component.hpp"
#include "map_process.hpp"

int main(int argc, char** argv) {
  // Before any thread exists, so that every thread inherits the mask and only the process's
  // own signal thread takes SIGUSR1 (with sigtimedwait).
  kestrel::mapping::block_save_signal();
  kestrel::runtime::ComponentSpec spec;
  spec.name = "map";
  spec.binary = "kestrel-map";
  spec.summary = "Map server: local occupancy grid, OctoMap, Re-Free of dynamic obstacles";
  spec.parameters = kestrel::mapping::map_server_parameter_docs;
  spec.start = [](kestrel::runtime::Node& node, const kestrel::Config& config) {
    return std::make_shared<kestrel::mapping::MapProcess>(node, config);
  };
  return kestrel::runtime::run_component(argc, argv, spec);
}
