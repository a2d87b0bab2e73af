#include "kestrel/recording/mcap_reader.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>

#include "compression.hpp"
#include "record_codec.hpp"

namespace kestrel::recording {

using detail::ByteReader;

namespace {

constexpr uint64_t kRecordHead = 9;  // opcode + uint64 length

std::string hex_bytes(const uint8_t* p, std::size_t n) {
  std::string s;
  char b[4];
  for (std::size_t i = 0; i < n; ++i) {
    std::snprintf(b, sizeof(b), "%02x", p[i]);
    if (!s.empty()) s += ' ';
    s += b;
  }
  return s;
}

std::string hex32(uint32_t v) {
  char b[16];
  std::snprintf(b, sizeof(b), "0x%08x", v);
  return b;
}

std::string opcode_name(uint8_t op) {
  char b[8];
  std::snprintf(b, sizeof(b), "0x%02x", op);
  if (op >= 0x01 && op <= 0x0F) return std::string(to_string(static_cast<Opcode>(op))) + " (" + b + ")";
  return std::string("opcode ") + b;
}

}  // namespace

McapReader::McapReader(const std::string& path) : path_(path) {
  fd_ = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd_ < 0) throw McapError(path, std::string("cannot open: ") + std::strerror(errno));
  struct stat st {};
  if (::fstat(fd_, &st) != 0 || !S_ISREG(st.st_mode)) {
    ::close(fd_);
    fd_ = -1;
    throw McapError(path, "not a regular file");
  }
  size_ = static_cast<uint64_t>(st.st_size);
  try {
    check_magic();
    read_header();
    if (!read_summary()) scan();
  } catch (...) {
    ::close(fd_);
    fd_ = -1;
    throw;
  }
  // File order is the order the messages were written (log times from several receiving threads
  // are not monotonic, so sorting chunks by time would reorder a channel's messages).
  std::sort(chunks_.begin(), chunks_.end(), [](const McapChunkIndex& a, const McapChunkIndex& b) {
    return a.chunk_start_offset < b.chunk_start_offset;
  });
}

McapReader::~McapReader() {
  if (fd_ >= 0) ::close(fd_);
}

void McapReader::pread_exact(uint64_t offset, std::size_t size, std::vector<uint8_t>* out, const char* what) const {
  if (offset > size_ || size > size_ - offset) {
    throw McapError(path_, offset,
                    std::string(what) + " of " + std::to_string(size) + " bytes runs past the end of the file (" +
                        std::to_string(size_ > offset ? size_ - offset : 0) + " bytes left)");
  }
  out->resize(size);
  std::size_t done = 0;
  while (done < size) {
    const ssize_t n = ::pread(fd_, out->data() + done, size - done, static_cast<off_t>(offset + done));
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0)
      throw McapError(path_, offset + done,
                      std::string("read failed: ") + (n < 0 ? std::strerror(errno) : "end of file"));
    done += static_cast<std::size_t>(n);
  }
}

void McapReader::check_magic() {
  if (size_ < sizeof(kMcapMagic)) {
    throw McapError(path_, 0, "not an MCAP file: " + std::to_string(size_) + " bytes, shorter than the 8-byte magic");
  }
  std::vector<uint8_t> m;
  pread_exact(0, sizeof(kMcapMagic), &m, "magic");
  if (std::memcmp(m.data(), kMcapMagic, 5) != 0) {
    throw McapError(path_, 0,
                    "not an MCAP file: it starts with " + hex_bytes(m.data(), 8) +
                        " (an MCAP file starts with 89 4d 43 41 50 30 0d 0a)");
  }
  if (m[5] != static_cast<uint8_t>(kMcapMagic[5])) {
    throw McapError(path_, 5,
                    std::string("MCAP major version '") + static_cast<char>(m[5]) +
                        "' is not supported (this reader reads version '0')");
  }
  if (m[6] != '\r' || m[7] != '\n') {
    throw McapError(path_, 6,
                    "wrong magic: it ends " + hex_bytes(m.data() + 6, 2) +
                        " instead of 0d 0a (line endings converted by a text-mode copy?)");
  }
}

void McapReader::read_header() {
  std::vector<uint8_t> b;
  const uint64_t at = sizeof(kMcapMagic);
  if (size_ < at + kRecordHead) throw McapError(path_, at, "the file ends before its Header record");
  pread_exact(at, kRecordHead, &b, "the Header record");
  ByteReader head(b.data(), b.size(), &path_, at);
  const uint8_t op = head.u8();
  const uint64_t length = head.u64();
  if (op != static_cast<uint8_t>(Opcode::Header)) {
    throw McapError(path_, at, "the first record is " + opcode_name(op) + ", not a Header");
  }
  pread_exact(at + kRecordHead, length, &b, "the Header record");
  ByteReader r(b.data(), b.size(), &path_, at + kRecordHead, "Header: ");
  header_ = detail::parse_header(r);
  data_start_ = at + kRecordHead + length;
}

// Reads the footer and summary. False (with summary_problem_ set) when there is none or it is
// unusable; the maps are then left empty for scan().
bool McapReader::read_summary() {
  const uint64_t tail = detail::kFooterRecordSize + sizeof(kMcapMagic);
  if (size_ < data_start_ + tail) {
    summary_problem_ = "the file ends at offset " + std::to_string(size_) + " without a footer";
    return false;
  }
  std::vector<uint8_t> b;
  pread_exact(size_ - tail, tail, &b, "the footer");
  if (std::memcmp(b.data() + detail::kFooterRecordSize, kMcapMagic, sizeof(kMcapMagic)) != 0) {
    summary_problem_ = "no MCAP magic at the end of the file (offset " + std::to_string(size_ - 8) +
                       "): it is truncated, or its recorder was stopped before it finished the file";
    return false;
  }
  const uint64_t footer_at = size_ - tail;
  ByteReader fr(b.data(), detail::kFooterRecordSize, &path_, footer_at, "Footer: ");
  const uint8_t op = fr.u8();
  const uint64_t length = fr.u64();
  if (op != static_cast<uint8_t>(Opcode::Footer) || length != 20) {
    summary_problem_ = "offset " + std::to_string(footer_at) + ": no Footer record before the trailing magic (found " +
                       opcode_name(op) + ")";
    return false;
  }
  const detail::FooterRecord footer = detail::parse_footer(fr);
  if (footer.summary_start == 0) {
    summary_problem_ = "the footer says the file has no summary section";
    return false;
  }
  if (footer.summary_start < data_start_ || footer.summary_start > footer_at) {
    summary_problem_ = "offset " + std::to_string(footer_at) + ": the footer's summary start " +
                       std::to_string(footer.summary_start) + " lies outside the file's records";
    return false;
  }
  try {
    // The summary CRC covers the summary through the footer's summary_offset_start field.
    std::vector<uint8_t> s;
    pread_exact(footer.summary_start, footer_at + kRecordHead + 16 - footer.summary_start, &s, "the summary");
    if (footer.summary_crc != 0) {
      const uint32_t crc = detail::crc32(s.data(), s.size());
      if (crc != footer.summary_crc) {
        throw McapError(path_, footer.summary_start,
                        "summary CRC " + hex32(crc) + " does not match the footer's " + hex32(footer.summary_crc) +
                            " (the summary is corrupt)");
      }
    }
    parse_summary(s, footer.summary_start, footer_at);
  } catch (const McapError& e) {
    summary_problem_ = e.what();
    schemas_.clear();
    channels_.clear();
    chunks_.clear();
    stats_ = {};
    return false;
  }
  summary_start_ = footer.summary_start;
  return true;
}

// The summary's records (schemas, channels, chunk indexes, statistics) from s, which holds the
// file from `start` on; `end` is where the footer begins. Throws McapError.
void McapReader::parse_summary(const std::vector<uint8_t>& s, uint64_t start, uint64_t end) {
  ByteReader r(s.data(), end - start, &path_, start, "summary: ");
  bool have_statistics = false;
  while (r.left() > 0) {
    const uint64_t record_at = r.offset();
    const uint8_t rop = r.u8();
    const uint64_t len = r.u64();
    if (len > r.left()) r.fail(opcode_name(rop) + " record of " + std::to_string(len) + " bytes runs past the summary");
    ByteReader c = r.sub(static_cast<std::size_t>(len), "record");
    switch (static_cast<Opcode>(rop)) {
      case Opcode::Schema: {
        McapSchema sc = detail::parse_schema(c);
        sc.record_offset = record_at;
        if (sc.id != 0) schemas_[sc.id] = sc;
        break;
      }
      case Opcode::Channel: {
        McapChannel ch = detail::parse_channel(c);
        ch.record_offset = record_at;
        channels_[ch.id] = ch;
        break;
      }
      case Opcode::ChunkIndex:
        chunks_.push_back(detail::parse_chunk_index(c));
        break;
      case Opcode::Statistics:
        stats_ = detail::parse_statistics(c);
        have_statistics = true;
        break;
      default:
        break;  // attachment / metadata indexes, summary offsets, extensions: not needed here
    }
  }
  if (!have_statistics) {  // derive what the chunk indexes tell
    stats_.chunk_count = static_cast<uint32_t>(chunks_.size());
    for (const auto& c : chunks_) {
      if (stats_.message_start_time == 0 || c.message_start_time < stats_.message_start_time) {
        stats_.message_start_time = c.message_start_time;
      }
      stats_.message_end_time = std::max(stats_.message_end_time, c.message_end_time);
    }
    stats_.schema_count = static_cast<uint16_t>(schemas_.size());
    stats_.channel_count = static_cast<uint32_t>(channels_.size());
  }
}

// Reads records from the start, up to a Data End, a Footer, or the first record that is not
// complete (damage_). A chunk that fails its CRC or decompression is noted and skipped: the
// records around it are framed by their lengths, so the scan goes on.
void McapReader::scan() {
  uint64_t pos = data_start_;
  std::vector<uint8_t> b, records;
  uint64_t loose_messages = 0;
  auto stop = [&](const std::string& why) {
    damage_ = why;
    damage_offset_ = pos;
  };
  while (true) {
    if (pos == size_) {
      stop(
          "the file ends after a complete record, without a Data End record or summary (truncated, or its "
          "recorder was stopped before it finished the file)");
      break;
    }
    if (size_ - pos < kRecordHead) {
      stop("the file ends inside a record's opcode and length (truncated)");
      break;
    }
    pread_exact(pos, kRecordHead, &b, "record");
    ByteReader head(b.data(), b.size(), &path_, pos);
    const uint8_t op = head.u8();
    const uint64_t length = head.u64();
    if (length > size_ - pos - kRecordHead) {
      stop("a " + opcode_name(op) + " record of " + std::to_string(length) + " bytes runs past the end of the file (" +
           std::to_string(size_ - pos - kRecordHead) + " bytes left): the file is truncated here");
      break;
    }
    if (op == static_cast<uint8_t>(Opcode::DataEnd) || op == static_cast<uint8_t>(Opcode::Footer)) break;
    try {
      if (op == static_cast<uint8_t>(Opcode::Schema) || op == static_cast<uint8_t>(Opcode::Channel)) {
        pread_exact(pos + kRecordHead, length, &b, "record");
        ByteReader r(b.data(), b.size(), &path_, pos + kRecordHead);
        if (op == static_cast<uint8_t>(Opcode::Schema)) {
          McapSchema s = detail::parse_schema(r);
          s.record_offset = pos;
          if (s.id != 0) schemas_[s.id] = s;
        } else {
          McapChannel c = detail::parse_channel(r);
          c.record_offset = pos;
          channels_[c.id] = c;
        }
      } else if (op == static_cast<uint8_t>(Opcode::Chunk)) {
        scan_chunk(pos, length, &b, &records);
      } else if (op == static_cast<uint8_t>(Opcode::MessageIndex) && !chunks_.empty() &&
                 chunks_.back().chunk_start_offset + chunks_.back().chunk_length +
                         chunks_.back().message_index_length ==
                     pos) {
        pread_exact(pos + kRecordHead, std::min<uint64_t>(length, 2), &b, "Message Index record");
        if (b.size() == 2) chunks_.back().message_index_offsets[static_cast<uint16_t>(b[0] | (b[1] << 8))] = pos;
        chunks_.back().message_index_length += kRecordHead + length;
      } else if (op == static_cast<uint8_t>(Opcode::Message)) {
        ++loose_messages;
      }
    } catch (const McapError& e) {
      stop(std::string("a record that cannot be read: ") + e.what());
      break;
    }
    pos += kRecordHead + length;
  }
  if (loose_messages > 0) {
    scan_problems_.push_back(std::to_string(loose_messages) + " messages outside chunks (not read by this reader)");
  }
  stats_.chunk_count = static_cast<uint32_t>(chunks_.size());
  stats_.schema_count = static_cast<uint16_t>(schemas_.size());
  stats_.channel_count = static_cast<uint32_t>(channels_.size());
  for (const auto& c : chunks_) {
    if (stats_.message_start_time == 0 || c.message_start_time < stats_.message_start_time) {
      stats_.message_start_time = c.message_start_time;
    }
    stats_.message_end_time = std::max(stats_.message_end_time, c.message_end_time);
  }
}

// One Chunk record found by scan(): its index entry, and the schemas, channels and message counts
// in it. A chunk that cannot be read is a scan problem (the records around it stay framed).
void McapReader::scan_chunk(uint64_t pos, uint64_t length, std::vector<uint8_t>* b, std::vector<uint8_t>* records) {
  McapChunkIndex index;
  index.chunk_start_offset = pos;
  index.chunk_length = kRecordHead + length;
  pread_exact(pos, kRecordHead + length, b, "Chunk record");
  ByteReader r(b->data() + kRecordHead, length, &path_, pos + kRecordHead, "Chunk: ");
  const detail::ChunkRecord chunk = detail::parse_chunk(r);
  index.message_start_time = chunk.message_start_time;
  index.message_end_time = chunk.message_end_time;
  index.compression = chunk.compression;
  index.compressed_size = chunk.records_size;
  index.uncompressed_size = chunk.uncompressed_size;
  try {
    read_chunk(index, records);
  } catch (const McapError& e) {
    scan_problems_.push_back(e.what());
    return;
  }
  ByteReader rr = ByteReader::in_chunk(records->data(), records->size(), &path_, pos);
  while (rr.left() > 0) {
    const uint8_t rop = rr.u8();
    const uint64_t len = rr.u64();
    if (len > rr.left()) rr.fail(opcode_name(rop) + " record of " + std::to_string(len) + " bytes runs past the chunk");
    ByteReader c = rr.sub(static_cast<std::size_t>(len), "record");
    if (rop == static_cast<uint8_t>(Opcode::Message)) {
      const McapMessageView m = detail::parse_message(c);
      ++stats_.channel_message_counts[m.channel_id];
      ++stats_.message_count;
    } else if (rop == static_cast<uint8_t>(Opcode::Schema)) {
      McapSchema s = detail::parse_schema(c);
      if (s.id != 0) schemas_[s.id] = s;
    } else if (rop == static_cast<uint8_t>(Opcode::Channel)) {
      McapChannel ch = detail::parse_channel(c);
      channels_[ch.id] = ch;
    }
  }
  chunks_.push_back(index);
}

void McapReader::read_chunk(const McapChunkIndex& chunk, std::vector<uint8_t>* records) const {
  std::vector<uint8_t> b;
  const uint64_t at = chunk.chunk_start_offset;
  pread_exact(at, chunk.chunk_length, &b, "Chunk record");
  ByteReader head(b.data(), b.size(), &path_, at, "Chunk: ");
  const uint8_t op = head.u8();
  const uint64_t length = head.u64();
  if (op != static_cast<uint8_t>(Opcode::Chunk)) {
    throw McapError(path_, at, "a chunk index points here, but the record is " + opcode_name(op) + ", not a Chunk");
  }
  if (length != chunk.chunk_length - kRecordHead) {
    throw McapError(path_, at,
                    "the Chunk record is " + std::to_string(length + kRecordHead) +
                        " bytes long, its chunk index says " + std::to_string(chunk.chunk_length));
  }
  ByteReader r(b.data() + kRecordHead, length, &path_, at + kRecordHead, "Chunk: ");
  const detail::ChunkRecord c = detail::parse_chunk(r);
  const std::string problem =
      detail::decompress(c.compression, c.records, c.records_size, c.uncompressed_size, records);
  if (!problem.empty()) throw McapError(path_, at, "chunk cannot be decompressed: " + problem);
  if (c.uncompressed_crc != 0) {
    const uint32_t crc = detail::crc32(records->data(), records->size());
    if (crc != c.uncompressed_crc) {
      throw McapError(path_, at,
                      "chunk CRC " + hex32(crc) + " does not match the recorded " + hex32(c.uncompressed_crc) +
                          " (the chunk's data is corrupt)");
    }
  }
}

McapMessageView McapReader::message_at(const McapChunkIndex& chunk, const std::vector<uint8_t>& records,
                                       uint64_t offset_in_chunk) const {
  ByteReader r = ByteReader::in_chunk(records.data(), records.size(), &path_, chunk.chunk_start_offset);
  if (offset_in_chunk >= records.size()) r.fail("no record at +" + std::to_string(offset_in_chunk));
  r.take(static_cast<std::size_t>(offset_in_chunk), "records");
  const uint8_t op = r.u8();
  const uint64_t len = r.u64();
  if (op != static_cast<uint8_t>(Opcode::Message)) r.fail(opcode_name(op) + " record where a Message was expected");
  if (len > r.left()) r.fail("Message record of " + std::to_string(len) + " bytes runs past the chunk");
  ByteReader c = r.sub(static_cast<std::size_t>(len), "record");
  McapMessageView m = detail::parse_message(c);
  m.chunk_offset = chunk.chunk_start_offset;
  m.offset_in_chunk = offset_in_chunk;
  return m;
}

void McapReader::read_messages(const McapReadOptions& options,
                               const std::function<bool(const McapMessageView&)>& fn) const {
  for (const auto& chunk : chunks_) {
    if (chunk.message_end_time < options.start_time || chunk.message_start_time > options.end_time) continue;
    if (!options.channels.empty() && !chunk.message_index_offsets.empty()) {
      bool any = false;
      for (const auto& kv : chunk.message_index_offsets) any = any || options.channels.count(kv.first) > 0;
      if (!any) continue;  // the chunk's message indexes say none of the selected channels is in it
    }
    if (!read_chunk_messages(chunk, options, fn)) return;
  }
}

bool McapReader::read_chunk_messages(const McapChunkIndex& chunk, const McapReadOptions& options,
                                     const std::function<bool(const McapMessageView&)>& fn) const {
  std::vector<uint8_t> records;
  read_chunk(chunk, &records);
  ByteReader r = ByteReader::in_chunk(records.data(), records.size(), &path_, chunk.chunk_start_offset);
  while (r.left() > 0) {
    const std::size_t record_at = r.pos();
    const uint8_t op = r.u8();
    const uint64_t len = r.u64();
    if (len > r.left()) r.fail(opcode_name(op) + " record of " + std::to_string(len) + " bytes runs past the chunk");
    ByteReader c = r.sub(static_cast<std::size_t>(len), "record");
    if (op != static_cast<uint8_t>(Opcode::Message)) continue;
    McapMessageView m = detail::parse_message(c);
    if (m.log_time < options.start_time || m.log_time > options.end_time) continue;
    if (!options.channels.empty() && options.channels.count(m.channel_id) == 0) continue;
    m.chunk_offset = chunk.chunk_start_offset;
    m.offset_in_chunk = record_at;
    if (!fn(m)) return false;
  }
  return true;
}

}  // namespace kestrel::recording
