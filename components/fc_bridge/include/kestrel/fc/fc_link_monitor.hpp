// The flight controller as seen over MAVLink: is the link up, and what do its HEARTBEAT,
// SYS_STATUS and EXTENDED_SYS_STATE say (armed, mode, landed state, battery).
//
// Only frames from the configured FC system count. The link is up once a HEARTBEAT from its
// autopilot component has been seen and any frame from that system arrived within timeout_s
// (odometry at 30-100 Hz notices a dead link long before the 1 Hz heartbeat would); it is down
// when nothing came for timeout_s, or when no HEARTBEAT came for heartbeat_timeout_s. Each up ->
// down change counts as a drop. A heartbeat from another autopilot than configured is counted
// (autopilot_mismatch) and ignored.
// Not thread safe.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "kestrel/fc/autopilot.hpp"
#include "kestrel/mavlink/frame.hpp"

namespace kestrel::fc {

struct FcLinkConfig {
  Autopilot autopilot = Autopilot::Px4;
  std::uint8_t system_id = 1;      // the FC's MAVLink system id
  std::uint8_t component_id = 1;   // its autopilot component
  double timeout_s = 0.5;          // no frame for this long: link down
  double heartbeat_timeout_s = 3.0;  // no heartbeat for this long: link down
  void validate() const;
};

struct FcState {
  bool armed = false;
  std::uint32_t custom_mode = 0;
  std::uint8_t base_mode = 0;
  std::uint8_t system_status = 0;
  std::string mode = "unknown";
  bool in_control_mode = false;   // PX4 OFFBOARD / ArduCopter GUIDED
  bool in_landing_mode = false;   // PX4 AUTO.LAND / ArduCopter LAND
  std::optional<std::uint8_t> landed_state;  // mav_landed_state, once EXTENDED_SYS_STATE came
  float battery_voltage_v = -1.0F;    // < 0: unknown
  float battery_remaining = -1.0F;    // fraction 0..1; < 0: unknown
};

class FcLinkMonitor {
 public:
  explicit FcLinkMonitor(FcLinkConfig config);

  // Every frame received from the link, in order. Returns true when it changed FcState. The
  // link state itself changes only in update().
  bool on_frame(const mavlink::Frame& frame, double now_s);
  // Re-evaluates the link state; returns true when the link went up or down.
  bool update(double now_s);

  // The FC acknowledged a command that changes its state (arm/disarm, a mode): take it as its
  // state now instead of waiting up to a second for the next HEARTBEAT, which still overrides.
  void assume_armed(bool armed);
  void assume_mode(std::uint32_t custom_mode);

  bool link_up() const { return up_; }
  std::uint32_t drops() const { return drops_; }
  // Seconds since the last frame from the FC; +inf before the first.
  double link_age_s(double now_s) const;
  const FcState& state() const { return state_; }
  std::uint64_t autopilot_mismatch() const { return autopilot_mismatch_; }
  std::uint64_t heartbeats() const { return heartbeats_; }  // from the FC's autopilot, since start
  const FcLinkConfig& config() const { return config_; }

 private:
  FcLinkConfig config_;
  FcState state_;
  bool up_ = false;
  bool heartbeat_seen_ = false;
  bool frame_seen_ = false;
  double last_frame_s_ = 0.0;
  double last_heartbeat_s_ = 0.0;
  std::uint32_t drops_ = 0;
  std::uint64_t autopilot_mismatch_ = 0;
  std::uint64_t heartbeats_ = 0;
};

}  // namespace kestrel::fc
