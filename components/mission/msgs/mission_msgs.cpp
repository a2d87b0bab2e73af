#include "kestrel/mission/mission_msgs.hpp"

#include "kestrel/runtime/convert.hpp"

namespace kestrel::mission {

VehicleState from_msg(const kestrel_msgs::msg::VehicleStatus& m) {
  VehicleState s;
  s.link_up = m.link_up();
  s.armed = m.armed();
  s.phase = static_cast<FlightPhase>(m.flight_phase());
  s.mode = m.mode();
  return s;
}

VehicleOdometry from_msg(const nav_msgs::msg::Odometry& m) {
  VehicleOdometry o;
  o.stamp_s = runtime::to_seconds(m.header().stamp());
  o.position_m = runtime::from_msg(m.pose().pose().position());
  const Eigen::Quaterniond q_world_body = runtime::from_msg(m.pose().pose().orientation());
  o.velocity_mps = q_world_body * runtime::from_msg(m.twist().twist().linear());
  return o;
}

CommandAck from_msg(const kestrel_msgs::msg::VehicleCommandAck& m) {
  return CommandAck{m.request_id(), static_cast<AckResult>(m.result()), m.message()};
}

ComponentState component_state(uint8_t health_state) { return static_cast<ComponentState>(health_state); }

kestrel_msgs::msg::VehicleCommand to_msg(const CommandRequest& c, double now_s) {
  kestrel_msgs::msg::VehicleCommand m;
  m.header().stamp(runtime::to_time_msg(now_s));
  m.request_id(c.request_id);
  m.command(static_cast<uint8_t>(c.command));
  m.altitude_m(c.altitude_m);
  return m;
}

geometry_msgs::msg::PoseStamped goal_msg(const Eigen::Vector3d& goal_m, double now_s) {
  geometry_msgs::msg::PoseStamped g;
  g.header().stamp(runtime::to_time_msg(now_s));
  g.header().frame_id("world");
  g.pose().position(runtime::to_point(goal_m));
  g.pose().orientation().w(1.0);
  return g;
}

}  // namespace kestrel::mission
