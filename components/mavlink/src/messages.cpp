// encode()/decode() of every message through its visit(), and the known-message table.
#include "kestrel/mavlink/messages.hpp"

#include <algorithm>
#include <array>
#include <cstring>

#include "wire.hpp"

namespace kestrel::mavlink {
namespace {

template <class M>
void write_payload(const M& m, std::uint8_t* payload) {
  wire::Writer w{payload};
  M::visit(m, w);
}

template <class M>
M read_payload(const std::uint8_t* payload) {
  M m;
  wire::Reader r{payload};
  M::visit(m, r);
  return m;
}

template <class M>
constexpr MessageInfo info() {
  return MessageInfo{M::kMessageId, M::kName, M::kCrcExtra, M::kBaseLength, M::kLength};
}

// Ascending id, for binary search.
constexpr std::array<MessageInfo, 13> kKnown = {
    info<Heartbeat>(),          info<SysStatus>(),         info<SetMode>(),
    info<AttitudeQuaternion>(), info<LocalPositionNed>(),  info<CommandLong>(),
    info<CommandAck>(),         info<SetPositionTargetLocalNed>(), info<PositionTargetLocalNed>(),
    info<Timesync>(),           info<ExtendedSysState>(),  info<Statustext>(),
    info<Odometry>(),
};

constexpr bool ascending_ids() {
  for (std::size_t i = 1; i < kKnown.size(); ++i)
    if (kKnown[i - 1].id >= kKnown[i].id) return false;
  return true;
}
static_assert(ascending_ids(), "kKnown must be sorted by message id");

}  // namespace

#define KESTREL_MAVLINK_CODEC(M)                                              \
  void M::encode(std::uint8_t* payload) const { write_payload(*this, payload); } \
  M M::decode(const std::uint8_t* payload) { return read_payload<M>(payload); }

KESTREL_MAVLINK_CODEC(Heartbeat)
KESTREL_MAVLINK_CODEC(SysStatus)
KESTREL_MAVLINK_CODEC(SetMode)
KESTREL_MAVLINK_CODEC(ExtendedSysState)
KESTREL_MAVLINK_CODEC(Statustext)
KESTREL_MAVLINK_CODEC(CommandLong)
KESTREL_MAVLINK_CODEC(CommandAck)
KESTREL_MAVLINK_CODEC(Timesync)
KESTREL_MAVLINK_CODEC(AttitudeQuaternion)
KESTREL_MAVLINK_CODEC(LocalPositionNed)
KESTREL_MAVLINK_CODEC(Odometry)
KESTREL_MAVLINK_CODEC(SetPositionTargetLocalNed)
KESTREL_MAVLINK_CODEC(PositionTargetLocalNed)
#undef KESTREL_MAVLINK_CODEC

std::string Statustext::text_string() const {
  const auto end = std::find(text.begin(), text.end(), '\0');
  return std::string(text.begin(), end);
}

void Statustext::set_text(std::string_view s) {
  text.fill('\0');
  std::memcpy(text.data(), s.data(), std::min(s.size(), text.size()));
}

const MessageInfo* find_message_info(std::uint32_t message_id) {
  const auto it = std::lower_bound(kKnown.begin(), kKnown.end(), message_id,
                                   [](const MessageInfo& m, std::uint32_t id) { return m.id < id; });
  return it != kKnown.end() && it->id == message_id ? &*it : nullptr;
}

const MessageInfo* known_messages_begin() { return kKnown.data(); }
const MessageInfo* known_messages_end() { return kKnown.data() + kKnown.size(); }

}  // namespace kestrel::mavlink
