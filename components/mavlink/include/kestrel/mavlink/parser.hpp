// Streaming MAVLink parser: bytes in, in any chunks; CRC-checked frames out, in order.
//
// Malformed bytes never stop it and never throw: it looks for a start byte (0xFD v2, 0xFE v1),
// reads the header and checks the frame against its message's CRC_EXTRA. On a bad CRC, a v2
// header with unknown incompat flags, or a frame cut off by end_of_datagram(), only the start
// byte is dropped and the search resumes at the next byte, so a real frame hidden behind a false
// start is still found. v2 frames of ids messages.hpp doesn't know can't be checked: one is
// taken as a frame (counted, skipped whole) when a start byte or a datagram end follows its
// claimed end and no CRC-valid known frame starts inside it; otherwise its start byte is
// garbage. MAVLink 1 frames of known messages are decoded like v2 ones (Frame::version = 1);
// unknown v1 ids are garbage (a v1 header has no flags to tell a false start by). Signed frames
// are CRC-checked, counted as unsupported_signed and not returned: this library cannot verify
// signatures.
//
// Every byte pushed ends up in exactly one place: a returned frame, bytes_skipped (unknown or
// signed frames), bytes_dropped, or pending_bytes() while a frame is still incomplete.
// Not thread safe: one parser per link, used by one thread.
#pragma once

#include <cstddef>
#include <cstdint>
#include <deque>
#include <unordered_map>
#include <vector>

#include "kestrel/mavlink/frame.hpp"

namespace kestrel::mavlink {

struct ParserCounters {
  std::uint64_t bytes_received = 0;      // every byte pushed
  std::uint64_t frames_ok = 0;           // frames returned by next(), v1 and v2
  std::uint64_t frames_v1 = 0;           // of which MAVLink 1
  std::uint64_t bytes_dropped = 0;       // bytes outside any frame: garbage, false starts, corrupt frames
  std::uint64_t bad_crc = 0;             // candidates of a known message whose CRC did not match
  std::uint64_t bad_incompat_flags = 0;  // v2 start bytes followed by incompat flags other than "signed"
  std::uint64_t bad_length = 0;          // v1 candidates of a known message with a length it can't have
  std::uint64_t unknown_message = 0;     // v2 frames of message ids not in messages.hpp, skipped whole
  std::uint64_t unsupported_signed = 0;  // CRC-valid signed frames, skipped
  std::uint64_t bytes_skipped = 0;       // bytes of the unknown and signed frames skipped
  std::uint64_t incomplete = 0;          // candidates cut off by end_of_datagram()
  std::uint64_t frames_lost = 0;         // gaps in each (system, component)'s sequence numbers
};

class Parser {
 public:
  // Appends bytes; then call next() until it returns false.
  void push(const std::uint8_t* data, std::size_t size);
  // The bytes pushed so far end a datagram: no frame continues past them. Call it after each
  // UDP datagram from a sender that never splits frames across datagrams (PX4, mavlink-router),
  // so a truncated frame cannot hold back the next datagram's frames and an unknown message at
  // a datagram's end is recognised at once. Never call it for a serial byte stream.
  void end_of_datagram();
  // The next complete, CRC-valid frame; false when more bytes are needed.
  bool next(Frame& frame);

  const ParserCounters& counters() const { return counters_; }
  // Bytes held for a frame that is not complete yet.
  std::size_t pending_bytes() const { return buffer_.size() - head_; }

 private:
  void drop(std::size_t n);
  void consume_frame(std::size_t n, const std::uint8_t* frame_start);  // also tracks its sequence number
  void compact();

  std::vector<std::uint8_t> buffer_;
  std::size_t head_ = 0;              // first unread byte of buffer_
  std::uint64_t buffer_offset_ = 0;   // stream position of buffer_[0]
  std::deque<std::uint64_t> boundaries_;  // stream positions of datagram ends ahead of head_
  std::unordered_map<std::uint16_t, std::uint8_t> expected_sequence_;  // by sysid << 8 | compid
  ParserCounters counters_;
};

}  // namespace kestrel::mavlink
