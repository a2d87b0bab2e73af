#include "sim_parameters.hpp"

#include <exception>
#include <stdexcept>

#include "kestrel/sim/depth_camera.hpp"
#include "kestrel/sim/vehicle_params.hpp"

namespace kestrel::sim {

namespace {
constexpr double kMaxSeed = 4294967295.0;
}  // namespace

// One entry per key, in the file's order: a table, so it stays one function.
void SimProcessParams::declare(ParameterDeclarations& d, SimProcessParams& p) {
  d.text("scenario", &p.scenario, "a name in config/scenarios/ or a path to a scenario file (--scenario overrides)");
  d.integer_as("seed", &p.seed, {0, kMaxSeed}, "",
               "world and motion seed; 0 = the scenario file's own (--seed overrides)");
  d.number("physics_rate_hz", &p.physics_rate_hz, {200.0, 2000.0}, "Hz",
           "physics, autopilot and MAVLink endpoint step rate");
  d.number("truth_rate_hz", &p.truth_rate_hz, {1.0, 200.0}, "Hz",
           "sim/truth rate (collisions are judged at the physics rate)");
  d.number("vehicle_radius_m", &p.vehicle_radius_m, {0.01, 2.0}, "m",
           "the vehicle as a sphere for collisions and clearance");
  d.number("goal_tolerance_m", &p.goal_tolerance_m, {0.05, 10.0}, "m",
           "sim/truth goal_reached within this distance of the scenario's goal");
  d.choice("agents_start", &p.agents_start,
           {{"at_start", AgentsStart::kAtStart}, {"offboard", AgentsStart::kOffboard}},
           "offboard: the agents stand at their t = 0 places (velocity 0) until the vehicle first enters OFFBOARD, "
           "i.e. until the stack takes control, so every flight of a seed meets the agents at the same point whatever "
           "start-up and take-off took; at_start: they walk from start-up. sim/truth carries their clock "
           "(agents_time_s, agents_moving)");

  mavlink::UdpLinkConfig& link = p.link;
  if (!link.remote) link.remote.emplace();
  d.section("link", "MAVLink on UDP, as PX4 SITL's offboard link");
  d.text("link.bind_address", &link.bind_address, "address the autopilot listens on");
  d.integer_as("link.bind_port", &link.bind_port, {1, 65535}, "", "the autopilot listens here");
  d.text("link.remote_host", &link.remote->host, "where it sends");
  d.integer_as("link.remote_port", &link.remote->port, {1, 65535}, "", "and sends here (kestrel-fc-bridge listens)");
}

SimProcessParams SimProcessParams::from_config(const Config& c, const std::string& scenario_flag,
                                               const std::string& seed_flag) {
  SimProcessParams p = load_declared<SimProcessParams>(c, declare);
  if (!scenario_flag.empty()) p.scenario = scenario_flag;
  if (!seed_flag.empty()) {
    long long seed = 0;
    try {
      std::size_t used = 0;
      seed = std::stoll(seed_flag, &used);
      if (used != seed_flag.size()) throw std::invalid_argument("");
    } catch (const std::exception&) {
      throw ConfigError("--seed " + seed_flag + ": expected a non-negative integer");
    }
    if (seed < 0 || seed > static_cast<long long>(kMaxSeed)) {
      throw ConfigError("--seed " + seed_flag + ": expected an integer in [0, 4294967295]");
    }
    p.seed = static_cast<uint32_t>(seed);
  }
  return p;
}

ParameterDocs sim_parameter_docs() {
  ParameterDeclarations d = ParameterDeclarations::describing("sim");
  d.title("kestrel-sim parameters (components/sim/README.md).",
          {"--scenario and --seed override the first two; scenario files (config/scenarios/) have their own format."});
  SimProcessParams process;
  SimProcessParams::declare(d, process);
  DepthCameraConfig camera;
  DepthCameraConfig::declare(d, camera, "camera");
  VehicleParams vehicle;
  d.section("vehicle", "the simulated quadrotor and its PX4-like flight controller (components/sim/VEHICLE.md)");
  declare_vehicle_parameters(d, vehicle, "vehicle");
  return d.finish();
}

}  // namespace kestrel::sim
