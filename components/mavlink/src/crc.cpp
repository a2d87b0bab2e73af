#include "kestrel/mavlink/crc.hpp"

namespace kestrel::mavlink {

std::uint16_t crc16_mcrf4xx(const std::uint8_t* data, std::size_t size, std::uint16_t crc) {
  for (std::size_t i = 0; i < size; ++i) crc = crc_accumulate(data[i], crc);
  return crc;
}

}  // namespace kestrel::mavlink
