// Everything the bridge library needs to know, with checked defaults: the defaults of
// config/fc_bridge.yaml, whose keys parameters.cpp declares (meaning, unit, range) and loads.
#pragma once

#include <cstdint>
#include <string>

#include "kestrel/fc/autopilot.hpp"
#include "kestrel/fc/clock_mapper.hpp"
#include "kestrel/fc/command_runner.hpp"
#include "kestrel/fc/failsafe.hpp"
#include "kestrel/fc/fc_link_monitor.hpp"
#include "kestrel/fc/flight_trajectory.hpp"
#include "kestrel/fc/geofence.hpp"
#include "kestrel/fc/odometry_converter.hpp"
#include "kestrel/fc/setpoint_generator.hpp"

namespace kestrel::fc {

struct TakeoffConfig {
  double climb_rate_mps = 0.7;        // PX4: the setpoint climbs at this rate
  double min_height_m = 0.5;          // a target less than this above the vehicle is refused
  double max_altitude_m = 10.0;       // a target above this world z is refused
  double reached_tolerance_m = 0.15;  // within this of the target: airborne, holding
};

struct HealthWatchConfig {
  bool enabled = true;
  std::string instance = "planner";  // the system/health key watched
  double timeout_s = 2.5;            // no health sample for this long: gone (health runs at 1 Hz)
};

enum class GroundLinkSource : std::uint8_t { None, Health };

struct GroundLinkConfig {
  GroundLinkSource source = GroundLinkSource::Health;
  std::string instance = "ground";
  double timeout_s = 5.0;
  GroundLinkAction action = GroundLinkAction::Hold;
};

struct BridgeConfig {
  // MAVLink identities: ours (a companion computer on the vehicle's system) and the FC's.
  std::uint8_t system_id = 1;
  std::uint8_t component_id = 191;  // MAV_COMP_ID_ONBOARD_COMPUTER
  FcLinkConfig fc;                  // autopilot kind, FC ids, link timeouts
  double heartbeat_period_s = 1.0;
  bool request_streams = true;      // MAV_CMD_SET_MESSAGE_INTERVAL for ODOMETRY etc. at link-up
  double odometry_rate_hz = 100.0;  // the rate requested
  double byte_time_s = 0.0;         // serial: 10 / baud, subtracted from reception times; UDP: 0

  OdometryConverterConfig odometry;
  ClockMapperConfig clock;
  double odometry_timeout_s = 0.25;  // no odometry for this long: stale

  GeneratorConfig setpoints;  // yaw, brake deceleration, switch jump limits
  bool send_yaw_rate = true;
  bool send_on_new_trajectory = true;  // a trajectory that starts at once is sent at once, off-tick
  double px4_prestream_s = 1.2;        // PX4: setpoints stream this long before OFFBOARD is requested

  TrajectoryLimits trajectory;
  // A 100 m x 100 m box from 1 m below the world origin to 10 m up (a bare Geofence is no fence).
  Geofence geofence{true, Eigen::Vector3d(-50.0, -50.0, -1.0), Eigen::Vector3d(50.0, 50.0, 10.0)};
  TakeoffConfig takeoff;
  CommandRunnerConfig commands;
  HealthWatchConfig planner;
  GroundLinkConfig ground_link;
  bool reenter_control_after_link_loss = true;  // FC fell back to its hold during a link loss: retake it

  void validate() const;  // throws std::invalid_argument naming the field
};

}  // namespace kestrel::fc
