// The synthetic depth images the exchange test and the transport benchmark send: frame i's
// pixels come from a seeded generator, so a receiver can rebuild the exact frame it should
// have got and compare every byte.
#pragma once

#include <cstdint>
#include <vector>

namespace kestrel::test {

// width*height 16-bit pixels (little endian), pixel values in millimetres 400..6000.
inline std::vector<uint8_t> make_depth_frame(uint32_t index, uint32_t width, uint32_t height) {
  std::vector<uint8_t> data(static_cast<std::size_t>(width) * height * 2);
  uint64_t s = 0x9E3779B97F4A7C15ULL ^ (static_cast<uint64_t>(index) * 0xD1B54A32D192ED03ULL);
  for (std::size_t i = 0; i < data.size(); i += 2) {
    s ^= s << 13;
    s ^= s >> 7;
    s ^= s << 17;
    uint16_t mm = static_cast<uint16_t>(400 + s % 5600);
    data[i] = static_cast<uint8_t>(mm & 0xff);
    data[i + 1] = static_cast<uint8_t>(mm >> 8);
  }
  return data;
}

// FNV-1a over the bytes: the checksum carried in the frame and recomputed on arrival.
inline uint64_t checksum(const std::vector<uint8_t>& data) {
  uint64_t h = 1469598103934665603ULL;
  for (uint8_t b : data) {
    h ^= b;
    h *= 1099511628211ULL;
  }
  return h;
}

}  // namespace kestrel::test
