// Vehicle state messages: ATTITUDE_QUATERNION, LOCAL_POSITION_NED, ODOMETRY (common.xml).
// Layout conventions as in messages_system.hpp. MAVLink frames are NED/FRD; the conversion to
// Kestrel's ENU/FLU happens in fc_bridge and the simulator's endpoint, not here.
#pragma once

#include <array>
#include <cstdint>

namespace kestrel::mavlink {

struct AttitudeQuaternion {  // ATTITUDE_QUATERNION (31): body FRD -> local NED, and body rates
  static constexpr std::uint32_t kMessageId = 31;
  static constexpr std::uint8_t kCrcExtra = 246;
  static constexpr std::uint8_t kBaseLength = 32;
  static constexpr std::uint8_t kLength = 48;
  static constexpr const char* kName = "ATTITUDE_QUATERNION";
  std::uint32_t time_boot_ms = 0;  // ms since the autopilot booted
  float q1 = 1, q2 = 0, q3 = 0, q4 = 0;  // w, x, y, z
  float rollspeed = 0, pitchspeed = 0, yawspeed = 0;  // rad/s, body FRD
  // extensions
  std::array<float, 4> repr_offset_q{};  // w, x, y, z; all zero: none
  template <class Self, class V>
  static void visit(Self& m, V&& v) {
    v("time_boot_ms", m.time_boot_ms), v("q1", m.q1), v("q2", m.q2), v("q3", m.q3), v("q4", m.q4);
    v("rollspeed", m.rollspeed), v("pitchspeed", m.pitchspeed), v("yawspeed", m.yawspeed);
    v("repr_offset_q", m.repr_offset_q);
  }
  void encode(std::uint8_t* payload) const;
  static AttitudeQuaternion decode(const std::uint8_t* payload);
};

struct LocalPositionNed {  // LOCAL_POSITION_NED (32): position and velocity in the local NED frame
  static constexpr std::uint32_t kMessageId = 32;
  static constexpr std::uint8_t kCrcExtra = 185;
  static constexpr std::uint8_t kBaseLength = 28;
  static constexpr std::uint8_t kLength = 28;
  static constexpr const char* kName = "LOCAL_POSITION_NED";
  std::uint32_t time_boot_ms = 0;  // ms
  float x = 0, y = 0, z = 0;       // m, NED
  float vx = 0, vy = 0, vz = 0;    // m/s, NED
  template <class Self, class V>
  static void visit(Self& m, V&& v) {
    v("time_boot_ms", m.time_boot_ms), v("x", m.x), v("y", m.y), v("z", m.z);
    v("vx", m.vx), v("vy", m.vy), v("vz", m.vz);
  }
  void encode(std::uint8_t* payload) const;
  static LocalPositionNed decode(const std::uint8_t* payload);
};

struct Odometry {  // ODOMETRY (331): pose, twist and covariances in one message
  static constexpr std::uint32_t kMessageId = 331;
  static constexpr std::uint8_t kCrcExtra = 91;
  static constexpr std::uint8_t kBaseLength = 230;
  static constexpr std::uint8_t kLength = 233;
  static constexpr const char* kName = "ODOMETRY";
  std::uint64_t time_usec = 0;  // us
  float x = 0, y = 0, z = 0;    // m, in frame_id
  std::array<float, 4> q{1, 0, 0, 0};  // w, x, y, z: child frame -> frame_id
  float vx = 0, vy = 0, vz = 0;        // m/s, in child_frame_id
  float rollspeed = 0, pitchspeed = 0, yawspeed = 0;  // rad/s
  std::array<float, 21> pose_covariance{};      // upper triangle of 6x6 (x y z roll pitch yaw); NaN first: unknown
  std::array<float, 21> velocity_covariance{};  // likewise for (vx vy vz rollspeed pitchspeed yawspeed)
  std::uint8_t frame_id = 0;        // mav_frame (LOCAL_NED, LOCAL_FRD, ...)
  std::uint8_t child_frame_id = 0;  // mav_frame (BODY_FRD, ...)
  // extensions
  std::uint8_t reset_counter = 0;   // changes on each estimator reset
  std::uint8_t estimator_type = 0;  // mav_estimator_type
  std::int8_t quality = 0;          // %; -1: failed, 0: unknown
  template <class Self, class V>
  static void visit(Self& m, V&& v) {
    v("time_usec", m.time_usec), v("x", m.x), v("y", m.y), v("z", m.z), v("q", m.q);
    v("vx", m.vx), v("vy", m.vy), v("vz", m.vz);
    v("rollspeed", m.rollspeed), v("pitchspeed", m.pitchspeed), v("yawspeed", m.yawspeed);
    v("pose_covariance", m.pose_covariance), v("velocity_covariance", m.velocity_covariance);
    v("frame_id", m.frame_id), v("child_frame_id", m.child_frame_id);
    v("reset_counter", m.reset_counter), v("estimator_type", m.estimator_type), v("quality", m.quality);
  }
  void encode(std::uint8_t* payload) const;
  static Odometry decode(const std::uint8_t* payload);
};

}  // namespace kestrel::mavlink
