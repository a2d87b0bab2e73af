// kestrel-fc-bridge: MAVLink v2 to the flight controller (PX4 OFFBOARD / ArduCopter GUIDED):
// odometry in, B-spline setpoints out, commands and failsafes. README.md has topics, parameters
// and failure behaviour; the work is in the kestrel_fc library. The component name "fc_bridge"
// picks config/fc_bridge.yaml and the health key; the binary is kestrel-fc-bridge.
#include "kestrel/fc/parameters.hpp"
#include "kestrel/runtime/component.hpp"
#include "process/fc_bridge_process.hpp"

int main(int argc, char** argv) {
  kestrel::runtime::ComponentSpec spec;
  spec.name = "fc_bridge";
  spec.binary = "kestrel-fc-bridge";
  spec.summary = "Flight-controller bridge: MAVLink odometry in, trajectory setpoints out, commands, failsafes";
  spec.parameters = kestrel::fc::fc_bridge_parameter_docs;
  spec.start = [](kestrel::runtime::Node& node, const kestrel::Config& config) {
    return std::make_shared<kestrel::fc::process::FcBridgeProcess>(node, config);
  };
  return kestrel::runtime::run_component(argc, argv, spec);
}
