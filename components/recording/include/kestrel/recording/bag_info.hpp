// `kestrel bag info`: what a recording holds, from its summary (no message is read), laid out
// like `ros2 bag info`: size, duration, start and end, messages, chunks and compression, and per
// topic its type, count, mean rate, serialization and schema encoding.
#pragma once

#include <string>

#include "kestrel/recording/mcap_reader.hpp"

namespace kestrel::recording {

std::string bag_info_text(const McapReader& file);
// "12.3 MiB", "815.0 KiB", "17 B"
std::string human_bytes(uint64_t bytes);
// "2026-12-22 12:00:01.123456789 UTC (1766404801.123456789)"
std::string describe_time(uint64_t ns);

}  // namespace kestrel::recording
