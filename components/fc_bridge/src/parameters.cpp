#include "kestrel/fc/parameters.hpp"

#include <cmath>
#include <stdexcept>

namespace kestrel::fc {
namespace {

constexpr double kDeg = M_PI / 180.0;

std::uint8_t get_id(const Config& c, const std::string& key, int min) {
  return static_cast<std::uint8_t>(c.get_int(key, min, 255));
}

}  // namespace

FcBridgeParameters load_parameters(const Config& config) {
  FcBridgeParameters p;
  BridgeConfig& b = p.bridge;

  const std::string autopilot = config.get_choice("autopilot", {"px4", "ardupilot"});
  b.fc.autopilot = autopilot == "px4" ? Autopilot::Px4 : Autopilot::ArduPilot;

  const Config link = config.child("link");
  p.link.kind = link.get_choice("type", {"udp", "serial"}) == "udp" ? LinkKind::Udp : LinkKind::Serial;
  const Config udp = link.child("udp");
  p.link.udp.bind_address = udp.get<std::string>("bind_address");
  p.link.udp.bind_port = static_cast<std::uint16_t>(udp.get_int("bind_port", 0, 65535));
  const std::string remote_host = udp.get<std::string>("remote_host");
  const int remote_port = udp.get_int("remote_port", 0, 65535);
  if (!remote_host.empty()) {
    if (remote_port == 0) udp.fail("remote_port", "must be 1..65535 when remote_host is set");
    p.link.udp.remote = mavlink::UdpEndpoint{remote_host, static_cast<std::uint16_t>(remote_port)};
  }
  const Config serial = link.child("serial");
  p.link.serial.device = serial.get<std::string>("device");
  p.link.serial.baud = serial.get_int("baud", 1, 4000000);
  p.link.serial.write_timeout_s = serial.get_double("write_timeout_s", 0.001, 1.0);
  p.link.reopen_interval_s = serial.get_double("reopen_interval_s", 0.1, 60.0);
  try {
    if (p.link.kind == LinkKind::Udp) p.link.udp.validate();
    else p.link.serial.validate();
  } catch (const std::invalid_argument& e) {
    link.fail(p.link.kind == LinkKind::Udp ? "udp" : "serial", e.what());
  }
  b.byte_time_s = p.link.kind == LinkKind::Serial ? 10.0 / p.link.serial.baud : 0.0;

  const Config ml = config.child("mavlink");
  b.system_id = get_id(ml, "system_id", 1);
  b.component_id = get_id(ml, "component_id", 1);
  b.fc.system_id = get_id(ml, "fc_system_id", 1);
  b.fc.component_id = get_id(ml, "fc_component_id", 1);
  b.heartbeat_period_s = ml.get_double("heartbeat_period_s", 0.1, 10.0);
  b.fc.timeout_s = ml.get_double("link_timeout_s", 0.05, 60.0);
  b.fc.heartbeat_timeout_s = ml.get_double("heartbeat_timeout_s", b.fc.timeout_s, 60.0);
  b.request_streams = ml.get<bool>("request_streams");
  b.odometry_rate_hz = ml.get_double("odometry_rate_hz", 1.0, 500.0);
  b.reenter_control_after_link_loss = ml.get<bool>("reenter_control_after_link_loss");

  const Config cmd = config.child("commands");
  b.commands.retry_interval_s = cmd.get_double("retry_interval_s", 0.01, 10.0);
  b.commands.max_attempts = cmd.get_int("max_attempts", 1, 20);
  b.commands.in_progress_timeout_s = cmd.get_double("in_progress_timeout_s", 0.1, 120.0);

  const Config odo = config.child("odometry");
  b.odometry_timeout_s = odo.get_double("timeout_s", 0.01, 10.0);
  b.odometry.odometry_absent_after_s = odo.get_double("odometry_absent_after_s", 0.01, 59.0);
  b.odometry.max_attitude_age_s = odo.get_double("max_attitude_age_s", 0.001, 9.0);
  b.clock.window_s = odo.get_double("clock_window_s", 0.01, 600.0);
  b.clock.reset_threshold_s = odo.get_double("clock_reset_threshold_s", 0.001, 3600.0);

  const Config sp = config.child("setpoints");
  p.loop.rate_hz = sp.get_double("rate_hz", 10.0, 200.0);
  p.loop.realtime_priority = sp.get_int("realtime_priority", 0, 99);
  b.send_yaw_rate = sp.get<bool>("send_yaw_rate");
  b.send_on_new_trajectory = sp.get<bool>("send_on_new_trajectory");
  b.px4_prestream_s = sp.get_double("px4_prestream_s", 0.0, 10.0);
  b.setpoints.brake_deceleration_mps2 = sp.get_double("brake_deceleration_mps2", 0.1, 20.0);
  b.setpoints.max_jump_m = sp.get_double("max_jump_m", 0.01, 100.0);
  b.setpoints.max_velocity_jump_mps = sp.get_double("max_velocity_jump_mps", 0.01, 100.0);

  const Config yaw = config.child("yaw");
  const std::string mode = yaw.get_choice("mode", {"trajectory", "travel", "fixed"});
  b.setpoints.yaw.mode = mode == "trajectory" ? YawMode::Trajectory : mode == "travel" ? YawMode::Travel : YawMode::Fixed;
  b.setpoints.yaw.fixed_yaw_rad = yaw.get_double("fixed_yaw_deg", -180.0, 180.0) * kDeg;
  b.setpoints.yaw.max_rate_radps = yaw.get_double("max_rate_degps", 1.0, 1000.0) * kDeg;
  b.setpoints.yaw.min_speed_mps = yaw.get_double("min_speed_mps", 0.0, 10.0);

  const Config tr = config.child("trajectory");
  b.trajectory.max_start_age_s = tr.get_double("max_start_age_s", 0.001, 60.0);
  b.trajectory.max_start_lead_s = tr.get_double("max_start_lead_s", 0.001, 60.0);
  b.trajectory.max_duration_s = tr.get_double("max_duration_s", 0.1, 3600.0);
  b.trajectory.max_velocity_mps = tr.get_double("max_velocity_mps", 0.1, 50.0);
  b.trajectory.max_acceleration_mps2 = tr.get_double("max_acceleration_mps2", 0.1, 100.0);
  b.trajectory.rest_speed_mps = tr.get_double("rest_speed_mps", 0.001, 1.0);

  const Config to = config.child("takeoff");
  b.takeoff.climb_rate_mps = to.get_double("climb_rate_mps", 0.05, 5.0);
  b.takeoff.min_height_m = to.get_double("min_height_m", 0.05, 10.0);
  b.takeoff.max_altitude_m = to.get_double("max_altitude_m", 0.1, 500.0);
  b.takeoff.reached_tolerance_m = to.get_double("reached_tolerance_m", 0.01, 2.0);

  const Config fs = config.child("failsafe");
  const Config planner = fs.child("planner");
  b.planner.enabled = planner.get<bool>("enabled");
  b.planner.instance = planner.get<std::string>("instance");
  b.planner.timeout_s = planner.get_double("timeout_s", 0.1, 60.0);
  if (b.planner.enabled && b.planner.instance.empty()) planner.fail("instance", "must not be empty");
  const Config ground = fs.child("ground_link");
  b.ground_link.source = ground.get_choice("source", {"none", "health"}) == "none" ? GroundLinkSource::None
                                                                                   : GroundLinkSource::Health;
  b.ground_link.instance = ground.get<std::string>("instance");
  b.ground_link.timeout_s = ground.get_double("timeout_s", 0.1, 600.0);
  const std::string action = ground.get_choice("action", {"continue", "hold", "land"});
  b.ground_link.action = action == "continue" ? GroundLinkAction::Continue
                         : action == "hold"   ? GroundLinkAction::Hold
                                              : GroundLinkAction::Land;
  if (b.ground_link.source == GroundLinkSource::Health && b.ground_link.instance.empty())
    ground.fail("instance", "must not be empty when source is health");

  const Config fence = config.child("geofence");
  b.geofence.enabled = fence.get<bool>("enabled");
  const auto lo = fence.get_doubles("min_m", 3), hi = fence.get_doubles("max_m", 3);
  b.geofence.min_m = Eigen::Vector3d(lo[0], lo[1], lo[2]);
  b.geofence.max_m = Eigen::Vector3d(hi[0], hi[1], hi[2]);
  if (!(b.geofence.min_m.array() < b.geofence.max_m.array()).all()) fence.fail("max_m", "must be above min_m on every axis");

  p.status_period_s = config.child("status").get_double("period_s", 0.05, 10.0);

  try {
    b.validate();
  } catch (const std::invalid_argument& e) {
    config.fail("mavlink", e.what());
  }
  return p;
}

std::unique_ptr<mavlink::Link> open_link(const LinkParameters& link) {
  if (link.kind == LinkKind::Udp) return std::make_unique<mavlink::UdpLink>(link.udp);
  return std::make_unique<mavlink::SerialLink>(link.serial);
}

}  // namespace kestrel::fc
