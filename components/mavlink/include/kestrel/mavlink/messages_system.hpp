// System messages: HEARTBEAT, SYS_STATUS, SET_MODE, EXTENDED_SYS_STATE, STATUSTEXT (common.xml).
//
// Every message is a plain struct with its fields in MAVLink wire order (base fields sorted by
// type size, largest first, stable; extension fields after, in definition order), the wire
// constants, and visit(), which hands each field with its MAVLink name to a visitor in that
// order: encode/decode and the tests are written once against it. kBaseLength is the payload
// without extension fields (a MAVLink 1 payload), kLength the payload with them. Units are the
// MAVLink ones (noted per field); enum values are in enums.hpp.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <string_view>

namespace kestrel::mavlink {

struct Heartbeat {  // HEARTBEAT (0): presence, vehicle type, armed state, flight mode
  static constexpr std::uint32_t kMessageId = 0;
  static constexpr std::uint8_t kCrcExtra = 50;
  static constexpr std::uint8_t kBaseLength = 9;
  static constexpr std::uint8_t kLength = 9;
  static constexpr const char* kName = "HEARTBEAT";
  std::uint32_t custom_mode = 0;    // autopilot-specific mode (autopilot_modes.hpp)
  std::uint8_t type = 0;            // mav_type
  std::uint8_t autopilot = 0;       // mav_autopilot
  std::uint8_t base_mode = 0;       // mav_mode_flag bits
  std::uint8_t system_status = 0;   // mav_state
  std::uint8_t mavlink_version = 3;  // the protocol's own version field, 3 for MAVLink 1 and 2
  template <class Self, class V>
  static void visit(Self& m, V&& v) {
    v("custom_mode", m.custom_mode), v("type", m.type), v("autopilot", m.autopilot), v("base_mode", m.base_mode);
    v("system_status", m.system_status), v("mavlink_version", m.mavlink_version);
  }
  void encode(std::uint8_t* payload) const;            // writes kLength bytes
  static Heartbeat decode(const std::uint8_t* payload);  // reads kLength bytes
};

struct SysStatus {  // SYS_STATUS (1): sensors, battery, load, link errors
  static constexpr std::uint32_t kMessageId = 1;
  static constexpr std::uint8_t kCrcExtra = 124;
  static constexpr std::uint8_t kBaseLength = 31;
  static constexpr std::uint8_t kLength = 43;
  static constexpr const char* kName = "SYS_STATUS";
  std::uint32_t onboard_control_sensors_present = 0;  // MAV_SYS_STATUS_SENSOR bits
  std::uint32_t onboard_control_sensors_enabled = 0;
  std::uint32_t onboard_control_sensors_health = 0;
  std::uint16_t load = 0;             // d% (0.1 %) of the main loop time
  std::uint16_t voltage_battery = 0;  // mV; UINT16_MAX: unknown
  std::int16_t current_battery = 0;   // cA; -1: unknown
  std::uint16_t drop_rate_comm = 0;   // c% (0.01 %)
  std::uint16_t errors_comm = 0;
  std::uint16_t errors_count1 = 0, errors_count2 = 0, errors_count3 = 0, errors_count4 = 0;
  std::int8_t battery_remaining = 0;  // %; -1: unknown
  // extensions
  std::uint32_t onboard_control_sensors_present_extended = 0;
  std::uint32_t onboard_control_sensors_enabled_extended = 0;
  std::uint32_t onboard_control_sensors_health_extended = 0;
  template <class Self, class V>
  static void visit(Self& m, V&& v) {
    v("onboard_control_sensors_present", m.onboard_control_sensors_present);
    v("onboard_control_sensors_enabled", m.onboard_control_sensors_enabled);
    v("onboard_control_sensors_health", m.onboard_control_sensors_health);
    v("load", m.load), v("voltage_battery", m.voltage_battery), v("current_battery", m.current_battery);
    v("drop_rate_comm", m.drop_rate_comm), v("errors_comm", m.errors_comm), v("errors_count1", m.errors_count1);
    v("errors_count2", m.errors_count2), v("errors_count3", m.errors_count3), v("errors_count4", m.errors_count4);
    v("battery_remaining", m.battery_remaining);
    v("onboard_control_sensors_present_extended", m.onboard_control_sensors_present_extended);
    v("onboard_control_sensors_enabled_extended", m.onboard_control_sensors_enabled_extended);
    v("onboard_control_sensors_health_extended", m.onboard_control_sensors_health_extended);
  }
  void encode(std::uint8_t* payload) const;
  static SysStatus decode(const std::uint8_t* payload);
};

struct SetMode {  // SET_MODE (11): deprecated for MAV_CMD_DO_SET_MODE, still honoured by PX4/ArduPilot
  static constexpr std::uint32_t kMessageId = 11;
  static constexpr std::uint8_t kCrcExtra = 89;
  static constexpr std::uint8_t kBaseLength = 6;
  static constexpr std::uint8_t kLength = 6;
  static constexpr const char* kName = "SET_MODE";
  std::uint32_t custom_mode = 0;
  std::uint8_t target_system = 0;
  std::uint8_t base_mode = 0;  // mav_mode_flag bits
  template <class Self, class V>
  static void visit(Self& m, V&& v) {
    v("custom_mode", m.custom_mode), v("target_system", m.target_system), v("base_mode", m.base_mode);
  }
  void encode(std::uint8_t* payload) const;
  static SetMode decode(const std::uint8_t* payload);
};

struct ExtendedSysState {  // EXTENDED_SYS_STATE (245): landed state
  static constexpr std::uint32_t kMessageId = 245;
  static constexpr std::uint8_t kCrcExtra = 130;
  static constexpr std::uint8_t kBaseLength = 2;
  static constexpr std::uint8_t kLength = 2;
  static constexpr const char* kName = "EXTENDED_SYS_STATE";
  std::uint8_t vtol_state = 0;    // mav_vtol_state
  std::uint8_t landed_state = 0;  // mav_landed_state
  template <class Self, class V>
  static void visit(Self& m, V&& v) {
    v("vtol_state", m.vtol_state), v("landed_state", m.landed_state);
  }
  void encode(std::uint8_t* payload) const;
  static ExtendedSysState decode(const std::uint8_t* payload);
};

struct Statustext {  // STATUSTEXT (253): a human-readable message (up to 50 bytes per chunk)
  static constexpr std::uint32_t kMessageId = 253;
  static constexpr std::uint8_t kCrcExtra = 83;
  static constexpr std::uint8_t kBaseLength = 51;
  static constexpr std::uint8_t kLength = 54;
  static constexpr const char* kName = "STATUSTEXT";
  std::uint8_t severity = 0;      // mav_severity
  std::array<char, 50> text{};    // NUL-terminated unless all 50 bytes are used
  // extensions
  std::uint16_t id = 0;           // non-zero: chunks of one long text share it
  std::uint8_t chunk_seq = 0;
  // text as a string / from a string (cut at 50 bytes: longer texts are sent in chunks).
  std::string text_string() const;
  void set_text(std::string_view s);
  template <class Self, class V>
  static void visit(Self& m, V&& v) {
    v("severity", m.severity), v("text", m.text), v("id", m.id), v("chunk_seq", m.chunk_seq);
  }
  void encode(std::uint8_t* payload) const;
  static Statustext decode(const std::uint8_t* payload);
};

}  // namespace kestrel::mavlink
