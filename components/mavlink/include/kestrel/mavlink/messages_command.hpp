// Command messages: COMMAND_LONG, COMMAND_ACK, TIMESYNC (common.xml). Layout conventions as in
// messages_system.hpp; command ids and results are in enums.hpp (mav_cmd, mav_result).
#pragma once

#include <cstdint>

namespace kestrel::mavlink {

struct CommandLong {  // COMMAND_LONG (76): a MAV_CMD with seven float parameters
  static constexpr std::uint32_t kMessageId = 76;
  static constexpr std::uint8_t kCrcExtra = 152;
  static constexpr std::uint8_t kBaseLength = 33;
  static constexpr std::uint8_t kLength = 33;
  static constexpr const char* kName = "COMMAND_LONG";
  float param1 = 0, param2 = 0, param3 = 0, param4 = 0, param5 = 0, param6 = 0, param7 = 0;  // per command
  std::uint16_t command = 0;  // mav_cmd
  std::uint8_t target_system = 0;
  std::uint8_t target_component = 0;
  std::uint8_t confirmation = 0;  // 0 first transmission, then 1, 2, ... for retries
  template <class Self, class V>
  static void visit(Self& m, V&& v) {
    v("param1", m.param1), v("param2", m.param2), v("param3", m.param3), v("param4", m.param4);
    v("param5", m.param5), v("param6", m.param6), v("param7", m.param7), v("command", m.command);
    v("target_system", m.target_system), v("target_component", m.target_component);
    v("confirmation", m.confirmation);
  }
  void encode(std::uint8_t* payload) const;
  static CommandLong decode(const std::uint8_t* payload);
};

struct CommandAck {  // COMMAND_ACK (77): the result of a command
  static constexpr std::uint32_t kMessageId = 77;
  static constexpr std::uint8_t kCrcExtra = 143;
  static constexpr std::uint8_t kBaseLength = 3;
  static constexpr std::uint8_t kLength = 10;
  static constexpr const char* kName = "COMMAND_ACK";
  std::uint16_t command = 0;  // mav_cmd
  std::uint8_t result = 0;    // mav_result
  // extensions
  std::uint8_t progress = 0;        // % while result is IN_PROGRESS; 255: unknown
  std::int32_t result_param2 = 0;   // command-specific detail of a failure
  std::uint8_t target_system = 0;   // the system that sent the command
  std::uint8_t target_component = 0;
  template <class Self, class V>
  static void visit(Self& m, V&& v) {
    v("command", m.command), v("result", m.result), v("progress", m.progress), v("result_param2", m.result_param2);
    v("target_system", m.target_system), v("target_component", m.target_component);
  }
  void encode(std::uint8_t* payload) const;
  static CommandAck decode(const std::uint8_t* payload);
};

struct Timesync {  // TIMESYNC (111): round-trip clock offset estimation
  static constexpr std::uint32_t kMessageId = 111;
  static constexpr std::uint8_t kCrcExtra = 34;
  static constexpr std::uint8_t kBaseLength = 16;
  static constexpr std::uint8_t kLength = 18;
  static constexpr const char* kName = "TIMESYNC";
  std::int64_t tc1 = 0;  // ns; 0 in a request, the responder's clock in a reply
  std::int64_t ts1 = 0;  // ns; the requester's clock, echoed back
  // extensions
  std::uint8_t target_system = 0;  // 0 in a request (broadcast)
  std::uint8_t target_component = 0;
  template <class Self, class V>
  static void visit(Self& m, V&& v) {
    v("tc1", m.tc1), v("ts1", m.ts1), v("target_system", m.target_system), v("target_component", m.target_component);
  }
  void encode(std::uint8_t* payload) const;
  static Timesync decode(const std::uint8_t* payload);
};

}  // namespace kestrel::mavlink
