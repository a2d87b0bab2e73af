// kestrel-sim's parameters: the keys the process reads itself (scenario, rates, the vehicle's
// collision sphere, when the agents start, the MAVLink link), and the declarations of the whole
// config/sim.yaml — these, the depth camera's (DepthCameraConfig::declare) and the vehicle's
// (declare_vehicle_parameters) — from which the shipped file and the README's table are rendered.
#pragma once

#include <cstdint>
#include <string>

#include "kestrel/common/config.hpp"
#include "kestrel/common/parameters.hpp"
#include "kestrel/mavlink/udp_link.hpp"

namespace kestrel::sim {

struct SimProcessParams {
  std::string scenario = "crossing";
  uint32_t seed = 0;  // world and motion seed; 0: the scenario file's own
  double physics_rate_hz = 500.0;
  double truth_rate_hz = 30.0;
  double vehicle_radius_m = 0.2;
  double goal_tolerance_m = 0.5;
  // When the agents start walking: at start-up, or when the vehicle first enters OFFBOARD (the
  // stack takes control), so a scenario's encounters happen at the same point of every flight
  // however long start-up and take-off took.
  enum class AgentsStart { kAtStart, kOffboard };
  AgentsStart agents_start = AgentsStart::kOffboard;
  // The autopilot's end of the MAVLink link, as PX4 SITL's offboard link: it listens on 14580
  // and sends to kestrel-fc-bridge on 14540.
  mavlink::UdpLinkConfig link{"0.0.0.0", 14580, mavlink::UdpEndpoint{"127.0.0.1", 14540}};

  // Every key of the top level and of `link`, bound to the fields of p (parameters.hpp).
  static void declare(ParameterDeclarations& d, SimProcessParams& p);
  // scenario_flag / seed_flag (command line) win over the file when not empty.
  static SimProcessParams from_config(const Config& c, const std::string& scenario_flag, const std::string& seed_flag);
};

// The declarations of every key of config/sim.yaml (kestrel-sim --print-params).
ParameterDocs sim_parameter_docs();

}  // namespace kestrel::sim
