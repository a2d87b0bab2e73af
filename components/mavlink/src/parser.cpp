#include "kestrel/mavlink/parser.hpp"

#include <algorithm>
#include <cstring>

#include "kestrel/mavlink/crc.hpp"
#include "kestrel/mavlink/messages.hpp"

namespace kestrel::mavlink {
namespace {

bool is_start_byte(std::uint8_t b) { return b == kStxV2 || b == kStxV1; }

// Below this many consumed bytes the buffer is not worth shifting.
constexpr std::size_t kCompactThreshold = 4096;

std::uint32_t message_id_of(const std::uint8_t* p) {
  return p[0] == kStxV2 ? static_cast<std::uint32_t>(p[7] | p[8] << 8 | p[9] << 16) : p[5];
}

std::uint8_t sequence_of(const std::uint8_t* p) { return p[0] == kStxV2 ? p[4] : p[2]; }

enum class Action { kWait, kDropStart, kSkipFrame, kDeliver };

struct Verdict {
  Action action;
  std::uint64_t ParserCounters::*counter = nullptr;  // counted when set
  std::size_t frame_length = 0;                        // for kSkipFrame, kDeliver
};

enum class Check { kValid, kNeedMore, kCutOff, kBadIncompat, kBadLength, kBadCrc, kUnknownId };

struct Candidate {
  Check check;
  std::size_t frame_length = 0;
  bool is_signed = false;
};

// The candidate frame at p (p[0] is a start byte), given `usable` bytes for it; when `bounded`
// a datagram ends after them, so no more will come.
Candidate check_candidate(const std::uint8_t* p, std::size_t usable, bool bounded) {
  const Check short_of_bytes = bounded ? Check::kCutOff : Check::kNeedMore;
  const bool v2 = p[0] == kStxV2;
  if (v2) {
    if (usable < 3) return {short_of_bytes};
    // The spec says discard frames with flags we don't understand; mostly these are not frames.
    if ((p[2] & ~kIncompatFlagSigned) != 0) return {Check::kBadIncompat};
  }
  const std::size_t header_length = v2 ? kHeaderLengthV2 : kHeaderLengthV1;
  if (usable < header_length) return {short_of_bytes};
  const bool is_signed = v2 && (p[2] & kIncompatFlagSigned) != 0;
  const std::size_t frame_length = header_length + p[1] + kChecksumLength + (is_signed ? kSignatureLength : 0);
  const MessageInfo* info = find_message_info(message_id_of(p));
  if (info == nullptr) return {Check::kUnknownId, frame_length, is_signed};
  // A v1 payload is never truncated: it has the base fields, or (from some senders) the
  // extensions too. Checking this before waiting for the whole frame keeps a false v1 start in
  // garbage (its one-byte id is known with odds 13/256) from holding the stream up or, once in
  // 65536 times, passing the CRC.
  if (!v2 && (p[1] < info->base_length || p[1] > info->length)) return {Check::kBadLength};
  if (usable < frame_length) return {short_of_bytes, frame_length, is_signed};
  const std::size_t crc_offset = header_length + p[1];
  const std::uint16_t crc = crc_accumulate(info->crc_extra, crc16_mcrf4xx(p + 1, crc_offset - 1));
  if (crc != static_cast<std::uint16_t>(p[crc_offset] | p[crc_offset + 1] << 8)) return {Check::kBadCrc};
  return {Check::kValid, frame_length, is_signed};
}

// A frame of an unknown id can't be checked, so its length is believed only when
//  - it is v2 (a v1 header has no flags to tell false starts by, and v1 is only expected for
//    messages we know, such as HEARTBEAT),
//  - a start byte follows its end, or a datagram ends there, and
//  - no CRC-valid frame of a known message starts inside it (a false start in garbage must not
//    swallow the real frames behind it).
// Otherwise its start byte is garbage.
Verdict examine_unknown(const std::uint8_t* p, std::size_t usable, bool bounded, const Candidate& c) {
  const Verdict skip{Action::kSkipFrame, &ParserCounters::unknown_message, c.frame_length};
  if (p[0] != kStxV2) return {Action::kDropStart};
  const std::size_t length = c.frame_length;
  if (usable > length) {
    if (!is_start_byte(p[length])) return {Action::kDropStart};
  } else if (usable < length || !bounded) {
    if (bounded) return {Action::kDropStart, &ParserCounters::incomplete};
    return {Action::kWait};
  }
  for (std::size_t i = 1; i < length; ++i) {
    if (!is_start_byte(p[i])) continue;
    const Check inner = check_candidate(p + i, usable - i, bounded).check;
    if (inner == Check::kValid) return {Action::kDropStart};
    if (inner == Check::kNeedMore) return {Action::kWait};
  }
  return skip;
}

Verdict examine(const std::uint8_t* p, std::size_t usable, bool bounded) {
  const Candidate c = check_candidate(p, usable, bounded);
  switch (c.check) {
    case Check::kNeedMore:
      return {Action::kWait};
    case Check::kCutOff:
      return {Action::kDropStart, &ParserCounters::incomplete};
    case Check::kBadIncompat:
      return {Action::kDropStart, &ParserCounters::bad_incompat_flags};
    case Check::kBadLength:
      return {Action::kDropStart, &ParserCounters::bad_length};
    case Check::kBadCrc:
      return {Action::kDropStart, &ParserCounters::bad_crc};
    case Check::kUnknownId:
      return examine_unknown(p, usable, bounded, c);
    case Check::kValid:
      break;
  }
  if (c.is_signed) return {Action::kSkipFrame, &ParserCounters::unsupported_signed, c.frame_length};
  return {Action::kDeliver, &ParserCounters::frames_ok, c.frame_length};
}

}  // namespace

void Parser::push(const std::uint8_t* data, std::size_t size) {
  compact();
  buffer_.insert(buffer_.end(), data, data + size);
  counters_.bytes_received += size;
}

void Parser::end_of_datagram() {
  const std::uint64_t end = buffer_offset_ + buffer_.size();
  if (end > buffer_offset_ + head_ && (boundaries_.empty() || boundaries_.back() < end)) boundaries_.push_back(end);
}

void Parser::drop(std::size_t n) {
  head_ += n;
  counters_.bytes_dropped += n;
}

void Parser::consume_frame(std::size_t n, const std::uint8_t* p) {
  const bool v2 = p[0] == kStxV2;
  const std::uint8_t seq = sequence_of(p);
  const std::uint16_t key = static_cast<std::uint16_t>((v2 ? p[5] : p[3]) << 8 | (v2 ? p[6] : p[4]));
  head_ += n;
  const auto [it, first] = expected_sequence_.try_emplace(key, static_cast<std::uint8_t>(seq + 1));
  if (!first) {
    // A gap of more than half the sequence space is a duplicate, a reordering or a restart
    // rather than 200 lost frames: resynchronise without counting it.
    const std::uint8_t gap = static_cast<std::uint8_t>(seq - it->second);
    if (gap < 128) counters_.frames_lost += gap;
    it->second = static_cast<std::uint8_t>(seq + 1);
  }
}

void Parser::compact() {
  if (head_ == 0) return;
  if (head_ < buffer_.size() && head_ < kCompactThreshold) return;
  buffer_.erase(buffer_.begin(), buffer_.begin() + static_cast<std::ptrdiff_t>(head_));
  buffer_offset_ += head_;
  head_ = 0;
}

bool Parser::next(Frame& frame) {
  for (;;) {
    // Garbage up to the next start byte.
    const auto begin = buffer_.begin() + static_cast<std::ptrdiff_t>(head_);
    const auto start = std::find_if(begin, buffer_.end(), is_start_byte);
    drop(static_cast<std::size_t>(start - begin));
    const std::uint64_t position = buffer_offset_ + head_;
    while (!boundaries_.empty() && boundaries_.front() <= position) boundaries_.pop_front();
    if (head_ == buffer_.size()) return false;

    const std::uint8_t* p = buffer_.data() + head_;
    const std::size_t available = buffer_.size() - head_;
    // A datagram end ahead caps what this candidate may use: nothing beyond it completes it.
    const bool bounded = !boundaries_.empty() && boundaries_.front() - position <= available;
    const std::size_t usable = bounded ? static_cast<std::size_t>(boundaries_.front() - position) : available;
    const Verdict verdict = examine(p, usable, bounded);
    if (verdict.counter != nullptr) ++(counters_.*verdict.counter);
    switch (verdict.action) {
      case Action::kWait:
        return false;
      case Action::kDropStart:
        drop(1);
        continue;
      case Action::kSkipFrame:
        counters_.bytes_skipped += verdict.frame_length;
        consume_frame(verdict.frame_length, p);
        continue;
      case Action::kDeliver:
        break;
    }
    const bool v2 = p[0] == kStxV2;
    const std::size_t header_length = v2 ? kHeaderLengthV2 : kHeaderLengthV1;
    frame.version = v2 ? 2 : 1;
    frame.incompat_flags = v2 ? p[2] : 0;
    frame.compat_flags = v2 ? p[3] : 0;
    frame.sequence = sequence_of(p);
    frame.system_id = v2 ? p[5] : p[3];
    frame.component_id = v2 ? p[6] : p[4];
    frame.message_id = message_id_of(p);
    frame.payload_length = p[1];
    std::memcpy(frame.payload.data(), p + header_length, frame.payload_length);
    std::fill(frame.payload.begin() + frame.payload_length, frame.payload.end(), 0);
    if (!v2) ++counters_.frames_v1;
    consume_frame(verdict.frame_length, p);
    return true;
  }
}

}  // namespace kestrel::mavlink
