#include "kestrel/mavlink/frame.hpp"

#include <cstring>
#include <stdexcept>
#include <string>

#include "kestrel/mavlink/crc.hpp"

namespace kestrel::mavlink {
namespace {

void check_length(std::size_t length) {
  if (length > kMaxPayloadLength) {
    throw std::invalid_argument("mavlink: payload of " + std::to_string(length) + " bytes exceeds 255");
  }
}

// Appends the CRC over bytes[1, size) plus CRC_EXTRA.
void finish(EncodedFrame& frame, std::uint8_t crc_extra) {
  std::uint16_t crc = crc16_mcrf4xx(frame.bytes.data() + 1, frame.size - 1);
  crc = crc_accumulate(crc_extra, crc);
  frame.bytes[frame.size++] = static_cast<std::uint8_t>(crc & 0xFF);
  frame.bytes[frame.size++] = static_cast<std::uint8_t>(crc >> 8);
}

}  // namespace

std::size_t truncated_payload_length(const std::uint8_t* payload, std::size_t length) {
  while (length > 1 && payload[length - 1] == 0) --length;
  return length;
}

EncodedFrame encode_frame_v2(const FrameHeader& header, std::uint8_t crc_extra, const std::uint8_t* payload,
                             std::size_t length) {
  check_length(length);
  if (header.message_id > kMaxMessageIdV2) {
    throw std::invalid_argument("mavlink: message id " + std::to_string(header.message_id) + " exceeds 24 bits");
  }
  const std::size_t wire_length = truncated_payload_length(payload, length);
  EncodedFrame frame;
  auto& b = frame.bytes;
  b[0] = kStxV2;
  b[1] = static_cast<std::uint8_t>(wire_length);
  b[2] = 0;  // incompat_flags: never signed
  b[3] = 0;  // compat_flags
  b[4] = header.sequence;
  b[5] = header.system_id;
  b[6] = header.component_id;
  b[7] = static_cast<std::uint8_t>(header.message_id & 0xFF);
  b[8] = static_cast<std::uint8_t>((header.message_id >> 8) & 0xFF);
  b[9] = static_cast<std::uint8_t>((header.message_id >> 16) & 0xFF);
  if (wire_length > 0) std::memcpy(b.data() + kHeaderLengthV2, payload, wire_length);
  frame.size = kHeaderLengthV2 + wire_length;
  finish(frame, crc_extra);
  return frame;
}

EncodedFrame encode_frame_v1(const FrameHeader& header, std::uint8_t crc_extra, const std::uint8_t* payload,
                             std::size_t length) {
  check_length(length);
  if (header.message_id > kMaxMessageIdV1) {
    throw std::invalid_argument("mavlink: message id " + std::to_string(header.message_id) +
                                " does not fit a MAVLink 1 frame");
  }
  EncodedFrame frame;
  auto& b = frame.bytes;
  b[0] = kStxV1;
  b[1] = static_cast<std::uint8_t>(length);
  b[2] = header.sequence;
  b[3] = header.system_id;
  b[4] = header.component_id;
  b[5] = static_cast<std::uint8_t>(header.message_id);
  if (length > 0) std::memcpy(b.data() + kHeaderLengthV1, payload, length);
  frame.size = kHeaderLengthV1 + length;
  finish(frame, crc_extra);
  return frame;
}

EncodedFrame Sender::encode_payload(std::uint32_t message_id, std::uint8_t crc_extra, const std::uint8_t* payload,
                                    std::size_t length) {
  FrameHeader header;
  header.sequence = next_sequence_;
  header.system_id = system_id_;
  header.component_id = component_id_;
  header.message_id = message_id;
  EncodedFrame frame = encode_frame_v2(header, crc_extra, payload, length);
  ++next_sequence_;  // uint8_t: wraps 255 -> 0 as MAVLink's sequence does
  return frame;
}

}  // namespace kestrel::mavlink
