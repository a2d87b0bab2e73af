// Offboard setpoint messages: SET_POSITION_TARGET_LOCAL_NED (what the bridge sends) and
// POSITION_TARGET_LOCAL_NED (what the autopilot reports it is tracking), common.xml.
// Layout conventions as in messages_system.hpp. type_mask bits (position_target_typemask in
// enums.hpp) say which of position / velocity / acceleration / yaw / yaw rate to ignore.
#pragma once

#include <cstdint>

namespace kestrel::mavlink {

struct SetPositionTargetLocalNed {  // SET_POSITION_TARGET_LOCAL_NED (84)
  static constexpr std::uint32_t kMessageId = 84;
  static constexpr std::uint8_t kCrcExtra = 143;
  static constexpr std::uint8_t kBaseLength = 53;
  static constexpr std::uint8_t kLength = 53;
  static constexpr const char* kName = "SET_POSITION_TARGET_LOCAL_NED";
  std::uint32_t time_boot_ms = 0;   // ms, sender's clock
  float x = 0, y = 0, z = 0;        // m, in coordinate_frame
  float vx = 0, vy = 0, vz = 0;     // m/s
  float afx = 0, afy = 0, afz = 0;  // m/s^2 (force if FORCE_SET)
  float yaw = 0;                    // rad
  float yaw_rate = 0;               // rad/s
  std::uint16_t type_mask = 0;      // position_target_typemask bits: fields to ignore
  std::uint8_t target_system = 0;
  std::uint8_t target_component = 0;
  std::uint8_t coordinate_frame = 1;  // mav_frame, LOCAL_NED
  template <class Self, class V>
  static void visit(Self& m, V&& v) {
    v("time_boot_ms", m.time_boot_ms), v("x", m.x), v("y", m.y), v("z", m.z);
    v("vx", m.vx), v("vy", m.vy), v("vz", m.vz), v("afx", m.afx), v("afy", m.afy), v("afz", m.afz);
    v("yaw", m.yaw), v("yaw_rate", m.yaw_rate), v("type_mask", m.type_mask);
    v("target_system", m.target_system), v("target_component", m.target_component);
    v("coordinate_frame", m.coordinate_frame);
  }
  void encode(std::uint8_t* payload) const;
  static SetPositionTargetLocalNed decode(const std::uint8_t* payload);
};

struct PositionTargetLocalNed {  // POSITION_TARGET_LOCAL_NED (85)
  static constexpr std::uint32_t kMessageId = 85;
  static constexpr std::uint8_t kCrcExtra = 140;
  static constexpr std::uint8_t kBaseLength = 51;
  static constexpr std::uint8_t kLength = 51;
  static constexpr const char* kName = "POSITION_TARGET_LOCAL_NED";
  std::uint32_t time_boot_ms = 0;   // ms, autopilot's clock
  float x = 0, y = 0, z = 0;        // m
  float vx = 0, vy = 0, vz = 0;     // m/s
  float afx = 0, afy = 0, afz = 0;  // m/s^2
  float yaw = 0;                    // rad
  float yaw_rate = 0;               // rad/s
  std::uint16_t type_mask = 0;
  std::uint8_t coordinate_frame = 1;  // mav_frame
  template <class Self, class V>
  static void visit(Self& m, V&& v) {
    v("time_boot_ms", m.time_boot_ms), v("x", m.x), v("y", m.y), v("z", m.z);
    v("vx", m.vx), v("vy", m.vy), v("vz", m.vz), v("afx", m.afx), v("afy", m.afy), v("afz", m.afz);
    v("yaw", m.yaw), v("yaw_rate", m.yaw_rate), v("type_mask", m.type_mask);
    v("coordinate_frame", m.coordinate_frame);
  }
  void encode(std::uint8_t* payload) const;
  static PositionTargetLocalNed decode(const std::uint8_t* payload);
};

}  // namespace kestrel::mavlink
