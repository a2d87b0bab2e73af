// MAVLink frames: the bytes on the wire around one message's payload, and the Sender that
// numbers the frames one system/component emits (https://mavlink.io/en/guide/serialization.html).
//
//   v2: 0xFD len incompat_flags compat_flags seq sysid compid msgid(3 bytes, LE) payload crc(2, LE)
//       [signature, 13 bytes, when incompat_flags has the signed bit]
//   v1: 0xFE len seq sysid compid msgid(1 byte) payload crc(2, LE)
//
// The CRC (crc.hpp) covers everything after the start byte up to the payload's end, then the
// message's CRC_EXTRA. MAVLink 2 drops the payload's trailing zero bytes on the wire (but never
// the first byte) and the receiver puts them back, so a Frame's payload is always zero-filled
// to 255 bytes. This library never signs frames; the Parser skips and counts signed ones.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

namespace kestrel::mavlink {

constexpr std::uint8_t kStxV2 = 0xFD;
constexpr std::uint8_t kStxV1 = 0xFE;
constexpr std::uint8_t kIncompatFlagSigned = 0x01;  // the only incompat flag MAVLink defines
constexpr std::size_t kHeaderLengthV2 = 10;          // including the start byte
constexpr std::size_t kHeaderLengthV1 = 6;
constexpr std::size_t kChecksumLength = 2;
constexpr std::size_t kSignatureLength = 13;
constexpr std::size_t kMaxPayloadLength = 255;
constexpr std::size_t kMaxFrameLength = kHeaderLengthV2 + kMaxPayloadLength + kChecksumLength + kSignatureLength;
constexpr std::uint32_t kMaxMessageIdV2 = 0xFFFFFF;
constexpr std::uint32_t kMaxMessageIdV1 = 0xFF;

// One frame as received (Parser::next) and checked against its CRC.
struct Frame {
  std::uint8_t version = 2;  // 1 or 2
  std::uint8_t incompat_flags = 0;
  std::uint8_t compat_flags = 0;
  std::uint8_t sequence = 0;
  std::uint8_t system_id = 0;
  std::uint8_t component_id = 0;
  std::uint32_t message_id = 0;
  std::uint8_t payload_length = 0;                       // as on the wire, after truncation
  std::array<std::uint8_t, kMaxPayloadLength> payload{};  // zero past payload_length
};

// Bytes ready for a Link: bytes[0, size).
struct EncodedFrame {
  std::array<std::uint8_t, kMaxFrameLength> bytes{};
  std::size_t size = 0;
  const std::uint8_t* data() const { return bytes.data(); }
};

struct FrameHeader {
  std::uint8_t sequence = 0;
  std::uint8_t system_id = 0;
  std::uint8_t component_id = 0;
  std::uint32_t message_id = 0;
};

// The MAVLink 2 wire length of a payload: trailing zeros dropped, never below one byte
// (the spec and the reference C library keep the first byte even of an all-zero payload).
std::size_t truncated_payload_length(const std::uint8_t* payload, std::size_t length);

// A v2 frame (truncated payload, no flags). A v1 frame (full payload; message_id < 256).
// Programming errors (length > 255, message_id out of range) throw std::invalid_argument.
EncodedFrame encode_frame_v2(const FrameHeader& header, std::uint8_t crc_extra, const std::uint8_t* payload,
                             std::size_t length);
EncodedFrame encode_frame_v1(const FrameHeader& header, std::uint8_t crc_extra, const std::uint8_t* payload,
                             std::size_t length);

// Frames from one system/component with their own sequence numbers (0, 1, ..., 255, 0, ...).
// M is a message from messages.hpp. Not thread safe: one Sender per sending thread or a lock.
class Sender {
 public:
  Sender(std::uint8_t system_id, std::uint8_t component_id) : system_id_(system_id), component_id_(component_id) {}

  template <class M>
  EncodedFrame encode(const M& message) {
    std::array<std::uint8_t, kMaxPayloadLength> payload{};
    message.encode(payload.data());
    return encode_payload(M::kMessageId, M::kCrcExtra, payload.data(), M::kLength);
  }
  EncodedFrame encode_payload(std::uint32_t message_id, std::uint8_t crc_extra, const std::uint8_t* payload,
                              std::size_t length);

  std::uint8_t next_sequence() const { return next_sequence_; }
  std::uint8_t system_id() const { return system_id_; }
  std::uint8_t component_id() const { return component_id_; }

 private:
  std::uint8_t system_id_;
  std::uint8_t component_id_;
  std::uint8_t next_sequence_ = 0;
};

}  // namespace kestrel::mavlink
