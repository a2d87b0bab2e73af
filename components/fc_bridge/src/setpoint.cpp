#include "kestrel/fc/setpoint.hpp"

#include "kestrel/sim/fc_endpoint_frames.hpp"
#include "kestrel/mavlink/enums.hpp"

namespace kestrel::fc {

const char* to_string(SetpointSource s) {
  switch (s) {
    case SetpointSource::Trajectory: return "trajectory";
    case SetpointSource::Hold: return "hold";
    case SetpointSource::Brake: return "brake";
    case SetpointSource::Takeoff: return "takeoff";
    case SetpointSource::Land: return "land";
  }
  return "?";
}

mavlink::SetPositionTargetLocalNed to_mavlink(const Setpoint& s, std::uint32_t time_boot_ms,
                                              const SetpointTarget& target) {
  mavlink::SetPositionTargetLocalNed m;
  m.time_boot_ms = time_boot_ms;
  const Eigen::Vector3d p = sim::frames::ned_from_enu(s.position);
  const Eigen::Vector3d v = sim::frames::ned_from_enu(s.velocity);
  const Eigen::Vector3d a = sim::frames::ned_from_enu(s.acceleration);
  m.x = static_cast<float>(p.x()), m.y = static_cast<float>(p.y()), m.z = static_cast<float>(p.z());
  m.vx = static_cast<float>(v.x()), m.vy = static_cast<float>(v.y()), m.vz = static_cast<float>(v.z());
  m.afx = static_cast<float>(a.x()), m.afy = static_cast<float>(a.y()), m.afz = static_cast<float>(a.z());
  m.yaw = static_cast<float>(sim::frames::yaw_ned_from_enu(s.yaw_rad));
  // ENU yaw grows counter-clockwise seen from above, NED yaw clockwise: the rate changes sign.
  m.yaw_rate = static_cast<float>(sim::frames::yaw_rate_ned_from_enu(s.yaw_rate_radps));
  m.type_mask = target.send_yaw_rate ? 0 : mavlink::position_target_typemask::kYawRateIgnore;
  m.target_system = target.system_id;
  m.target_component = target.component_id;
  m.coordinate_frame = mavlink::mav_frame::kLocalNed;
  return m;
}

}  // namespace kestrel::fc
