// Reads an MCAP file summary-first: the footer and summary give the schemas, channels, statistics
// and chunk indexes without touching the data, and messages are read chunk by chunk, skipping the
// chunks a time range excludes. A file without a usable summary (a recorder killed mid-flight, a
// cut copy, a corrupt summary) is scanned record by record instead, up to the first record that
// is not complete; summary_problem() and damage() say why and where.
//
// Every problem is an McapError naming the file and the byte offset: not MCAP, a wrong magic or
// version, a record that runs past the end, a chunk whose CRC or decompression fails.
// Thread safety: const methods may run concurrently (reads use pread on one descriptor).
#pragma once

#include <cstdint>
#include <functional>
#include <limits>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "kestrel/recording/mcap_types.hpp"

namespace kestrel::recording {

struct McapReadOptions {
  uint64_t start_time = 0;  // messages logged before this are skipped (and chunks ending before it not read)
  uint64_t end_time = std::numeric_limits<uint64_t>::max();
  std::set<uint16_t> channels;  // empty: every channel
};

class McapReader {
 public:
  // Opens the file and reads its header and summary (or scans it). Throws McapError when the file
  // cannot be opened or is not MCAP at all.
  explicit McapReader(const std::string& path);
  ~McapReader();
  McapReader(const McapReader&) = delete;
  McapReader& operator=(const McapReader&) = delete;

  const std::string& path() const { return path_; }
  uint64_t file_size() const { return size_; }
  const McapHeader& header() const { return header_; }
  // True when the summary was read (indexes, statistics); false when the file was scanned.
  bool indexed() const { return summary_problem_.empty(); }
  const std::string& summary_problem() const { return summary_problem_; }
  // A scan that stopped before the end of the data: why, at damage_offset(). "" when none.
  const std::string& damage() const { return damage_; }
  uint64_t damage_offset() const { return damage_offset_; }
  // Chunks a scan could not use (CRC, decompression) and messages outside chunks (not read).
  const std::vector<std::string>& scan_problems() const { return scan_problems_; }

  const std::map<uint16_t, McapSchema>& schemas() const { return schemas_; }
  const std::map<uint16_t, McapChannel>& channels() const { return channels_; }
  const McapStatistics& statistics() const { return stats_; }
  // In file order (the order they were written), which read_messages() follows; a time range
  // skips the chunks outside it.
  const std::vector<McapChunkIndex>& chunk_indexes() const { return chunks_; }

  // Calls fn for every selected message in file order; stops when fn returns false. Throws
  // McapError at the first chunk that cannot be read.
  void read_messages(const McapReadOptions& options, const std::function<bool(const McapMessageView&)>& fn) const;
  // The selected messages of one chunk, in file order; returns false when fn stopped the reading.
  bool read_chunk_messages(const McapChunkIndex& chunk, const McapReadOptions& options,
                           const std::function<bool(const McapMessageView&)>& fn) const;
  // The uncompressed records of one chunk, CRC checked. Throws McapError naming the chunk's offset.
  void read_chunk(const McapChunkIndex& chunk, std::vector<uint8_t>* records) const;
  // The Message record at offset_in_chunk of a chunk's records (read_chunk's), as a view into them.
  // Throws McapError when there is no Message record there.
  McapMessageView message_at(const McapChunkIndex& chunk, const std::vector<uint8_t>& records,
                             uint64_t offset_in_chunk) const;
  // Reads everything: each chunk's CRC and records, its message indexes against its messages, the
  // statistics against the counted messages, the data section CRC. Returns the problems found.
  std::vector<std::string> verify() const;

 private:
  void check_magic();
  void read_header();
  bool read_summary();  // false: summary_problem_ says why
  void parse_summary(const std::vector<uint8_t>& s, uint64_t start, uint64_t end);
  void scan();
  void scan_chunk(uint64_t pos, uint64_t length, std::vector<uint8_t>* b, std::vector<uint8_t>* records);
  void pread_exact(uint64_t offset, std::size_t size, std::vector<uint8_t>* out, const char* what) const;
  void verify_chunk(const McapChunkIndex& chunk, std::map<uint16_t, uint64_t>* counts, uint64_t* total,
                    std::vector<std::string>* problems) const;
  void verify_data_section_crc(std::vector<std::string>* problems) const;

  std::string path_;
  int fd_ = -1;
  uint64_t size_ = 0;
  uint64_t data_start_ = 0;      // first record after the header
  uint64_t summary_start_ = 0;   // 0: no summary
  McapHeader header_;
  std::string summary_problem_;
  std::string damage_;
  uint64_t damage_offset_ = 0;
  std::vector<std::string> scan_problems_;
  std::map<uint16_t, McapSchema> schemas_;
  std::map<uint16_t, McapChannel> channels_;
  McapStatistics stats_;
  std::vector<McapChunkIndex> chunks_;
};

}  // namespace kestrel::recording
