#include "record_codec.hpp"

namespace kestrel::recording {

McapError::McapError(const std::string& file, uint64_t offset, const std::string& what)
    : std::runtime_error(file + ": offset " + std::to_string(offset) + ": " + what),
      file_(file),
      offset_(offset),
      has_offset_(true) {}

McapError::McapError(const std::string& file, const std::string& what)
    : std::runtime_error(file + ": " + what), file_(file) {}

const char* to_string(Opcode op) {
  switch (op) {
    case Opcode::Header: return "Header";
    case Opcode::Footer: return "Footer";
    case Opcode::Schema: return "Schema";
    case Opcode::Channel: return "Channel";
    case Opcode::Message: return "Message";
    case Opcode::Chunk: return "Chunk";
    case Opcode::MessageIndex: return "Message Index";
    case Opcode::ChunkIndex: return "Chunk Index";
    case Opcode::Attachment: return "Attachment";
    case Opcode::AttachmentIndex: return "Attachment Index";
    case Opcode::Statistics: return "Statistics";
    case Opcode::Metadata: return "Metadata";
    case Opcode::MetadataIndex: return "Metadata Index";
    case Opcode::SummaryOffset: return "Summary Offset";
    case Opcode::DataEnd: return "Data End";
  }
  return "unknown";
}

const char* mcap_name(Compression c) {
  switch (c) {
    case Compression::None: return "";
    case Compression::Zstd: return "zstd";
    case Compression::Lz4: return "lz4";
  }
  return "";
}

bool parse_compression(const std::string& name, Compression* out) {
  if (name.empty() || name == "none") {
    *out = Compression::None;
  } else if (name == "zstd") {
    *out = Compression::Zstd;
  } else if (name == "lz4") {
    *out = Compression::Lz4;
  } else {
    return false;
  }
  return true;
}

namespace detail {

void ByteWriter::string_map(const std::map<std::string, std::string>& m) {
  const std::size_t at = size();
  u32(0);
  for (const auto& [k, v] : m) {
    str(k);
    str(v);
  }
  const uint32_t n = static_cast<uint32_t>(size() - at - 4);
  for (int i = 0; i < 4; ++i) buf_[at + i] = static_cast<uint8_t>(n >> (8 * i));
}

void ByteWriter::u16_u64_map(const std::map<uint16_t, uint64_t>& m) {
  u32(static_cast<uint32_t>(m.size() * 10));
  for (const auto& [k, v] : m) {
    u16(k);
    u64(v);
  }
}

std::map<std::string, std::string> ByteReader::string_map() {
  const uint32_t n = u32();
  ByteReader inner = sub(n, "map");
  std::map<std::string, std::string> m;
  while (inner.left() > 0) {
    std::string k = inner.str();
    m[k] = inner.str();
  }
  return m;
}

std::map<uint16_t, uint64_t> ByteReader::u16_u64_map() {
  const uint32_t n = u32();
  if (n % 10 != 0) fail("a map of uint16 to uint64 of " + std::to_string(n) + " bytes (not a multiple of 10)");
  ByteReader inner = sub(n, "map");
  std::map<uint16_t, uint64_t> m;
  while (inner.left() > 0) {
    uint16_t k = inner.u16();
    m[k] = inner.u64();
  }
  return m;
}

void ByteReader::fail(const std::string& what) const {
  const std::string file = file_ ? *file_ : std::string("?");
  if (in_chunk_) {
    throw McapError(file, chunk_offset_, "in the chunk's records at +" + std::to_string(offset()) + ": " + where_ + what);
  }
  throw McapError(file, offset(), std::string(where_) + what);
}

void write_header(ByteWriter& w, const McapHeader& h) {
  write_record(w, Opcode::Header, [&] {
    w.str(h.profile);
    w.str(h.library);
  });
}

void write_schema(ByteWriter& w, const McapSchema& s) {
  write_record(w, Opcode::Schema, [&] {
    w.u16(s.id);
    w.str(s.name);
    w.str(s.encoding);
    w.str(s.data);  // uint32 length-prefixed bytes: the same layout as a string
  });
}

void write_channel(ByteWriter& w, const McapChannel& c) {
  write_record(w, Opcode::Channel, [&] {
    w.u16(c.id);
    w.u16(c.schema_id);
    w.str(c.topic);
    w.str(c.message_encoding);
    w.string_map(c.metadata);
  });
}

void write_message(ByteWriter& w, uint16_t channel_id, uint32_t sequence, uint64_t log_time, uint64_t publish_time,
                   const uint8_t* data, std::size_t size) {
  write_record(w, Opcode::Message, [&] {
    w.u16(channel_id);
    w.u32(sequence);
    w.u64(log_time);
    w.u64(publish_time);
    w.bytes(data, size);
  });
}

void write_message_index(ByteWriter& w, uint16_t channel_id, const std::vector<std::pair<uint64_t, uint64_t>>& entries) {
  write_record(w, Opcode::MessageIndex, [&] {
    w.u16(channel_id);
    w.u32(static_cast<uint32_t>(entries.size() * 16));
    for (const auto& [time, offset] : entries) {
      w.u64(time);
      w.u64(offset);
    }
  });
}

void write_chunk_index(ByteWriter& w, const McapChunkIndex& c) {
  write_record(w, Opcode::ChunkIndex, [&] {
    w.u64(c.message_start_time);
    w.u64(c.message_end_time);
    w.u64(c.chunk_start_offset);
    w.u64(c.chunk_length);
    w.u16_u64_map(c.message_index_offsets);
    w.u64(c.message_index_length);
    w.str(c.compression);
    w.u64(c.compressed_size);
    w.u64(c.uncompressed_size);
  });
}

void write_statistics(ByteWriter& w, const McapStatistics& s) {
  write_record(w, Opcode::Statistics, [&] {
    w.u64(s.message_count);
    w.u16(s.schema_count);
    w.u32(s.channel_count);
    w.u32(s.attachment_count);
    w.u32(s.metadata_count);
    w.u32(s.chunk_count);
    w.u64(s.message_start_time);
    w.u64(s.message_end_time);
    w.u16_u64_map(s.channel_message_counts);
  });
}

void write_summary_offset(ByteWriter& w, Opcode group, uint64_t start, uint64_t length) {
  write_record(w, Opcode::SummaryOffset, [&] {
    w.u8(static_cast<uint8_t>(group));
    w.u64(start);
    w.u64(length);
  });
}

void write_data_end(ByteWriter& w, uint32_t data_section_crc) {
  write_record(w, Opcode::DataEnd, [&] { w.u32(data_section_crc); });
}

void write_chunk_head(ByteWriter& w, uint64_t start_time, uint64_t end_time, uint64_t uncompressed_size,
                      uint32_t uncompressed_crc, const std::string& compression, uint64_t compressed_size) {
  w.u8(static_cast<uint8_t>(Opcode::Chunk));
  w.u64(8 + 8 + 8 + 4 + 4 + compression.size() + 8 + compressed_size);
  w.u64(start_time);
  w.u64(end_time);
  w.u64(uncompressed_size);
  w.u32(uncompressed_crc);
  w.str(compression);
  w.u64(compressed_size);
}

void write_footer(ByteWriter& w, uint64_t summary_start, uint64_t summary_offset_start, uint32_t summary_crc) {
  write_record(w, Opcode::Footer, [&] {
    w.u64(summary_start);
    w.u64(summary_offset_start);
    w.u32(summary_crc);
  });
}

McapHeader parse_header(ByteReader& r) {
  McapHeader h;
  h.profile = r.str();
  h.library = r.str();
  return h;
}

McapSchema parse_schema(ByteReader& r) {
  McapSchema s;
  s.id = r.u16();
  s.name = r.str();
  s.encoding = r.str();
  s.data = r.str();
  return s;
}

McapChannel parse_channel(ByteReader& r) {
  McapChannel c;
  c.id = r.u16();
  c.schema_id = r.u16();
  c.topic = r.str();
  c.message_encoding = r.str();
  c.metadata = r.string_map();
  return c;
}

McapMessageView parse_message(ByteReader& r) {
  McapMessageView m;
  m.channel_id = r.u16();
  m.sequence = r.u32();
  m.log_time = r.u64();
  m.publish_time = r.u64();
  m.size = r.left();
  m.data = r.take(m.size, "message data");
  return m;
}

McapChunkIndex parse_chunk_index(ByteReader& r) {
  McapChunkIndex c;
  c.message_start_time = r.u64();
  c.message_end_time = r.u64();
  c.chunk_start_offset = r.u64();
  c.chunk_length = r.u64();
  c.message_index_offsets = r.u16_u64_map();
  c.message_index_length = r.u64();
  c.compression = r.str();
  c.compressed_size = r.u64();
  c.uncompressed_size = r.u64();
  return c;
}

McapStatistics parse_statistics(ByteReader& r) {
  McapStatistics s;
  s.message_count = r.u64();
  s.schema_count = r.u16();
  s.channel_count = r.u32();
  s.attachment_count = r.u32();
  s.metadata_count = r.u32();
  s.chunk_count = r.u32();
  s.message_start_time = r.u64();
  s.message_end_time = r.u64();
  s.channel_message_counts = r.u16_u64_map();
  return s;
}

ChunkRecord parse_chunk(ByteReader& r) {
  ChunkRecord c;
  c.message_start_time = r.u64();
  c.message_end_time = r.u64();
  c.uncompressed_size = r.u64();
  c.uncompressed_crc = r.u32();
  c.compression = r.str();
  c.records_size = r.u64();
  c.records = r.take(c.records_size, "chunk records");
  return c;
}

FooterRecord parse_footer(ByteReader& r) {
  FooterRecord f;
  f.summary_start = r.u64();
  f.summary_offset_start = r.u64();
  f.summary_crc = r.u32();
  return f;
}

}  // namespace detail
}  // namespace kestrel::recording
