// What the bridge reports on vehicle/status (kestrel_msgs/VehicleStatus), plus its own phase.
#pragma once

#include <cstdint>
#include <string>

#include "kestrel/fc/autopilot.hpp"
#include "kestrel/fc/failsafe.hpp"
#include "kestrel/fc/setpoint_generator.hpp"

namespace kestrel::fc {

// Ground: on the ground (disarmed or armed); TakingOff: from the take-off request until the target
// height; Airborne: in the air (holding, following, or flown by the FC in another mode);
// Landing: the FC lands by itself.
enum class FlightPhase : std::uint8_t { Ground, TakingOff, Airborne, Landing };
const char* to_string(FlightPhase p);

struct BridgeStatus {
  bool link_up = false;
  double link_age_s = 0.0;  // since the last frame from the FC; +inf before the first
  std::uint32_t link_drops = 0;
  Autopilot autopilot = Autopilot::Px4;
  bool autopilot_seen = false;  // a heartbeat of the configured autopilot has arrived
  bool armed = false;
  std::string mode;       // the FC's mode ("OFFBOARD", "GUIDED", ...)
  bool offboard = false;  // the FC is in the mode the bridge controls
  bool following = false; // START_FOLLOWING in force
  float battery_voltage_v = -1.0F;
  float battery_remaining = -1.0F;
  Failsafe failsafe = Failsafe::None;
  std::string failsafe_reason;
  FlightPhase phase = FlightPhase::Ground;
  RuleKind rule = RuleKind::None;
  std::uint32_t trajectory_id = 0;  // the trajectory flown (rule Trajectory)
  std::string last_event;           // the latest refusal or notable event, one line

  // The fields whose change is published at once.
  bool same_state(const BridgeStatus& o) const {
    return link_up == o.link_up && armed == o.armed && mode == o.mode && offboard == o.offboard &&
           following == o.following && failsafe == o.failsafe && failsafe_reason == o.failsafe_reason &&
           phase == o.phase && last_event == o.last_event;
  }
};

}  // namespace kestrel::fc
