#include "kestrel/fc/bridge_config.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace kestrel::fc {
namespace {

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("fc bridge: " + what);
}

bool in(double v, double lo, double hi) { return std::isfinite(v) && v >= lo && v <= hi; }

}  // namespace

void BridgeConfig::validate() const {
  require(system_id != 0, "system_id must be 1..255");
  require(!(system_id == fc.system_id && component_id == fc.component_id),
          "our MAVLink system/component ids must differ from the flight controller's");
  fc.validate();
  require(in(heartbeat_period_s, 0.1, 10.0), "heartbeat_period_s must be in [0.1, 10]");
  require(in(odometry_rate_hz, 1.0, 500.0), "odometry_rate_hz must be in [1, 500]");
  require(in(byte_time_s, 0.0, 1e-2), "byte_time_s must be in [0, 0.01]");
  odometry.validate();
  clock.validate();
  require(in(odometry_timeout_s, 0.01, 10.0), "odometry timeout_s must be in [0.01, 10]");
  setpoints.validate();
  trajectory.validate();
  geofence.validate();
  require(in(takeoff.climb_rate_mps, 0.05, 5.0), "takeoff climb_rate_mps must be in [0.05, 5]");
  require(in(takeoff.min_height_m, 0.05, 10.0), "takeoff min_height_m must be in [0.05, 10]");
  require(in(takeoff.max_altitude_m, 0.1, 500.0), "takeoff max_altitude_m must be in [0.1, 500]");
  require(in(takeoff.reached_tolerance_m, 0.01, 2.0), "takeoff reached_tolerance_m must be in [0.01, 2]");
  require(in(px4_prestream_s, 0.0, 10.0), "px4_prestream_s must be in [0, 10]");
  commands.validate();
  require(!planner.enabled || !planner.instance.empty(), "planner instance must not be empty");
  require(in(planner.timeout_s, 0.1, 60.0), "planner timeout_s must be in [0.1, 60]");
  require(ground_link.source == GroundLinkSource::None || !ground_link.instance.empty(),
          "ground_link instance must not be empty");
  require(in(ground_link.timeout_s, 0.1, 600.0), "ground_link timeout_s must be in [0.1, 600]");
}

}  // namespace kestrel::fc
