// Chunk compression (internal): zstd (one frame) and LZ4 (the LZ4 frame format, as the reference
// MCAP readers expect), through Debian's libzstd and liblz4; and the CRC-32 MCAP uses (zlib's).
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "kestrel/recording/mcap_types.hpp"

namespace kestrel::recording::detail {

uint32_t crc32_update(uint32_t crc, const uint8_t* data, std::size_t size);
inline uint32_t crc32(const uint8_t* data, std::size_t size) { return crc32_update(0, data, size); }

// Keeps the compression context between chunks (zstd's costs a few hundred KB to set up).
class Compressor {
 public:
  Compressor(Compression c, int zstd_level);
  ~Compressor();
  Compressor(const Compressor&) = delete;
  Compressor& operator=(const Compressor&) = delete;
  Compression compression() const { return compression_; }
  // Compresses src into out (replacing its content); throws std::runtime_error if the library fails.
  void compress(const uint8_t* src, std::size_t size, std::vector<uint8_t>* out);

 private:
  struct Impl;
  Compression compression_;
  int zstd_level_;
  std::unique_ptr<Impl> impl_;
};

// Decompresses a chunk's records into out (exactly uncompressed_size bytes); returns "" on success
// or why it failed ("zstd: Corrupted block detected", "decompressed to 10 bytes, the chunk says 12").
std::string decompress(const std::string& compression, const uint8_t* src, std::size_t size,
                       uint64_t uncompressed_size, std::vector<uint8_t>* out);

}  // namespace kestrel::recording::detail
