#include "kestrel/fc/parameters.hpp"

#include <cmath>
#include <stdexcept>

namespace kestrel::fc {
namespace {

constexpr double kDeg = M_PI / 180.0;

// The declarations are tables, one entry per key in the file's order, split by the file's maps.

void declare_link(ParameterDeclarations& d, FcBridgeParameters& p) {
  LinkParameters& l = p.link;
  d.section("link", "the MAVLink link to the flight controller");
  d.choice("link.type", &l.kind, {{"udp", LinkKind::Udp}, {"serial", LinkKind::Serial}},
           "which of the links below is used");
  d.section("link.udp", "");
  d.text("link.udp.bind_address", &l.udp.bind_address, "local IPv4 address (or host name) to listen on");
  d.integer_as("link.udp.bind_port", &l.udp.bind_port, {0, 65535}, "",
               "local UDP port (0: any free port); PX4 SITL sends to 14540");
  d.text("link.udp.remote_host", &l.remote_host, "where to send; \"\" = reply to whoever sent the last datagram");
  d.integer("link.udp.remote_port", &l.remote_port, {0, 65535}, "",
            "remote UDP port, 1..65535 when remote_host is set (PX4 SITL listens on 14580)");
  d.rule("link.udp.remote_port", [&l] { return l.remote_host.empty() || l.remote_port != 0; },
         "must be 1..65535 when remote_host is set");
  d.section("link.serial", "");
  d.text("link.serial.device", &l.serial.device,
         "serial device (Jetson UART; /dev/ttyACM0 for USB, /dev/ttyUSB0 for FTDI)");
  d.integer("link.serial.baud", &l.serial.baud, {1, 4000000}, "",
            "one of 9600 ... 4000000 (57600 for SiK radios); must match the FC's SERx_BAUD");
  d.number("link.serial.write_timeout_s", &l.serial.write_timeout_s, {0.001, 1.0}, "s",
           "a frame not written within this is dropped and counted");
  d.number("link.serial.reopen_interval_s", &l.reopen_interval_s, {0.1, 60.0}, "s",
           "a dead device (unplugged, hang-up) is reopened this often");
  d.derive([&p] {
    LinkParameters& l = p.link;
    l.udp.remote.reset();
    if (!l.remote_host.empty())
      l.udp.remote = mavlink::UdpEndpoint{l.remote_host, static_cast<std::uint16_t>(l.remote_port)};
    // Serial reception times are corrected by the transmission time of a byte (10 bits).
    p.bridge.byte_time_s = l.kind == LinkKind::Serial ? 10.0 / l.serial.baud : 0.0;
  });
}

void declare_mavlink(ParameterDeclarations& d, BridgeConfig& b) {
  d.section("mavlink", "our MAVLink identity, the flight controller's, and the link's timing");
  d.integer_as("mavlink.system_id", &b.system_id, {1, 255}, "",
               "our MAVLink system id: the vehicle's (same as the FC)");
  d.integer_as("mavlink.component_id", &b.component_id, {1, 255}, "",
               "our component id: MAV_COMP_ID_ONBOARD_COMPUTER = 191");
  d.integer_as("mavlink.fc_system_id", &b.fc.system_id, {1, 255}, "",
               "the flight controller's system id (PX4 MAV_SYS_ID, ArduPilot SYSID_THISMAV)");
  d.integer_as("mavlink.fc_component_id", &b.fc.component_id, {1, 255}, "",
               "its autopilot component (MAV_COMP_ID_AUTOPILOT1 = 1)");
  d.rule("mavlink", [&b] { return !(b.system_id == b.fc.system_id && b.component_id == b.fc.component_id); },
         "our MAVLink system/component ids must differ from the flight controller's");
  d.number("mavlink.heartbeat_period_s", &b.heartbeat_period_s, {0.1, 10.0}, "s",
           "our HEARTBEAT (as an onboard controller) period");
  d.number("mavlink.link_timeout_s", &b.fc.timeout_s, {0.05, 60.0}, "s",
           "no frame from the FC for this long: link down");
  d.number("mavlink.heartbeat_timeout_s", &b.fc.heartbeat_timeout_s, {0.05, 60.0}, "s",
           "no FC HEARTBEAT for this long: link down");
  d.rule("mavlink.heartbeat_timeout_s", [&b] { return b.fc.heartbeat_timeout_s >= b.fc.timeout_s; },
         "must be at least mavlink.link_timeout_s");
  d.flag("mavlink.request_streams", &b.request_streams,
         "at each link-up ask (MAV_CMD_SET_MESSAGE_INTERVAL) for ODOMETRY (PX4) or LOCAL_POSITION_NED + "
         "ATTITUDE_QUATERNION (ArduPilot) at odometry_rate_hz, EXTENDED_SYS_STATE at 5 Hz");
  d.number("mavlink.odometry_rate_hz", &b.odometry_rate_hz, {1.0, 500.0}, "Hz", "the odometry rate requested");
  d.flag("mavlink.reenter_control_after_link_loss", &b.reenter_control_after_link_loss,
         "the FC fell back to its own hold (PX4 AUTO.LOITER, ArduCopter LOITER/BRAKE) during a link loss: switch it "
         "back to OFFBOARD/GUIDED and hold");

  d.section("commands", "COMMAND_LONG retries");
  d.number("commands.retry_interval_s", &b.commands.retry_interval_s, {0.01, 10.0}, "s",
           "a COMMAND_LONG without COMMAND_ACK is resent after this");
  d.integer("commands.max_attempts", &b.commands.max_attempts, {1, 20}, "",
            "sends before a command times out (result TIMEOUT)");
  d.number("commands.in_progress_timeout_s", &b.commands.in_progress_timeout_s, {0.1, 120.0}, "s",
           "longest wait after an IN_PROGRESS ack");

  d.section("odometry", "the FC's odometry and its clock");
  d.number("odometry.timeout_s", &b.odometry_timeout_s, {0.01, 10.0}, "s",
           "no odometry for this long while flying: odometry-stale failsafe");
  d.number("odometry.odometry_absent_after_s", &b.odometry.odometry_absent_after_s, {0.01, 59.0}, "s",
           "no ODOMETRY (331) for this long: use LOCAL_POSITION_NED + ATTITUDE_QUATERNION");
  d.number("odometry.max_attitude_age_s", &b.odometry.max_attitude_age_s, {0.001, 9.0}, "s",
           "attitude further than this from a LOCAL_POSITION_NED (FC clock) is not combined");
  d.number("odometry.clock_window_s", &b.clock.window_s, {0.01, 600.0}, "s",
           "the FC-to-system clock offset is the smallest (reception - FC time) of this window");
  d.number("odometry.clock_reset_threshold_s", &b.clock.reset_threshold_s, {0.001, 3600.0}, "s",
           "a message this much later than the estimate restarts the clock map");
}

void declare_motion(ParameterDeclarations& d, FcBridgeParameters& p) {
  BridgeConfig& b = p.bridge;
  d.section("setpoints", "the setpoint stream");
  d.number("setpoints.rate_hz", &p.loop.rate_hz, {10.0, 200.0}, "Hz",
           "SET_POSITION_TARGET_LOCAL_NED rate (50; up to 100)");
  d.integer("setpoints.realtime_priority", &p.loop.realtime_priority, {0, 99}, "",
            "setpoint thread: 0 = normal scheduling, 1..99 = SCHED_FIFO priority (needs CAP_SYS_NICE)");
  d.flag("setpoints.send_yaw_rate", &b.send_yaw_rate, "also send the yaw-rate feed-forward (false: yaw only)");
  d.flag("setpoints.send_on_new_trajectory", &b.send_on_new_trajectory,
         "a trajectory that starts at once is sampled and sent at once, between ticks");
  d.number("setpoints.px4_prestream_s", &b.px4_prestream_s, {0.0, 10.0}, "s",
           "PX4: setpoints stream this long over a live link before OFFBOARD is requested");
  d.number("setpoints.brake_deceleration_mps2", &b.setpoints.brake_deceleration_mps2, {0.1, 20.0}, "m/s^2",
           "deceleration of every brake-to-a-stop");
  d.number("setpoints.max_jump_m", &b.setpoints.max_jump_m, {0.01, 100.0}, "m",
           "a new trajectory farther than this from the current setpoint at its start is refused");
  d.number("setpoints.max_velocity_jump_mps", &b.setpoints.max_velocity_jump_mps, {0.01, 100.0}, "m/s",
           "likewise for its velocity");

  YawConfig& y = b.setpoints.yaw;
  d.section("yaw", "the heading of the setpoints");
  d.choice("yaw.mode", &y.mode,
           {{"trajectory", YawMode::Trajectory}, {"travel", YawMode::Travel}, {"fixed", YawMode::Fixed}},
           "trajectory: its yaw spline, else the direction of travel; travel: the direction of travel; "
           "fixed: fixed_yaw_deg");
  d.scaled_number("yaw.fixed_yaw_deg", &y.fixed_yaw_rad, kDeg, {-180.0, 180.0}, "deg",
                  "heading in fixed mode, ENU (0 = east, 90 = north)");
  d.scaled_number("yaw.max_rate_degps", &y.max_rate_radps, kDeg, {1.0, 1000.0}, "deg/s",
                  "yaw rate limit of the commanded heading");
  d.number("yaw.min_speed_mps", &y.min_speed_mps, {0.0, 10.0}, "m/s",
           "below this horizontal speed the heading is kept (travel direction undefined)");

  TrajectoryLimits& t = b.trajectory;
  d.section("trajectory", "what a planner trajectory must satisfy to be flown");
  d.number("trajectory.max_start_age_s", &t.max_start_age_s, {0.001, 60.0}, "s",
           "a trajectory starting more than this before it arrived is refused");
  d.number("trajectory.max_start_lead_s", &t.max_start_lead_s, {0.001, 60.0}, "s",
           "a trajectory starting more than this after it arrived is refused");
  d.number("trajectory.max_duration_s", &t.max_duration_s, {0.1, 3600.0}, "s", "longer trajectories are refused");
  d.number("trajectory.max_velocity_mps", &t.max_velocity_mps, {0.1, 50.0}, "m/s",
           "a velocity control point above this is refused (the curve stays below its control points)");
  d.number("trajectory.max_acceleration_mps2", &t.max_acceleration_mps2, {0.1, 100.0}, "m/s^2",
           "likewise for acceleration control points");
  d.number("trajectory.rest_speed_mps", &t.rest_speed_mps, {0.001, 1.0}, "m/s",
           "a trajectory ending slower than this ends at rest (hold its end; else brake)");

  TakeoffConfig& to = b.takeoff;
  d.section("takeoff", "");
  d.number("takeoff.climb_rate_mps", &to.climb_rate_mps, {0.05, 5.0}, "m/s",
           "PX4: climb rate of the take-off setpoint ramp");
  d.number("takeoff.min_height_m", &to.min_height_m, {0.05, 10.0}, "m",
           "a take-off target less than this above the vehicle is refused");
  d.number("takeoff.max_altitude_m", &to.max_altitude_m, {0.1, 500.0}, "m",
           "a take-off target above this world z is refused");
  d.number("takeoff.reached_tolerance_m", &to.reached_tolerance_m, {0.01, 2.0}, "m",
           "within this of the target height the take-off is done");
}

void declare_safety(ParameterDeclarations& d, FcBridgeParameters& p) {
  BridgeConfig& b = p.bridge;
  d.section("failsafe", "");
  d.section("failsafe.planner", "the trajectory source's health");
  d.flag("failsafe.planner.enabled", &b.planner.enabled,
         "brake and hold when the planner's health is gone while following");
  d.text("failsafe.planner.instance", &b.planner.instance, "the system/health key of the trajectory source");
  d.rule("failsafe.planner.instance", [&b] { return !b.planner.enabled || !b.planner.instance.empty(); },
         "must not be empty");
  d.number("failsafe.planner.timeout_s", &b.planner.timeout_s, {0.1, 60.0}, "s",
           "no health sample for this long (health is 1 Hz), or state stopping/error: gone");
  d.section("failsafe.ground_link", "the link to the ground station");
  d.choice("failsafe.ground_link.source", &b.ground_link.source,
           {{"none", GroundLinkSource::None}, {"health", GroundLinkSource::Health}},
           "health: the ground link is alive while system/health of `instance` arrives; none: not watched");
  d.text("failsafe.ground_link.instance", &b.ground_link.instance, "the ground station's system/health key");
  d.rule("failsafe.ground_link.instance",
         [&b] { return b.ground_link.source == GroundLinkSource::None || !b.ground_link.instance.empty(); },
         "must not be empty when source is health");
  d.number("failsafe.ground_link.timeout_s", &b.ground_link.timeout_s, {0.1, 600.0}, "s",
           "silent this long after having been seen: ground link lost");
  d.choice("failsafe.ground_link.action", &b.ground_link.action,
           {{"continue", GroundLinkAction::Continue},
            {"hold", GroundLinkAction::Hold},
            {"land", GroundLinkAction::Land}},
           "what the bridge does when the ground link is lost: continue, hold (brake and hold) or land");

  d.section("geofence", "");
  d.flag("geofence.enabled", &b.geofence.enabled,
         "brake and hold at the fence (the vehicle outside, or a trajectory that would stop outside)");
  d.numbers_as("geofence.min_m", &b.geofence.min_m, {}, "m", "world ENU lower corner");
  d.numbers_as("geofence.max_m", &b.geofence.max_m, {}, "m", "world ENU upper corner");
  d.rule("geofence.max_m", [&b] { return (b.geofence.min_m.array() < b.geofence.max_m.array()).all(); },
         "must be above min_m on every axis");

  d.section("status", "");
  d.number("status.period_s", &p.status_period_s, {0.05, 10.0}, "s",
           "vehicle/status at least this often (and at once on every change)");
}

}  // namespace

void declare_parameters(ParameterDeclarations& d, FcBridgeParameters& p) {
  d.title("kestrel-fc-bridge parameters (components/fc_bridge/README.md explains the behaviour).",
          {"SI units; \"range\" is what the loader accepts.",
           "Defaults: PX4 SITL's offboard link on this host (PX4 listens on UDP 14580 and sends to 14540)."});
  d.choice("autopilot", &p.bridge.fc.autopilot, {{"px4", Autopilot::Px4}, {"ardupilot", Autopilot::ArduPilot}},
           "flight-controller firmware: px4 (flown in OFFBOARD) or ardupilot (ArduCopter, flown in GUIDED)");
  declare_link(d, p);
  declare_mavlink(d, p.bridge);
  declare_motion(d, p);
  declare_safety(d, p);
}

FcBridgeParameters load_parameters(const Config& config) {
  FcBridgeParameters p = load_declared<FcBridgeParameters>(config, declare_parameters);
  // The libraries' own checks, for what the declarations leave to them: the link's (a baud the
  // serial port does not support, listing those it does) and the bridge's.
  const bool udp = p.link.kind == LinkKind::Udp;
  try {
    if (udp) p.link.udp.validate();
    else p.link.serial.validate();
  } catch (const std::invalid_argument& e) {
    config.fail(udp ? "link.udp" : "link.serial", e.what());
  }
  try {
    p.bridge.validate();
  } catch (const std::invalid_argument& e) {
    config.fail("mavlink", e.what());
  }
  return p;
}

FcBridgeParameters default_parameters() {
  return declared_defaults<FcBridgeParameters>("fc_bridge", declare_parameters);
}

ParameterDocs fc_bridge_parameter_docs() { return declared_docs<FcBridgeParameters>("fc_bridge", declare_parameters); }

std::unique_ptr<mavlink::Link> open_link(const LinkParameters& link) {
  if (link.kind == LinkKind::Udp) return std::make_unique<mavlink::UdpLink>(link.udp);
  return std::make_unique<mavlink::SerialLink>(link.serial);
}

}  // namespace kestrel::fc
