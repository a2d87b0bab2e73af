// McapReader::verify(): reads every byte the summary points at and checks it against the summary.
#include <algorithm>
#include <cstdio>

#include "compression.hpp"
#include "kestrel/recording/mcap_reader.hpp"
#include "record_codec.hpp"

namespace kestrel::recording {

using detail::ByteReader;

namespace {

constexpr uint64_t kRecordHead = 9;

std::string at(uint64_t offset) { return "offset " + std::to_string(offset) + ": "; }

// The (log time, offset) entries of one Message Index record.
std::vector<std::pair<uint64_t, uint64_t>> parse_index_entries(ByteReader& r, uint16_t* channel) {
  *channel = r.u16();
  const uint32_t n = r.u32();
  if (n % 16 != 0) r.fail("message index entries of " + std::to_string(n) + " bytes (not a multiple of 16)");
  ByteReader e = r.sub(n, "message index entries");
  std::vector<std::pair<uint64_t, uint64_t>> out;
  while (e.left() > 0) {
    const uint64_t t = e.u64();
    out.emplace_back(t, e.u64());
  }
  return out;
}

}  // namespace

std::vector<std::string> McapReader::verify() const {
  std::vector<std::string> problems;
  if (!indexed()) problems.push_back(path_ + ": no usable summary: " + summary_problem_);
  if (!damage_.empty()) problems.push_back(path_ + ": " + at(damage_offset_) + damage_);
  for (const auto& p : scan_problems_) problems.push_back(p);
  std::map<uint16_t, uint64_t> counts;
  uint64_t total = 0;
  for (const auto& chunk : chunks_) {
    try {
      verify_chunk(chunk, &counts, &total, &problems);
    } catch (const McapError& e) {
      problems.push_back(e.what());
    }
  }
  if (indexed()) {
    if (total != stats_.message_count || counts != stats_.channel_message_counts) {
      problems.push_back(path_ + ": the statistics count " + std::to_string(stats_.message_count) +
                         " messages, the chunks hold " + std::to_string(total));
    }
    try {
      verify_data_section_crc(&problems);
    } catch (const McapError& e) {
      problems.push_back(e.what());
    }
  }
  return problems;
}

// One chunk: CRC, records, time range against its index, message indexes against its messages.
void McapReader::verify_chunk(const McapChunkIndex& chunk, std::map<uint16_t, uint64_t>* counts, uint64_t* total,
                              std::vector<std::string>* problems) const {
  std::vector<uint8_t> records, b;
  read_chunk(chunk, &records);
  std::map<uint16_t, std::vector<std::pair<uint64_t, uint64_t>>> seen;
  ByteReader r = ByteReader::in_chunk(records.data(), records.size(), &path_, chunk.chunk_start_offset);
  uint64_t first = UINT64_MAX, last = 0;
  while (r.left() > 0) {
    const std::size_t record_at = r.pos();
    const uint8_t op = r.u8();
    const uint64_t len = r.u64();
    if (len > r.left()) r.fail("a record of " + std::to_string(len) + " bytes runs past the chunk");
    ByteReader c = r.sub(static_cast<std::size_t>(len), "record");
    if (op != static_cast<uint8_t>(Opcode::Message)) continue;
    const McapMessageView m = detail::parse_message(c);
    if (channels_.count(m.channel_id) == 0) {
      problems->push_back(path_ + ": " + at(chunk.chunk_start_offset) + "a message on channel " +
                          std::to_string(m.channel_id) + ", which has no Channel record");
    }
    seen[m.channel_id].emplace_back(m.log_time, record_at);
    first = std::min(first, m.log_time);
    last = std::max(last, m.log_time);
    ++(*counts)[m.channel_id];
    ++*total;
  }
  if (!seen.empty() && (first != chunk.message_start_time || last != chunk.message_end_time)) {
    problems->push_back(path_ + ": " + at(chunk.chunk_start_offset) + "the chunk's messages span " +
                        std::to_string(first) + ".." + std::to_string(last) + " ns, its index says " +
                        std::to_string(chunk.message_start_time) + ".." + std::to_string(chunk.message_end_time));
  }
  for (const auto& [channel, offset] : chunk.message_index_offsets) {
    pread_exact(offset, kRecordHead, &b, "Message Index record");
    ByteReader h(b.data(), b.size(), &path_, offset);
    const uint8_t op = h.u8();
    const uint64_t len = h.u64();
    if (op != static_cast<uint8_t>(Opcode::MessageIndex)) {
      problems->push_back(path_ + ": " + at(offset) + "a chunk index points to a Message Index here, found opcode " +
                          std::to_string(op));
      continue;
    }
    pread_exact(offset + kRecordHead, len, &b, "Message Index record");
    ByteReader mr(b.data(), b.size(), &path_, offset + kRecordHead, "Message Index: ");
    uint16_t index_channel = 0;
    const auto entries = parse_index_entries(mr, &index_channel);
    if (index_channel != channel || entries != seen[channel]) {
      problems->push_back(path_ + ": " + at(offset) + "the message index of channel " + std::to_string(channel) +
                          " lists " + std::to_string(entries.size()) + " messages that differ from the chunk's " +
                          std::to_string(seen[channel].size()));
    }
  }
  if (chunk.message_index_offsets.empty()) return;
  for (const auto& [channel, list] : seen) {
    if (chunk.message_index_offsets.count(channel) == 0) {
      problems->push_back(path_ + ": " + at(chunk.chunk_start_offset) + "channel " + std::to_string(channel) +
                          " has messages in the chunk but no message index");
    }
  }
}

// The data section CRC (in the Data End just before the summary) covers everything from the magic on.
void McapReader::verify_data_section_crc(std::vector<std::string>* problems) const {
  std::vector<uint8_t> b;
  const uint64_t data_end = summary_start_ - detail::kDataEndRecordSize;
  pread_exact(data_end, detail::kDataEndRecordSize, &b, "Data End record");
  ByteReader d(b.data(), b.size(), &path_, data_end, "Data End: ");
  if (d.u8() != static_cast<uint8_t>(Opcode::DataEnd) || d.u64() != 4) {
    problems->push_back(path_ + ": " + at(data_end) + "no Data End record just before the summary");
    return;
  }
  const uint32_t want = d.u32();
  if (want == 0) return;  // the writer did not compute one
  uint32_t crc = 0;
  for (uint64_t pos = 0; pos < data_end;) {
    const std::size_t n = static_cast<std::size_t>(std::min<uint64_t>(data_end - pos, 8u << 20));
    pread_exact(pos, n, &b, "data section");
    crc = detail::crc32_update(crc, b.data(), n);
    pos += n;
  }
  if (crc != want) {
    char text[96];
    std::snprintf(text, sizeof(text), "data section CRC 0x%08x does not match the Data End's 0x%08x", crc, want);
    problems->push_back(path_ + ": " + at(data_end) + text);
  }
}

}  // namespace kestrel::recording
