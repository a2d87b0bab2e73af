// What differs between PX4 and ArduPilot (ArduCopter) for the bridge: the mode it flies setpoints
// in (PX4 OFFBOARD, ArduCopter GUIDED), the COMMAND_LONGs that switch modes, take off and land,
// and how HEARTBEAT.custom_mode reads as a mode name.
//
//   PX4:        mode switch = MAV_CMD_DO_SET_MODE(1 = custom, main, sub); OFFBOARD = main 6.
//               Take-off: stream setpoints, switch to OFFBOARD, then climb by setpoints.
//               Land: MAV_CMD_NAV_LAND (params NaN: here, current heading) -> AUTO.LAND.
//   ArduCopter: mode switch = MAV_CMD_DO_SET_MODE(1, mode number); GUIDED = 4, LAND = 9.
//               Take-off: GUIDED, then MAV_CMD_NAV_TAKEOFF(param7 = height above home, m);
//               the FC climbs by itself, setpoints start once it is up.
//               Land: DO_SET_MODE LAND.
#pragma once

#include <cstdint>
#include <string>

#include "kestrel/mavlink/messages.hpp"

namespace kestrel::fc {

enum class Autopilot : std::uint8_t { Px4, ArduPilot };
const char* to_string(Autopilot a);

struct CommandTarget {
  std::uint8_t system_id = 1;
  std::uint8_t component_id = 1;
};

mavlink::CommandLong arm_command(bool arm, const CommandTarget& target);
// The mode the bridge flies setpoints in (PX4 OFFBOARD, ArduCopter GUIDED).
mavlink::CommandLong control_mode_command(Autopilot a, const CommandTarget& target);
mavlink::CommandLong land_command(Autopilot a, const CommandTarget& target);
// ArduCopter only: climb to height_m above home.
mavlink::CommandLong ardupilot_takeoff_command(double height_m, const CommandTarget& target);
// MAV_CMD_SET_MESSAGE_INTERVAL for one message id at rate_hz.
mavlink::CommandLong message_interval_command(std::uint32_t message_id, double rate_hz, const CommandTarget& target);

// HEARTBEAT.custom_mode of the control mode (PX4 OFFBOARD / ArduCopter GUIDED) and of the landing
// mode (PX4 AUTO.LAND / ArduCopter LAND), what the FC reports once it accepted the switch.
std::uint32_t control_custom_mode(Autopilot a);
std::uint32_t landing_custom_mode(Autopilot a);

// "OFFBOARD", "AUTO.LOITER", "GUIDED", "LAND", or "custom 0x..." when unknown.
std::string mode_name(Autopilot a, std::uint32_t custom_mode);
// True in the mode the bridge controls (PX4 OFFBOARD, ArduCopter GUIDED).
bool is_control_mode(Autopilot a, std::uint32_t custom_mode);
// True in the FC's own landing mode (PX4 AUTO.LAND, ArduCopter LAND).
bool is_landing_mode(Autopilot a, std::uint32_t custom_mode);
// True in the FC's own position hold, where it falls back when offboard setpoints stop (PX4
// AUTO.LOITER; ArduCopter LOITER or BRAKE): the modes the bridge may retake after a link loss.
bool is_fc_hold_mode(Autopilot a, std::uint32_t custom_mode);
// The MAV_AUTOPILOT value HEARTBEAT carries for it.
std::uint8_t mav_autopilot_of(Autopilot a);

}  // namespace kestrel::fc
