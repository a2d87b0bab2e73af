// Every MAVLink message Kestrel uses, and the table the Parser checks frames against: the link
// between the companion computer and the flight controller of the paper's quadrotor platform
// (§V-A, implementation details; DESIGN.md §1: fc_bridge, and the simulator's endpoint).
//
//   Sender sender(kSystemId, kComponentId);
//   link.send(sender.encode(heartbeat));               // frame.hpp
//   while (parser.next(frame))                          // parser.hpp
//     if (auto hb = decode<Heartbeat>(frame)) ...
//
// A message not listed here is "unknown": without its CRC_EXTRA its frames cannot be checked,
// so the Parser counts and skips them (adding a message = a struct here + a row in the table).
#pragma once

#include <cstdint>
#include <optional>

#include "kestrel/mavlink/frame.hpp"
#include "kestrel/mavlink/messages_command.hpp"
#include "kestrel/mavlink/messages_setpoint.hpp"
#include "kestrel/mavlink/messages_state.hpp"
#include "kestrel/mavlink/messages_system.hpp"

namespace kestrel::mavlink {

struct MessageInfo {
  std::uint32_t id = 0;
  const char* name = "";
  std::uint8_t crc_extra = 0;
  std::uint8_t base_length = 0;  // payload without extensions
  std::uint8_t length = 0;       // payload with extensions
};

// The known messages, by id; nullptr for any other id.
const MessageInfo* find_message_info(std::uint32_t message_id);
// All known messages, ascending id.
const MessageInfo* known_messages_begin();
const MessageInfo* known_messages_end();

// The message in a frame, or nullopt when the frame carries another message. Extension fields
// a sender left out (a shorter or v1 payload) read as zero; bytes beyond kLength, from a newer
// definition with more extensions, are ignored.
template <class M>
std::optional<M> decode(const Frame& frame) {
  if (frame.message_id != M::kMessageId) return std::nullopt;
  return M::decode(frame.payload.data());
}

}  // namespace kestrel::mavlink
