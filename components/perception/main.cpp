// kestrel-perception: occlusion-aware dynamic perception (paper §III; components/perception/README.md).
//   kestrel-perception [--config config/perception.yaml] [--set key=value] ...
// Depth images, camera info and odometry in; perception/obstacles (moving ellipsoids) and
// perception/scan (the classified cloud for the map server) out, one of each per processed
// frame, stamped with the depth image's stamp. The work is in the kestrel_perception library.
#include "kestrel/perception/perception_config.hpp"
#include "kestrel/runtime/component.hpp"
#include "process/perception_process.hpp"

int main(int argc, char** argv) {
  kestrel::runtime::ComponentSpec spec;
  spec.name = "perception";
  spec.binary = "kestrel-perception";
  spec.summary = "Dynamic perception (paper §III): depth + odometry -> tracked, classified obstacles and the scan";
  spec.parameters = kestrel::perception::perception_parameter_docs;
  spec.start = [](kestrel::runtime::Node& node, const kestrel::Config& config) {
    return std::make_shared<kestrel::perception::PerceptionProcess>(node, config);
  };
  return kestrel::runtime::run_component(argc, argv, spec);
}
