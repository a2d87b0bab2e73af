#include "kestrel/fc/fc_link_monitor.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

#include "kestrel/mavlink/enums.hpp"
#include "kestrel/mavlink/messages.hpp"

namespace kestrel::fc {

namespace ml = kestrel::mavlink;

void FcLinkConfig::validate() const {
  if (!(timeout_s > 0.0 && timeout_s <= 60.0)) throw std::invalid_argument("fc link: timeout_s must be in (0, 60]");
  if (!(heartbeat_timeout_s >= timeout_s && heartbeat_timeout_s <= 60.0))
    throw std::invalid_argument("fc link: heartbeat_timeout_s must be in [timeout_s, 60]");
  if (system_id == 0) throw std::invalid_argument("fc link: system_id must be 1..255");
}

FcLinkMonitor::FcLinkMonitor(FcLinkConfig config) : config_(config) { config_.validate(); }

bool FcLinkMonitor::on_frame(const ml::Frame& frame, double now_s) {
  if (frame.system_id != config_.system_id) return false;
  last_frame_s_ = now_s;
  frame_seen_ = true;
  bool changed = false;
  if (auto hb = ml::decode<ml::Heartbeat>(frame)) {
    if (frame.component_id != config_.component_id) return false;
    if (hb->autopilot != mav_autopilot_of(config_.autopilot)) {
      ++autopilot_mismatch_;
      return false;
    }
    heartbeat_seen_ = true;
    ++heartbeats_;
    last_heartbeat_s_ = now_s;
    const bool armed = (hb->base_mode & ml::mav_mode_flag::kSafetyArmed) != 0;
    changed = armed != state_.armed || hb->custom_mode != state_.custom_mode || !up_;
    state_.armed = armed;
    state_.custom_mode = hb->custom_mode;
    state_.base_mode = hb->base_mode;
    state_.system_status = hb->system_status;
    state_.mode = mode_name(config_.autopilot, hb->custom_mode);
    state_.in_control_mode = is_control_mode(config_.autopilot, hb->custom_mode);
    state_.in_landing_mode = is_landing_mode(config_.autopilot, hb->custom_mode);
  } else if (auto ext = ml::decode<ml::ExtendedSysState>(frame)) {
    changed = !state_.landed_state || *state_.landed_state != ext->landed_state;
    state_.landed_state = ext->landed_state;
  } else if (auto sys = ml::decode<ml::SysStatus>(frame)) {
    state_.battery_voltage_v = sys->voltage_battery == 0xFFFF ? -1.0F : 1e-3F * sys->voltage_battery;
    state_.battery_remaining = sys->battery_remaining < 0 ? -1.0F : 0.01F * sys->battery_remaining;
  }
  return changed;
}

void FcLinkMonitor::assume_armed(bool armed) { state_.armed = armed; }

void FcLinkMonitor::assume_mode(std::uint32_t custom_mode) {
  state_.custom_mode = custom_mode;
  state_.mode = mode_name(config_.autopilot, custom_mode);
  state_.in_control_mode = is_control_mode(config_.autopilot, custom_mode);
  state_.in_landing_mode = is_landing_mode(config_.autopilot, custom_mode);
}

bool FcLinkMonitor::update(double now_s) {
  const bool up = heartbeat_seen_ && now_s - last_frame_s_ <= config_.timeout_s &&
                  now_s - last_heartbeat_s_ <= config_.heartbeat_timeout_s;
  if (up == up_) return false;
  if (up_ && !up) ++drops_;
  up_ = up;
  return true;
}

double FcLinkMonitor::link_age_s(double now_s) const {
  return frame_seen_ ? now_s - last_frame_s_ : std::numeric_limits<double>::infinity();
}

}  // namespace kestrel::fc
