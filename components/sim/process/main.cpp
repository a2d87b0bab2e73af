// kestrel-sim: worlds with moving people, a D455 depth camera and a PX4-like quadrotor.
//   kestrel-sim [--scenario NAME|FILE] [--seed N] [--config config/sim.yaml] ...
#include "kestrel/runtime/component.hpp"
#include "sim_process.hpp"

int main(int argc, char** argv) {
  std::string scenario, seed;
  kestrel::runtime::ComponentSpec spec{
      "sim", "Simulated world, D455 depth camera and PX4-like quadrotor (MAVLink on UDP)",
      [&](kestrel::runtime::Node& node, const kestrel::Config& config) {
        return std::make_shared<kestrel::sim::SimProcess>(node, config, scenario, seed);
      },
      true,
      {{"--scenario", "scenario name (config/scenarios) or file; overrides the parameter file", &scenario},
       {"--seed", "world and motion seed; overrides the parameter file", &seed}},
      "kestrel-sim"};
  return kestrel::runtime::run_component(argc, argv, spec);
}
