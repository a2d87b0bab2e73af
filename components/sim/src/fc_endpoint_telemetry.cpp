// FcEndpoint, the outbound side: the telemetry streams PX4 sends on its offboard link, built
// from the autopilot's state and converted to NED/FRD here.
#include <algorithm>
#include <cmath>
#include <limits>

#include "kestrel/mavlink/autopilot_modes.hpp"
#include "kestrel/mavlink/enums.hpp"
#include "kestrel/mavlink/messages.hpp"
#include "kestrel/sim/fc_endpoint.hpp"
#include "kestrel/mavlink/frames.hpp"

namespace kestrel::sim {
namespace {

namespace mav = kestrel::mavlink;

// MAV_SYS_STATUS_SENSOR bits (common.xml) of what a PX4 quadrotor reports; not in enums.hpp.
constexpr std::uint32_t kSensorGyro = 0x1;
constexpr std::uint32_t kSensorAccel = 0x2;
constexpr std::uint32_t kSensorMag = 0x4;
constexpr std::uint32_t kSensorBaro = 0x8;
constexpr std::uint32_t kSensorAhrs = 0x200000;
constexpr std::uint32_t kSensorBattery = 0x2000000;

// Variances ODOMETRY carries on its diagonals (the rest NaN, as PX4 sends it). The simulator
// reports ground truth; these say "small, known" without claiming zero.
constexpr float kPositionVariance_m2 = 1e-4F;
constexpr float kOrientationVariance_rad2 = 1e-6F;
constexpr float kVelocityVariance_m2ps2 = 1e-4F;

struct Px4Mode {
  std::uint8_t base_flags;
  std::uint32_t custom_mode;
};

// PX4's get_mavlink_navigation_mode(): the flags each mode sets besides CUSTOM_MODE_ENABLED.
Px4Mode px4_mode_of(FlightMode mode) {
  using namespace mav::mav_mode_flag;
  const std::uint8_t auto_flags = kAutoEnabled | kStabilizeEnabled | kGuidedEnabled;
  switch (mode) {
    case FlightMode::kPosctl:
      return {kManualInputEnabled | kStabilizeEnabled | kGuidedEnabled, mav::px4_custom_mode(mav::px4_main_mode::kPosctl)};
    case FlightMode::kAutoTakeoff:
      return {auto_flags, mav::px4_custom_mode(mav::px4_main_mode::kAuto, mav::px4_auto_sub_mode::kTakeoff)};
    case FlightMode::kAutoLoiter:
      return {auto_flags, mav::px4_custom_mode(mav::px4_main_mode::kAuto, mav::px4_auto_sub_mode::kLoiter)};
    case FlightMode::kAutoLand:
      return {auto_flags, mav::px4_custom_mode(mav::px4_main_mode::kAuto, mav::px4_auto_sub_mode::kLand)};
    case FlightMode::kOffboard:
      return {auto_flags, mav::px4_custom_mode(mav::px4_main_mode::kOffboard)};
  }
  return {0, 0};
}

std::uint8_t landed_state_of(LandedState s) {
  switch (s) {
    case LandedState::kOnGround: return mav::mav_landed_state::kOnGround;
    case LandedState::kTakeoff: return mav::mav_landed_state::kTakeoff;
    case LandedState::kInAir: return mav::mav_landed_state::kInAir;
    case LandedState::kLanding: return mav::mav_landed_state::kLanding;
  }
  return mav::mav_landed_state::kUndefined;
}

std::uint8_t severity_of(AutopilotEvent::Severity s) {
  switch (s) {
    case AutopilotEvent::Severity::kInfo: return mav::mav_severity::kInfo;
    case AutopilotEvent::Severity::kWarning: return mav::mav_severity::kWarning;
    case AutopilotEvent::Severity::kCritical: return mav::mav_severity::kCritical;
  }
  return mav::mav_severity::kInfo;
}

template <class T>
T saturate(double value) {
  const double lo = static_cast<double>(std::numeric_limits<T>::min());
  const double hi = static_cast<double>(std::numeric_limits<T>::max());
  return static_cast<T>(std::clamp(std::round(value), lo, hi));
}

// One builder per telemetry message, from the autopilot's state (ENU/FLU) to what PX4 sends.

mav::Heartbeat heartbeat_of(FlightMode flight_mode, bool armed) {
  const Px4Mode mode = px4_mode_of(flight_mode);
  mav::Heartbeat hb;
  hb.type = mav::mav_type::kQuadrotor;
  hb.autopilot = mav::mav_autopilot::kPx4;
  hb.base_mode = mav::mav_mode_flag::kCustomModeEnabled | mode.base_flags | (armed ? mav::mav_mode_flag::kSafetyArmed : 0);
  hb.custom_mode = mode.custom_mode;
  hb.system_status = armed ? mav::mav_state::kActive : mav::mav_state::kStandby;
  return hb;
}

mav::SysStatus sys_status_of(const Battery& battery, double bad_crc) {
  const std::uint32_t sensors = kSensorGyro | kSensorAccel | kSensorMag | kSensorBaro | kSensorAhrs | kSensorBattery;
  mav::SysStatus st;
  st.onboard_control_sensors_present = sensors;
  st.onboard_control_sensors_enabled = sensors;
  st.onboard_control_sensors_health =
      battery.remaining() >= battery.params().critical_remaining ? sensors : sensors & ~kSensorBattery;
  st.voltage_battery = std::min<std::uint16_t>(saturate<std::uint16_t>(battery.voltage_v() * 1000.0), 65534);
  st.current_battery = saturate<std::int16_t>(battery.current_a() * 100.0);
  st.battery_remaining = saturate<std::int8_t>(std::ceil(battery.remaining() * 100.0));
  st.errors_comm = saturate<std::uint16_t>(bad_crc);
  return st;
}

mav::ExtendedSysState extended_sys_state_of(LandedState landed) {
  mav::ExtendedSysState ex;
  ex.vtol_state = mav::mav_vtol_state::kUndefined;  // what PX4 sends for a multicopter
  ex.landed_state = landed_state_of(landed);
  return ex;
}

mav::AttitudeQuaternion attitude_of(const QuadrotorState& s, std::uint32_t time_boot_ms) {
  const Eigen::Quaterniond q = mavlink::frames::q_ned_frd_from_enu_flu(s.q_world_body);
  const Eigen::Vector3d rates_frd = mavlink::frames::frd_from_flu(s.angular_velocity_body_radps);
  mav::AttitudeQuaternion att;
  att.time_boot_ms = time_boot_ms;
  att.q1 = static_cast<float>(q.w());
  att.q2 = static_cast<float>(q.x());
  att.q3 = static_cast<float>(q.y());
  att.q4 = static_cast<float>(q.z());
  att.rollspeed = static_cast<float>(rates_frd.x());
  att.pitchspeed = static_cast<float>(rates_frd.y());
  att.yawspeed = static_cast<float>(rates_frd.z());
  return att;
}

mav::LocalPositionNed local_position_of(const Eigen::Vector3d& position_ned, const Eigen::Vector3d& velocity_ned,
                                        std::uint32_t time_boot_ms) {
  mav::LocalPositionNed lp;
  lp.time_boot_ms = time_boot_ms;
  lp.x = static_cast<float>(position_ned.x());
  lp.y = static_cast<float>(position_ned.y());
  lp.z = static_cast<float>(position_ned.z());
  lp.vx = static_cast<float>(velocity_ned.x());
  lp.vy = static_cast<float>(velocity_ned.y());
  lp.vz = static_cast<float>(velocity_ned.z());
  return lp;
}

// As PX4 (1.14+) sends EKF2's estimate: pose in local NED, velocity in local NED
// (child_frame_id MAV_FRAME_LOCAL_NED), body rates FRD, variances on the diagonals.
mav::Odometry odometry_of(const QuadrotorState& s, const Eigen::Vector3d& position_ned,
                          const Eigen::Vector3d& velocity_ned, std::uint64_t now_us) {
  const Eigen::Quaterniond q = mavlink::frames::q_ned_frd_from_enu_flu(s.q_world_body);
  const Eigen::Vector3d rates_frd = mavlink::frames::frd_from_flu(s.angular_velocity_body_radps);
  mav::Odometry od;
  od.time_usec = now_us;
  od.frame_id = mav::mav_frame::kLocalNed;
  od.child_frame_id = mav::mav_frame::kLocalNed;
  od.x = static_cast<float>(position_ned.x());
  od.y = static_cast<float>(position_ned.y());
  od.z = static_cast<float>(position_ned.z());
  od.q = {static_cast<float>(q.w()), static_cast<float>(q.x()), static_cast<float>(q.y()), static_cast<float>(q.z())};
  od.vx = static_cast<float>(velocity_ned.x());
  od.vy = static_cast<float>(velocity_ned.y());
  od.vz = static_cast<float>(velocity_ned.z());
  od.rollspeed = static_cast<float>(rates_frd.x());
  od.pitchspeed = static_cast<float>(rates_frd.y());
  od.yawspeed = static_cast<float>(rates_frd.z());
  od.pose_covariance.fill(std::numeric_limits<float>::quiet_NaN());
  od.velocity_covariance.fill(std::numeric_limits<float>::quiet_NaN());
  for (const int i : {0, 6, 11}) {  // x, y, z rows of the upper triangle
    od.pose_covariance[static_cast<std::size_t>(i)] = kPositionVariance_m2;
    od.velocity_covariance[static_cast<std::size_t>(i)] = kVelocityVariance_m2ps2;
  }
  for (const int i : {15, 18, 20}) od.pose_covariance[static_cast<std::size_t>(i)] = kOrientationVariance_rad2;
  od.reset_counter = 0;
  od.estimator_type = mav::mav_estimator_type::kAutopilot;
  od.quality = 100;
  return od;
}

}  // namespace

void FcEndpoint::poll(std::vector<mav::EncodedFrame>& out) {
  const std::uint64_t now = autopilot_.time_us();
  for (Stream& s : streams_) {
    if (s.interval_us <= 0 || now < s.next_us) continue;
    emit(s, out);
    s.next_us += static_cast<std::uint64_t>(s.interval_us);
    if (s.next_us <= now) s.next_us = now + static_cast<std::uint64_t>(s.interval_us);  // no bursts to catch up
  }
  for (const AutopilotEvent& e : autopilot_.take_events()) {
    mav::Statustext text;
    text.severity = severity_of(e.severity);
    text.set_text(e.text);
    out_frame(sender_.encode(text), out);
  }
}

void FcEndpoint::emit(Stream& stream, std::vector<mav::EncodedFrame>& out) {
  const QuadrotorState& s = autopilot_.quadrotor().state();
  const std::uint64_t now_us = autopilot_.time_us();
  const auto time_boot_ms = static_cast<std::uint32_t>(now_us / 1000);
  const Eigen::Vector3d position_ned = mavlink::frames::ned_from_enu(s.position_m - origin_m_);
  const Eigen::Vector3d velocity_ned = mavlink::frames::ned_from_enu(s.velocity_mps);

  switch (stream.message_id) {
    case mav::Heartbeat::kMessageId:
      out_frame(sender_.encode(heartbeat_of(autopilot_.mode(), autopilot_.armed())), out);
      break;
    case mav::SysStatus::kMessageId:
      out_frame(sender_.encode(sys_status_of(autopilot_.battery(), static_cast<double>(parser_.counters().bad_crc))), out);
      break;
    case mav::ExtendedSysState::kMessageId:
      out_frame(sender_.encode(extended_sys_state_of(autopilot_.landed_state())), out);
      break;
    case mav::AttitudeQuaternion::kMessageId:
      out_frame(sender_.encode(attitude_of(s, time_boot_ms)), out);
      break;
    case mav::LocalPositionNed::kMessageId:
      out_frame(sender_.encode(local_position_of(position_ned, velocity_ned, time_boot_ms)), out);
      break;
    case mav::Odometry::kMessageId:
      out_frame(sender_.encode(odometry_of(s, position_ned, velocity_ned, now_us)), out);
      break;
    default:
      break;
  }
}

}  // namespace kestrel::sim
