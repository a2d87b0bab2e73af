// The MAVLink enum values Kestrel uses (minimal.xml, common.xml), as constants in a namespace per
// enum: mav_cmd::kNavTakeoff is MAV_CMD_NAV_TAKEOFF. Message fields stay plain integers, since
// an autopilot may send values newer than this list. Each block names its MAVLink enum; the
// interop test (tests/unit/mavlink/interop_test.js) checks every constant in such a block
// against the definitions in the npm package mavlink-mappings, so keep one constant per line.
#pragma once

#include <cstdint>

namespace kestrel::mavlink {

namespace mav_cmd {  // MAVLink enum MAV_CMD
constexpr std::uint16_t kNavWaypoint = 16;
constexpr std::uint16_t kNavLoiterUnlim = 17;
constexpr std::uint16_t kNavReturnToLaunch = 20;
constexpr std::uint16_t kNavLand = 21;
constexpr std::uint16_t kNavTakeoff = 22;
constexpr std::uint16_t kDoSetMode = 176;
constexpr std::uint16_t kDoChangeSpeed = 178;
constexpr std::uint16_t kDoFlighttermination = 185;
constexpr std::uint16_t kDoReposition = 192;
constexpr std::uint16_t kComponentArmDisarm = 400;
constexpr std::uint16_t kSetMessageInterval = 511;
constexpr std::uint16_t kRequestMessage = 512;
}  // namespace mav_cmd

// COMPONENT_ARM_DISARM param2 value that forces arming/disarming past pre-arm checks (PX4 and
// ArduPilot). Not a MAVLink enum.
constexpr float kArmDisarmForceMagic = 21196.0F;

namespace mav_result {  // MAVLink enum MAV_RESULT
constexpr std::uint8_t kAccepted = 0;
constexpr std::uint8_t kTemporarilyRejected = 1;
constexpr std::uint8_t kDenied = 2;
constexpr std::uint8_t kUnsupported = 3;
constexpr std::uint8_t kFailed = 4;
constexpr std::uint8_t kInProgress = 5;
constexpr std::uint8_t kCancelled = 6;
}  // namespace mav_result

namespace mav_mode_flag {  // MAVLink enum MAV_MODE_FLAG (bits of HEARTBEAT.base_mode)
constexpr std::uint8_t kCustomModeEnabled = 1;
constexpr std::uint8_t kTestEnabled = 2;
constexpr std::uint8_t kAutoEnabled = 4;
constexpr std::uint8_t kGuidedEnabled = 8;
constexpr std::uint8_t kStabilizeEnabled = 16;
constexpr std::uint8_t kHilEnabled = 32;
constexpr std::uint8_t kManualInputEnabled = 64;
constexpr std::uint8_t kSafetyArmed = 128;
}  // namespace mav_mode_flag

namespace mav_type {  // MAVLink enum MAV_TYPE
constexpr std::uint8_t kGeneric = 0;
constexpr std::uint8_t kQuadrotor = 2;
constexpr std::uint8_t kGcs = 6;
constexpr std::uint8_t kOnboardController = 18;
}  // namespace mav_type

namespace mav_autopilot {  // MAVLink enum MAV_AUTOPILOT
constexpr std::uint8_t kGeneric = 0;
constexpr std::uint8_t kArdupilotmega = 3;
constexpr std::uint8_t kInvalid = 8;  // not an autopilot (a GCS, a companion computer)
constexpr std::uint8_t kPx4 = 12;
}  // namespace mav_autopilot

namespace mav_state {  // MAVLink enum MAV_STATE
constexpr std::uint8_t kUninit = 0;
constexpr std::uint8_t kBoot = 1;
constexpr std::uint8_t kCalibrating = 2;
constexpr std::uint8_t kStandby = 3;
constexpr std::uint8_t kActive = 4;
constexpr std::uint8_t kCritical = 5;
constexpr std::uint8_t kEmergency = 6;
constexpr std::uint8_t kPoweroff = 7;
constexpr std::uint8_t kFlightTermination = 8;
}  // namespace mav_state

namespace mav_component {  // MAVLink enum MAV_COMPONENT
constexpr std::uint8_t kAll = 0;
constexpr std::uint8_t kAutopilot1 = 1;
constexpr std::uint8_t kOnboardComputer = 191;
}  // namespace mav_component

namespace mav_frame {  // MAVLink enum MAV_FRAME
constexpr std::uint8_t kLocalNed = 1;
constexpr std::uint8_t kLocalOffsetNed = 7;
constexpr std::uint8_t kBodyNed = 8;
constexpr std::uint8_t kBodyOffsetNed = 9;
constexpr std::uint8_t kBodyFrd = 12;
constexpr std::uint8_t kLocalFrd = 20;
constexpr std::uint8_t kLocalFlu = 21;
}  // namespace mav_frame

namespace position_target_typemask {  // MAVLink enum POSITION_TARGET_TYPEMASK (bits: ignore this field)
constexpr std::uint16_t kXIgnore = 1;
constexpr std::uint16_t kYIgnore = 2;
constexpr std::uint16_t kZIgnore = 4;
constexpr std::uint16_t kVxIgnore = 8;
constexpr std::uint16_t kVyIgnore = 16;
constexpr std::uint16_t kVzIgnore = 32;
constexpr std::uint16_t kAxIgnore = 64;
constexpr std::uint16_t kAyIgnore = 128;
constexpr std::uint16_t kAzIgnore = 256;
constexpr std::uint16_t kForceSet = 512;
constexpr std::uint16_t kYawIgnore = 1024;
constexpr std::uint16_t kYawRateIgnore = 2048;
}  // namespace position_target_typemask

namespace mav_landed_state {  // MAVLink enum MAV_LANDED_STATE
constexpr std::uint8_t kUndefined = 0;
constexpr std::uint8_t kOnGround = 1;
constexpr std::uint8_t kInAir = 2;
constexpr std::uint8_t kTakeoff = 3;
constexpr std::uint8_t kLanding = 4;
}  // namespace mav_landed_state

namespace mav_vtol_state {  // MAVLink enum MAV_VTOL_STATE
constexpr std::uint8_t kUndefined = 0;
constexpr std::uint8_t kMc = 3;
}  // namespace mav_vtol_state

namespace mav_severity {  // MAVLink enum MAV_SEVERITY
constexpr std::uint8_t kEmergency = 0;
constexpr std::uint8_t kAlert = 1;
constexpr std::uint8_t kCritical = 2;
constexpr std::uint8_t kError = 3;
constexpr std::uint8_t kWarning = 4;
constexpr std::uint8_t kNotice = 5;
constexpr std::uint8_t kInfo = 6;
constexpr std::uint8_t kDebug = 7;
}  // namespace mav_severity

namespace mav_estimator_type {  // MAVLink enum MAV_ESTIMATOR_TYPE
constexpr std::uint8_t kUnknown = 0;
constexpr std::uint8_t kVision = 2;
constexpr std::uint8_t kVio = 3;
constexpr std::uint8_t kMocap = 6;
constexpr std::uint8_t kAutopilot = 8;
}  // namespace mav_estimator_type

}  // namespace kestrel::mavlink
