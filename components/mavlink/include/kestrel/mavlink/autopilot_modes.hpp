// Flight modes as autopilots put them in HEARTBEAT.custom_mode (and expect them in SET_MODE /
// MAV_CMD_DO_SET_MODE param2), with MAV_MODE_FLAG_CUSTOM_MODE_ENABLED set in base_mode.
//
// PX4 (src/modules/commander/px4_custom_mode.h): custom_mode is a union of
// { uint16 reserved; uint8 main_mode; uint8 sub_mode }, so main mode is bits 16-23 and sub mode
// bits 24-31; OFFBOARD is 6 << 16 = 393216, AUTO.LOITER ("Hold") is 4 << 16 | 3 << 24.
// MAV_CMD_DO_SET_MODE takes main and sub mode separately (param2, param3).
// ArduCopter: custom_mode is the mode number itself (ardupilotmega.xml COPTER_MODE).
#pragma once

#include <cstdint>

namespace kestrel::mavlink {

namespace px4_main_mode {  // PX4, not a MAVLink enum
constexpr std::uint8_t kManual = 1;
constexpr std::uint8_t kAltctl = 2;
constexpr std::uint8_t kPosctl = 3;
constexpr std::uint8_t kAuto = 4;
constexpr std::uint8_t kAcro = 5;
constexpr std::uint8_t kOffboard = 6;
constexpr std::uint8_t kStabilized = 7;
}  // namespace px4_main_mode

namespace px4_auto_sub_mode {  // PX4, not a MAVLink enum; sub modes of px4_main_mode::kAuto
constexpr std::uint8_t kReady = 1;
constexpr std::uint8_t kTakeoff = 2;
constexpr std::uint8_t kLoiter = 3;
constexpr std::uint8_t kMission = 4;
constexpr std::uint8_t kRtl = 5;
constexpr std::uint8_t kLand = 6;
}  // namespace px4_auto_sub_mode

constexpr std::uint32_t px4_custom_mode(std::uint8_t main_mode, std::uint8_t sub_mode = 0) {
  return static_cast<std::uint32_t>(main_mode) << 16 | static_cast<std::uint32_t>(sub_mode) << 24;
}
constexpr std::uint8_t px4_main_mode_of(std::uint32_t custom_mode) {
  return static_cast<std::uint8_t>((custom_mode >> 16) & 0xFF);
}
constexpr std::uint8_t px4_sub_mode_of(std::uint32_t custom_mode) {
  return static_cast<std::uint8_t>((custom_mode >> 24) & 0xFF);
}

namespace copter_mode {  // MAVLink enum COPTER_MODE (ardupilotmega.xml)
constexpr std::uint32_t kStabilize = 0;
constexpr std::uint32_t kAltHold = 2;
constexpr std::uint32_t kAuto = 3;
constexpr std::uint32_t kGuided = 4;
constexpr std::uint32_t kLoiter = 5;
constexpr std::uint32_t kRtl = 6;
constexpr std::uint32_t kLand = 9;
constexpr std::uint32_t kPoshold = 16;
constexpr std::uint32_t kBrake = 17;
}  // namespace copter_mode

}  // namespace kestrel::mavlink
