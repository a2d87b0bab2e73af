// Writes one MCAP file: messages batched into chunks (zstd, lz4 or uncompressed), each chunk
// followed by its message indexes, and on close the summary (schemas, channels, statistics, chunk
// indexes), summary offsets and footer, so readers seek instead of scanning.
//
// Crash safety: every chunk goes to the file with write(2) as soon as it is complete, so a process
// killed at any moment leaves a file readable up to its last complete chunk (McapReader scans such a
// file; `kestrel bag recover` rewrites it with a summary). Schema and channel records are written
// outside chunks when they are added, so every chunk's channels precede it.
//
// A full disk: before each chunk the writer reserves (fallocate) the chunk's bytes plus room for
// the summary; when the reservation fails, the file is finished in the room reserved before and
// McapDiskFull is thrown: the file stays valid, without the chunk that did not fit.
//
// Not thread safe: one thread writes (the recorder's writer thread).
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "kestrel/recording/mcap_types.hpp"

namespace kestrel::recording {

struct McapWriterOptions {
  std::string profile = "ros2";
  std::string library = "kestrel";
  Compression compression = Compression::Zstd;
  int zstd_level = 1;  // zstd's fastest regular level: depth at 30 Hz must not fall behind
  // A chunk is written when its records reach this many (uncompressed) bytes, or on flush_chunk().
  uint64_t chunk_size = 4u << 20;
  bool overwrite = false;  // false: an existing file is an error
};

class McapWriter {
 public:
  // Creates the file (and its folder) and writes the magic and header. Throws McapError.
  McapWriter(const std::string& path, const McapWriterOptions& options);
  // Finishes the file if close() was not called (errors are swallowed: call close() to see them).
  ~McapWriter();
  McapWriter(const McapWriter&) = delete;
  McapWriter& operator=(const McapWriter&) = delete;

  // Both write their record immediately and return its id (1, 2, ...). Throw McapError.
  uint16_t add_schema(const std::string& name, const std::string& encoding, const std::string& data);
  uint16_t add_channel(uint16_t schema_id, const std::string& topic, const std::string& message_encoding,
                       const std::map<std::string, std::string>& metadata);

  // Appends a message to the open chunk and writes the chunk once it reaches chunk_size.
  // Throws McapDiskFull (the file is then finished and closed) or McapError (an I/O error).
  void write(uint16_t channel_id, uint32_t sequence, uint64_t log_time, uint64_t publish_time, const uint8_t* data,
             std::size_t size);
  // Writes the open chunk now (no-op when it is empty). Same errors as write().
  void flush_chunk();
  // Writes the open chunk, the data end, the summary and the footer; closes the file. Idempotent.
  void close();

  bool closed() const { return fd_ < 0; }
  const std::string& path() const { return path_; }
  uint64_t open_chunk_messages() const { return chunk_messages_; }
  uint64_t open_chunk_bytes() const;
  uint64_t bytes_on_disk() const { return offset_; }   // what write(2) has accepted so far
  const McapStatistics& statistics() const { return stats_; }  // messages in written chunks
  uint64_t messages_lost() const { return lost_; }     // dropped when the disk filled

 private:
  struct Impl;
  void write_chunk();
  void finish();
  uint64_t summary_reserve() const;
  bool reserve_until(uint64_t end);
  void put(const uint8_t* data, std::size_t size, bool data_section);
  [[noreturn]] void disk_full(const std::string& while_doing);

  std::string path_;
  McapWriterOptions options_;
  int fd_ = -1;
  uint64_t offset_ = 0;
  uint64_t reserved_end_ = 0;
  bool can_reserve_ = true;
  bool finishing_ = false;
  uint32_t data_crc_ = 0;
  std::unique_ptr<Impl> impl_;
  uint64_t chunk_messages_ = 0;
  uint64_t chunk_start_time_ = 0, chunk_end_time_ = 0;
  std::map<uint16_t, std::vector<std::pair<uint64_t, uint64_t>>> chunk_index_entries_;
  std::vector<McapSchema> schemas_;
  std::vector<McapChannel> channels_;
  std::vector<McapChunkIndex> chunk_indexes_;
  McapStatistics stats_;
  uint64_t schema_and_channel_bytes_ = 0;
  uint64_t lost_ = 0;
};

}  // namespace kestrel::recording
