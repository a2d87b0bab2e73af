// Serialising and parsing each MCAP record's content (internal), field by field in the order the
// specification lists them. A record on disk is <opcode u8><content length u64><content>.
#pragma once

#include <utility>
#include <vector>

#include "byte_io.hpp"

namespace kestrel::recording::detail {

// Appends a whole record: opcode, length, and the content content(w) writes.
template <class Content>
void write_record(ByteWriter& w, Opcode op, Content&& content) {
  w.u8(static_cast<uint8_t>(op));
  const std::size_t length_at = w.size();
  w.u64(0);
  content();
  w.patch_u64(length_at, w.size() - length_at - 8);
}

void write_header(ByteWriter& w, const McapHeader& h);
void write_schema(ByteWriter& w, const McapSchema& s);
void write_channel(ByteWriter& w, const McapChannel& c);
void write_message(ByteWriter& w, uint16_t channel_id, uint32_t sequence, uint64_t log_time, uint64_t publish_time,
                   const uint8_t* data, std::size_t size);
// (log time, offset of the message record in the uncompressed chunk) of one channel.
void write_message_index(ByteWriter& w, uint16_t channel_id, const std::vector<std::pair<uint64_t, uint64_t>>& entries);
void write_chunk_index(ByteWriter& w, const McapChunkIndex& c);
void write_statistics(ByteWriter& w, const McapStatistics& s);
void write_summary_offset(ByteWriter& w, Opcode group, uint64_t start, uint64_t length);
void write_data_end(ByteWriter& w, uint32_t data_section_crc);
// Everything of a Chunk record up to its records field: the records (compressed_size bytes) follow.
void write_chunk_head(ByteWriter& w, uint64_t start_time, uint64_t end_time, uint64_t uncompressed_size,
                      uint32_t uncompressed_crc, const std::string& compression, uint64_t compressed_size);
// The Footer record: 29 bytes.
void write_footer(ByteWriter& w, uint64_t summary_start, uint64_t summary_offset_start, uint32_t summary_crc);

// The parsers read one record's content (r spans exactly that content).
McapHeader parse_header(ByteReader& r);
McapSchema parse_schema(ByteReader& r);
McapChannel parse_channel(ByteReader& r);
McapMessageView parse_message(ByteReader& r);  // data points into r's buffer
McapChunkIndex parse_chunk_index(ByteReader& r);
McapStatistics parse_statistics(ByteReader& r);

struct ChunkRecord {
  uint64_t message_start_time = 0;
  uint64_t message_end_time = 0;
  uint64_t uncompressed_size = 0;
  uint32_t uncompressed_crc = 0;
  std::string compression;
  const uint8_t* records = nullptr;
  uint64_t records_size = 0;
};
ChunkRecord parse_chunk(ByteReader& r);

struct FooterRecord {
  uint64_t summary_start = 0;
  uint64_t summary_offset_start = 0;
  uint32_t summary_crc = 0;
};
FooterRecord parse_footer(ByteReader& r);

// Sizes used to reserve disk space before writing (see McapWriter).
inline constexpr std::size_t kFooterRecordSize = 1 + 8 + 8 + 8 + 4;
inline constexpr std::size_t kDataEndRecordSize = 1 + 8 + 4;
inline constexpr std::size_t kSummaryOffsetRecordSize = 1 + 8 + 1 + 8 + 8;

}  // namespace kestrel::recording::detail
