// CRC-16/MCRF4XX, the checksum of every MAVLink frame (MAVLink's sources call it "x25").
//
// Polynomial 0x1021 (reflected 0x8408), initial value 0xFFFF, no final xor; check value: the
// CRC of "123456789" is 0x6F91. A frame's CRC covers the header after the start byte and the
// payload, then one more byte, the message's CRC_EXTRA: a hash of the message definition, so
// a sender and a receiver that disagree on a message's layout reject each other's frames
// instead of misreading them (https://mavlink.io/en/guide/serialization.html#crc_extra).
#pragma once

#include <cstddef>
#include <cstdint>

namespace kestrel::mavlink {

constexpr std::uint16_t kCrcInit = 0xFFFF;

// One byte into a running CRC (the byte-wise form of MAVLink's crc_accumulate()).
constexpr std::uint16_t crc_accumulate(std::uint8_t byte, std::uint16_t crc) {
  std::uint8_t t = static_cast<std::uint8_t>(byte ^ (crc & 0xFF));
  t = static_cast<std::uint8_t>(t ^ (t << 4));
  return static_cast<std::uint16_t>((crc >> 8) ^ (t << 8) ^ (t << 3) ^ (t >> 4));
}

// CRC of `size` bytes, continuing from `crc`.
std::uint16_t crc16_mcrf4xx(const std::uint8_t* data, std::size_t size, std::uint16_t crc = kCrcInit);

}  // namespace kestrel::mavlink
