#include "messages.hpp"

#include "kestrel/runtime/convert.hpp"

namespace kestrel::fc::process {

using kestrel::runtime::from_msg;
using kestrel::runtime::to_point;
using kestrel::runtime::to_quaternion;
using kestrel::runtime::to_seconds;
using kestrel::runtime::to_time_msg;
using kestrel::runtime::to_vector3;

CommandRequest from_msg(const kestrel_msgs::msg::VehicleCommand& m) {
  return CommandRequest{m.request_id(), m.command(), m.altitude_m()};
}

nav_msgs::msg::Odometry to_msg(const VehicleOdometry& o) {
  nav_msgs::msg::Odometry m;
  m.header().stamp(to_time_msg(o.stamp_s));
  m.header().frame_id(kWorldFrame);
  m.child_frame_id(kBodyFrame);
  m.pose().pose().position(to_point(o.position_enu));
  m.pose().pose().orientation(to_quaternion(o.q_enu_flu));
  m.twist().twist().linear(to_vector3(o.velocity_flu));  // body frame, as ROS says
  m.twist().twist().angular(to_vector3(o.angular_velocity_flu));
  return m;
}

kestrel_msgs::msg::PositionSetpoint to_msg(const Setpoint& s) {
  kestrel_msgs::msg::PositionSetpoint m;
  m.header().stamp(to_time_msg(s.stamp_s));
  m.header().frame_id(kWorldFrame);
  m.position(to_point(s.position));
  m.velocity(to_vector3(s.velocity));
  m.acceleration(to_vector3(s.acceleration));
  m.yaw(s.yaw_rad);
  m.yaw_rate(s.yaw_rate_radps);
  m.trajectory_id(s.trajectory_id);
  m.source(static_cast<uint8_t>(s.source));
  return m;
}

namespace VSC = kestrel_msgs::msg::VehicleStatus_Constants;
static_assert(static_cast<uint8_t>(FlightPhase::Ground) == VSC::PHASE_GROUND &&
              static_cast<uint8_t>(FlightPhase::TakingOff) == VSC::PHASE_TAKING_OFF &&
              static_cast<uint8_t>(FlightPhase::Airborne) == VSC::PHASE_AIRBORNE &&
              static_cast<uint8_t>(FlightPhase::Landing) == VSC::PHASE_LANDING,
              "FlightPhase must match VehicleStatus PHASE_*");

kestrel_msgs::msg::VehicleStatus to_msg(const BridgeStatus& s, double now_s) {
  namespace C = kestrel_msgs::msg::VehicleStatus_Constants;
  kestrel_msgs::msg::VehicleStatus m;
  m.header().stamp(to_time_msg(now_s));
  m.link_up(s.link_up);
  m.link_age_s(s.link_age_s);
  m.link_drops(s.link_drops);
  m.autopilot(!s.autopilot_seen ? C::AUTOPILOT_UNKNOWN
              : s.autopilot == Autopilot::Px4 ? C::AUTOPILOT_PX4
                                              : C::AUTOPILOT_ARDUPILOT);
  m.armed(s.armed);
  m.mode(s.mode);
  m.offboard(s.offboard);
  m.following(s.following);
  m.battery_voltage_v(s.battery_voltage_v);
  m.battery_remaining(s.battery_remaining);
  m.failsafe(static_cast<uint8_t>(s.failsafe));  // Failsafe values are VehicleStatus FAILSAFE_*
  m.failsafe_reason(s.failsafe_reason);
  m.flight_phase(static_cast<uint8_t>(s.phase));  // FlightPhase values are VehicleStatus PHASE_*
  return m;
}

kestrel_msgs::msg::VehicleCommandAck to_msg(const CommandReply& r, double now_s) {
  kestrel_msgs::msg::VehicleCommandAck m;
  m.header().stamp(to_time_msg(now_s));
  m.request_id(r.request_id);
  m.command(r.command);
  m.result(static_cast<uint8_t>(r.result));  // CommandResult values are VehicleCommandAck RESULT_*
  m.message(r.message);
  return m;
}

}  // namespace kestrel::fc::process
