#include "kestrel/recording/mcap_writer.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>

#include "compression.hpp"
#include "record_codec.hpp"

namespace kestrel::recording {

using detail::ByteWriter;

struct McapWriter::Impl {
  explicit Impl(const McapWriterOptions& o) : compressor(o.compression, o.zstd_level) {}
  detail::Compressor compressor;
  ByteWriter chunk;       // the open chunk's uncompressed records
  std::vector<uint8_t> compressed;
  ByteWriter scratch;
};

namespace {

bool is_disk_full(int err) { return err == ENOSPC || err == EDQUOT || err == EFBIG; }

// Writes at an explicit offset (pwrite), so a write cut short by a full disk leaves nothing that
// shifts the next one. Returns 0 or the errno of the failing write.
int write_all(int fd, const uint8_t* data, std::size_t size, uint64_t offset) {
  while (size > 0) {
    const ssize_t n = ::pwrite(fd, data, size, static_cast<off_t>(offset));
    if (n < 0) {
      if (errno == EINTR) continue;
      return errno;
    }
    data += n;
    size -= static_cast<std::size_t>(n);
    offset += static_cast<uint64_t>(n);
  }
  return 0;
}

}  // namespace

McapWriter::McapWriter(const std::string& path, const McapWriterOptions& options)
    : path_(path), options_(options), impl_(std::make_unique<Impl>(options)) {
  const std::filesystem::path parent = std::filesystem::path(path).parent_path();
  std::error_code ec;
  if (!parent.empty()) std::filesystem::create_directories(parent, ec);
  const int flags = O_WRONLY | O_CREAT | O_CLOEXEC | (options.overwrite ? O_TRUNC : O_EXCL);
  fd_ = ::open(path.c_str(), flags, 0644);
  if (fd_ < 0) {
    const int err = errno;
    throw McapError(path, err == EEXIST ? std::string("exists already (choose another name, or overwrite it)")
                                        : std::string("cannot create: ") + std::strerror(err));
  }
  ByteWriter& w = impl_->scratch;
  w.clear();
  w.bytes(kMcapMagic, sizeof(kMcapMagic));
  detail::write_header(w, {options.profile, options.library});
  put(w.data(), w.size(), true);
}

McapWriter::~McapWriter() {
  try {
    close();
  } catch (...) {
    // close() reports its errors to a caller that calls it; a destructor cannot.
  }
  if (fd_ >= 0) ::close(fd_);
}

uint64_t McapWriter::open_chunk_bytes() const { return impl_->chunk.size(); }

void McapWriter::put(const uint8_t* data, std::size_t size, bool data_section) {
  // While finishing, the summary goes into the room reserved before; a failure then is final.
  if (!finishing_ && !reserve_until(offset_ + size + (data_section ? summary_reserve() : 0))) {
    disk_full("reserving space");
  }
  const int err = write_all(fd_, data, size, offset_);
  if (err != 0) {
    if (is_disk_full(err) && !finishing_) disk_full("writing");
    throw McapError(path_, offset_, std::string("write failed: ") + std::strerror(err));
  }
  if (data_section) data_crc_ = detail::crc32_update(data_crc_, data, size);
  offset_ += size;
}

// What close() writes after the data section, generously: every summary record we hold, one more
// chunk index, and a margin for the statistics' channel map.
uint64_t McapWriter::summary_reserve() const {
  uint64_t chunk_index_bytes = 0;
  for (const auto& c : chunk_indexes_) chunk_index_bytes += 80 + c.compression.size() + 10 * c.message_index_offsets.size();
  chunk_index_bytes += 80 + 8 + 10 * (channels_.size() + 1);
  return detail::kDataEndRecordSize + schema_and_channel_bytes_ + chunk_index_bytes + 64 + 10 * channels_.size() +
         4 * detail::kSummaryOffsetRecordSize + detail::kFooterRecordSize + sizeof(kMcapMagic) + 4096;
}

// Makes sure the file system has blocks for everything up to `end` (KEEP_SIZE: the reserved
// blocks lie beyond the end of the file until writes reach them). Reserves a little ahead, so
// most chunks need no call. False when the disk is full.
bool McapWriter::reserve_until(uint64_t end) {
  if (!can_reserve_ || end <= reserved_end_) return true;
  const uint64_t from = std::max(reserved_end_, offset_);
  // A megabyte ahead when there is room, exactly what is needed when the disk is nearly full.
  for (const uint64_t to : {end + (1u << 20), end}) {
    if (::fallocate(fd_, FALLOC_FL_KEEP_SIZE, static_cast<off_t>(from), static_cast<off_t>(to - from)) == 0) {
      reserved_end_ = to;
      return true;
    }
    if (!is_disk_full(errno)) break;
  }
  if (is_disk_full(errno)) return false;
  can_reserve_ = false;  // a file system without fallocate: a full disk shows up as a failed write
  return true;
}

[[noreturn]] void McapWriter::disk_full(const std::string& while_doing) {
  const uint64_t at = offset_;
  lost_ += chunk_messages_;
  // Drop anything a failed write left half-written (its blocks may be what the summary needs),
  // then finish in the space reserved earlier. A failed truncate leaves bytes past offset_ that
  // the summary overwrites: finishing may still work, so it is not an error here.
  if (::ftruncate(fd_, static_cast<off_t>(offset_)) != 0) {
    // see above: not an error yet
  }
  std::string outcome;
  try {
    finish();
    outcome = "stopped; the file is complete and readable (" + std::to_string(stats_.message_count) +
              " messages, " + std::to_string(offset_) + " bytes)";
  } catch (const McapError& e) {
    outcome = std::string("stopped, but the summary could not be written (") + e.what() +
              "): `kestrel bag recover` reads the file up to its last chunk";
    ::close(fd_);
    fd_ = -1;
  }
  throw McapDiskFull(path_, at,
                     "disk full while " + while_doing + " (" + std::to_string(lost_) +
                         " messages of the open chunk not written); recording " + outcome);
}

uint16_t McapWriter::add_schema(const std::string& name, const std::string& encoding, const std::string& data) {
  if (closed()) throw McapError(path_, "add_schema after close");
  McapSchema s;
  s.id = static_cast<uint16_t>(schemas_.size() + 1);
  s.name = name;
  s.encoding = encoding;
  s.data = data;
  ByteWriter& w = impl_->scratch;
  w.clear();
  detail::write_schema(w, s);
  s.record_offset = offset_;
  schema_and_channel_bytes_ += w.size();
  schemas_.push_back(s);
  put(w.data(), w.size(), true);
  stats_.schema_count = static_cast<uint16_t>(schemas_.size());
  return s.id;
}

uint16_t McapWriter::add_channel(uint16_t schema_id, const std::string& topic, const std::string& message_encoding,
                                 const std::map<std::string, std::string>& metadata) {
  if (closed()) throw McapError(path_, "add_channel after close");
  McapChannel c;
  c.id = static_cast<uint16_t>(channels_.size() + 1);
  c.schema_id = schema_id;
  c.topic = topic;
  c.message_encoding = message_encoding;
  c.metadata = metadata;
  ByteWriter& w = impl_->scratch;
  w.clear();
  detail::write_channel(w, c);
  c.record_offset = offset_;
  schema_and_channel_bytes_ += w.size();
  channels_.push_back(c);
  put(w.data(), w.size(), true);
  stats_.channel_count = static_cast<uint32_t>(channels_.size());
  return c.id;
}

void McapWriter::write(uint16_t channel_id, uint32_t sequence, uint64_t log_time, uint64_t publish_time,
                       const uint8_t* data, std::size_t size) {
  if (closed()) throw McapError(path_, "write after close");
  if (channel_id == 0 || channel_id > channels_.size()) {
    throw McapError(path_, "a message on channel " + std::to_string(channel_id) + ", which was never added");
  }
  ByteWriter& chunk = impl_->chunk;
  if (chunk_messages_ == 0) {
    chunk_start_time_ = log_time;
    chunk_end_time_ = log_time;
  }
  chunk_index_entries_[channel_id].emplace_back(log_time, chunk.size());
  detail::write_message(chunk, channel_id, sequence, log_time, publish_time, data, size);
  chunk_start_time_ = std::min(chunk_start_time_, log_time);
  chunk_end_time_ = std::max(chunk_end_time_, log_time);
  ++chunk_messages_;
  if (chunk.size() >= options_.chunk_size) write_chunk();
}

void McapWriter::flush_chunk() {
  if (closed()) return;
  if (chunk_messages_ > 0) write_chunk();
}

void McapWriter::write_chunk() {
  ByteWriter& chunk = impl_->chunk;
  const uint32_t crc = detail::crc32(chunk.data(), chunk.size());
  impl_->compressor.compress(chunk.data(), chunk.size(), &impl_->compressed);
  const std::vector<uint8_t>& compressed = impl_->compressed;
  const std::string compression = mcap_name(options_.compression);

  ByteWriter& head = impl_->scratch;
  head.clear();
  detail::write_chunk_head(head, chunk_start_time_, chunk_end_time_, chunk.size(), crc, compression, compressed.size());
  const uint64_t head_size = head.size();
  ByteWriter indexes;
  McapChunkIndex index;
  index.message_start_time = chunk_start_time_;
  index.message_end_time = chunk_end_time_;
  index.chunk_start_offset = offset_;
  index.chunk_length = head_size + compressed.size();
  for (const auto& [channel, entries] : chunk_index_entries_) {
    index.message_index_offsets[channel] = offset_ + index.chunk_length + indexes.size();
    detail::write_message_index(indexes, channel, entries);
  }
  index.message_index_length = indexes.size();
  index.compression = compression;
  index.compressed_size = compressed.size();
  index.uncompressed_size = chunk.size();

  // One reservation for the chunk, its indexes and the summary after them: if it fails, nothing of
  // this chunk is on disk and the file can be finished in the room reserved before.
  if (!reserve_until(offset_ + index.chunk_length + indexes.size() + summary_reserve())) disk_full("reserving space");
  put(head.data(), head_size, true);
  put(compressed.data(), compressed.size(), true);
  put(indexes.data(), indexes.size(), true);

  for (const auto& [channel, entries] : chunk_index_entries_) stats_.channel_message_counts[channel] += entries.size();
  if (stats_.message_count == 0 || chunk_start_time_ < stats_.message_start_time) {
    stats_.message_start_time = chunk_start_time_;
  }
  stats_.message_end_time = std::max(stats_.message_end_time, chunk_end_time_);
  stats_.message_count += chunk_messages_;
  ++stats_.chunk_count;
  chunk_indexes_.push_back(std::move(index));
  chunk.clear();
  chunk_index_entries_.clear();
  chunk_messages_ = 0;
}

void McapWriter::close() {
  if (closed()) return;
  flush_chunk();
  finish();
}

// Data End, summary (grouped by opcode), summary offsets, footer, magic; then gives back the
// space reserved beyond the end and closes the file.
void McapWriter::finish() {
  finishing_ = true;
  ByteWriter w;
  detail::write_data_end(w, data_crc_);
  const uint64_t summary_start = offset_ + w.size();
  struct Group {
    Opcode op;
    uint64_t start, length;
  };
  std::vector<Group> groups;
  auto group = [&](Opcode op, auto&& body) {
    const uint64_t start = offset_ + w.size();
    body();
    const uint64_t length = offset_ + w.size() - start;
    if (length > 0) groups.push_back({op, start, length});
  };
  group(Opcode::Schema, [&] {
    for (const auto& s : schemas_) detail::write_schema(w, s);
  });
  group(Opcode::Channel, [&] {
    for (const auto& c : channels_) detail::write_channel(w, c);
  });
  group(Opcode::Statistics, [&] { detail::write_statistics(w, stats_); });
  group(Opcode::ChunkIndex, [&] {
    for (const auto& c : chunk_indexes_) detail::write_chunk_index(w, c);
  });
  const uint64_t summary_offset_start = offset_ + w.size();
  for (const auto& g : groups) detail::write_summary_offset(w, g.op, g.start, g.length);
  // The footer's CRC covers the summary through the footer's summary_offset_start field.
  const std::size_t crc_from = static_cast<std::size_t>(summary_start - offset_);
  ByteWriter footer;
  detail::write_footer(footer, summary_start, summary_offset_start, 0);
  uint32_t crc = detail::crc32(w.data() + crc_from, w.size() - crc_from);
  crc = detail::crc32_update(crc, footer.data(), footer.size() - 4);
  footer.buffer().resize(footer.size() - 4);
  footer.u32(crc);
  w.bytes(footer.data(), footer.size());
  w.bytes(kMcapMagic, sizeof(kMcapMagic));

  const uint64_t data_end_size = detail::kDataEndRecordSize;
  put(w.data(), data_end_size, true);
  put(w.data() + data_end_size, w.size() - data_end_size, false);
  if (reserved_end_ > offset_) {
    ::fallocate(fd_, FALLOC_FL_PUNCH_HOLE | FALLOC_FL_KEEP_SIZE, static_cast<off_t>(offset_),
                static_cast<off_t>(reserved_end_ - offset_));
  }
  if (::ftruncate(fd_, static_cast<off_t>(offset_)) != 0 || ::close(fd_) != 0) {
    const int err = errno;
    fd_ = -1;
    throw McapError(path_, offset_, std::string("cannot close: ") + std::strerror(err));
  }
  fd_ = -1;
}

}  // namespace kestrel::recording
