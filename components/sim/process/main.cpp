// kestrel-sim: worlds with moving people, a D455 depth camera and a PX4-like quadrotor.
//   kestrel-sim [--scenario NAME|FILE] [--seed N] [--config config/sim.yaml] ...
#include "kestrel/runtime/component.hpp"
#include "sim_parameters.hpp"
#include "sim_process.hpp"

int main(int argc, char** argv) {
  std::string scenario, seed;
  kestrel::runtime::ComponentSpec spec;
  spec.name = "sim";
  spec.binary = "kestrel-sim";
  spec.summary = "Simulated world, D455 depth camera and PX4-like quadrotor (MAVLink on UDP)";
  spec.parameters = kestrel::sim::sim_parameter_docs;
  spec.extra_flags = {
      {"--scenario", "scenario name (config/scenarios) or file; overrides the parameter file", &scenario},
      {"--seed", "world and motion seed; overrides the parameter file", &seed}};
  spec.start = [&](kestrel::runtime::Node& node, const kestrel::Config& config) {
    return std::make_shared<kestrel::sim::SimProcess>(node, config, scenario, seed);
  };
  return kestrel::runtime::run_component(argc, argv, spec);
}
