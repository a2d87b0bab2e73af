#include "kestrel/fc/autopilot.hpp"

#include <cmath>
#include <cstdio>
#include <limits>

#include "kestrel/mavlink/autopilot_modes.hpp"
#include "kestrel/mavlink/enums.hpp"

namespace kestrel::fc {
namespace {

namespace ml = kestrel::mavlink;

ml::CommandLong command(std::uint16_t id, const CommandTarget& target) {
  ml::CommandLong c;
  c.command = id;
  c.target_system = target.system_id;
  c.target_component = target.component_id;
  return c;
}

}  // namespace

const char* to_string(Autopilot a) { return a == Autopilot::Px4 ? "px4" : "ardupilot"; }

std::uint8_t mav_autopilot_of(Autopilot a) {
  return a == Autopilot::Px4 ? ml::mav_autopilot::kPx4 : ml::mav_autopilot::kArdupilotmega;
}

ml::CommandLong arm_command(bool arm, const CommandTarget& target) {
  ml::CommandLong c = command(ml::mav_cmd::kComponentArmDisarm, target);
  c.param1 = arm ? 1.0F : 0.0F;
  return c;
}

ml::CommandLong control_mode_command(Autopilot a, const CommandTarget& target) {
  ml::CommandLong c = command(ml::mav_cmd::kDoSetMode, target);
  c.param1 = ml::mav_mode_flag::kCustomModeEnabled;
  if (a == Autopilot::Px4) {
    c.param2 = ml::px4_main_mode::kOffboard;
    c.param3 = 0.0F;
  } else {
    c.param2 = static_cast<float>(ml::copter_mode::kGuided);
  }
  return c;
}

ml::CommandLong land_command(Autopilot a, const CommandTarget& target) {
  if (a == Autopilot::Px4) {
    ml::CommandLong c = command(ml::mav_cmd::kNavLand, target);
    const float nan = std::numeric_limits<float>::quiet_NaN();
    c.param4 = nan;  // yaw: keep
    c.param5 = nan;  // latitude / longitude: here
    c.param6 = nan;
    c.param7 = nan;
    return c;
  }
  ml::CommandLong c = command(ml::mav_cmd::kDoSetMode, target);
  c.param1 = ml::mav_mode_flag::kCustomModeEnabled;
  c.param2 = static_cast<float>(ml::copter_mode::kLand);
  return c;
}

ml::CommandLong ardupilot_takeoff_command(double height_m, const CommandTarget& target) {
  ml::CommandLong c = command(ml::mav_cmd::kNavTakeoff, target);
  c.param7 = static_cast<float>(height_m);
  return c;
}

ml::CommandLong message_interval_command(std::uint32_t message_id, double rate_hz, const CommandTarget& target) {
  ml::CommandLong c = command(ml::mav_cmd::kSetMessageInterval, target);
  c.param1 = static_cast<float>(message_id);
  c.param2 = static_cast<float>(std::round(1e6 / rate_hz));  // interval, microseconds
  return c;
}

std::string mode_name(Autopilot a, std::uint32_t custom_mode) {
  if (a == Autopilot::Px4) {
    const std::uint8_t main = ml::px4_main_mode_of(custom_mode), sub = ml::px4_sub_mode_of(custom_mode);
    switch (main) {
      case ml::px4_main_mode::kManual: return "MANUAL";
      case ml::px4_main_mode::kAltctl: return "ALTCTL";
      case ml::px4_main_mode::kPosctl: return "POSCTL";
      case ml::px4_main_mode::kAcro: return "ACRO";
      case ml::px4_main_mode::kOffboard: return "OFFBOARD";
      case ml::px4_main_mode::kStabilized: return "STABILIZED";
      case ml::px4_main_mode::kAuto:
        switch (sub) {
          case ml::px4_auto_sub_mode::kReady: return "AUTO.READY";
          case ml::px4_auto_sub_mode::kTakeoff: return "AUTO.TAKEOFF";
          case ml::px4_auto_sub_mode::kLoiter: return "AUTO.LOITER";
          case ml::px4_auto_sub_mode::kMission: return "AUTO.MISSION";
          case ml::px4_auto_sub_mode::kRtl: return "AUTO.RTL";
          case ml::px4_auto_sub_mode::kLand: return "AUTO.LAND";
          default: return "AUTO." + std::to_string(sub);
        }
      default: break;
    }
  } else {
    switch (custom_mode) {
      case ml::copter_mode::kStabilize: return "STABILIZE";
      case ml::copter_mode::kAltHold: return "ALT_HOLD";
      case ml::copter_mode::kAuto: return "AUTO";
      case ml::copter_mode::kGuided: return "GUIDED";
      case ml::copter_mode::kLoiter: return "LOITER";
      case ml::copter_mode::kRtl: return "RTL";
      case ml::copter_mode::kLand: return "LAND";
      case ml::copter_mode::kPoshold: return "POSHOLD";
      case ml::copter_mode::kBrake: return "BRAKE";
      default: break;
    }
  }
  char buf[32];
  std::snprintf(buf, sizeof buf, "custom 0x%08x", custom_mode);
  return buf;
}

bool is_control_mode(Autopilot a, std::uint32_t custom_mode) {
  return a == Autopilot::Px4 ? ml::px4_main_mode_of(custom_mode) == ml::px4_main_mode::kOffboard
                             : custom_mode == ml::copter_mode::kGuided;
}

bool is_landing_mode(Autopilot a, std::uint32_t custom_mode) {
  return a == Autopilot::Px4 ? (ml::px4_main_mode_of(custom_mode) == ml::px4_main_mode::kAuto &&
                                ml::px4_sub_mode_of(custom_mode) == ml::px4_auto_sub_mode::kLand)
                             : custom_mode == ml::copter_mode::kLand;
}

std::uint32_t control_custom_mode(Autopilot a) {
  return a == Autopilot::Px4 ? ml::px4_custom_mode(ml::px4_main_mode::kOffboard) : ml::copter_mode::kGuided;
}

std::uint32_t landing_custom_mode(Autopilot a) {
  return a == Autopilot::Px4 ? ml::px4_custom_mode(ml::px4_main_mode::kAuto, ml::px4_auto_sub_mode::kLand)
                             : ml::copter_mode::kLand;
}

bool is_fc_hold_mode(Autopilot a, std::uint32_t custom_mode) {
  return a == Autopilot::Px4 ? (ml::px4_main_mode_of(custom_mode) == ml::px4_main_mode::kAuto &&
                                ml::px4_sub_mode_of(custom_mode) == ml::px4_auto_sub_mode::kLoiter)
                             : (custom_mode == ml::copter_mode::kLoiter || custom_mode == ml::copter_mode::kBrake);
}

}  // namespace kestrel::fc
