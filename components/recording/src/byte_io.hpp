// Little-endian serialisation of MCAP fields (internal). ByteWriter appends to a buffer;
// ByteReader reads with bounds checks, so malformed input becomes an McapError naming the file
// and the byte offset of the field that does not fit, never a read past the end.
#pragma once

#include <cstdint>
#include <cstring>
#include <map>
#include <string>
#include <vector>

#include "kestrel/recording/mcap_types.hpp"

namespace kestrel::recording::detail {

class ByteWriter {
 public:
  void u8(uint8_t v) { buf_.push_back(v); }
  void u16(uint16_t v) { le(v, 2); }
  void u32(uint32_t v) { le(v, 4); }
  void u64(uint64_t v) { le(v, 8); }
  void bytes(const void* p, std::size_t n) {
    const auto* b = static_cast<const uint8_t*>(p);
    buf_.insert(buf_.end(), b, b + n);
  }
  void str(const std::string& s) {
    u32(static_cast<uint32_t>(s.size()));
    bytes(s.data(), s.size());
  }
  void string_map(const std::map<std::string, std::string>& m);
  void u16_u64_map(const std::map<uint16_t, uint64_t>& m);
  // Overwrites 8 bytes at pos (a length known only after what follows was written).
  void patch_u64(std::size_t pos, uint64_t v) {
    for (int i = 0; i < 8; ++i) buf_[pos + i] = static_cast<uint8_t>(v >> (8 * i));
  }
  std::size_t size() const { return buf_.size(); }
  const uint8_t* data() const { return buf_.data(); }
  std::vector<uint8_t>& buffer() { return buf_; }
  void clear() { buf_.clear(); }

 private:
  void le(uint64_t v, int n) {
    for (int i = 0; i < n; ++i) buf_.push_back(static_cast<uint8_t>(v >> (8 * i)));
  }
  std::vector<uint8_t> buf_;
};

class ByteReader {
 public:
  // base: the file offset of p[0], for messages ("<file>: offset <base + pos>: ...").
  ByteReader(const uint8_t* p, std::size_t size, const std::string* file, uint64_t base, const char* where = "")
      : p_(p), size_(size), file_(file), base_(base), where_(where) {}
  // Inside a chunk's uncompressed records: messages name the chunk's file offset and the position
  // within the records ("offset <chunk>: in the chunk's records at +<pos>: ...").
  static ByteReader in_chunk(const uint8_t* p, std::size_t size, const std::string* file, uint64_t chunk_offset) {
    ByteReader r(p, size, file, 0);
    r.chunk_offset_ = chunk_offset;
    r.in_chunk_ = true;
    return r;
  }
  // A reader over the next n bytes (one record's content), positioned like this one.
  ByteReader sub(std::size_t n, const char* what) {
    const std::size_t at = pos_;
    const uint8_t* q = take(n, what);
    ByteReader r(q, n, file_, base_ + at, where_);
    r.chunk_offset_ = chunk_offset_;
    r.in_chunk_ = in_chunk_;
    return r;
  }

  uint8_t u8() { return static_cast<uint8_t>(le(1, "uint8")); }
  uint16_t u16() { return static_cast<uint16_t>(le(2, "uint16")); }
  uint32_t u32() { return static_cast<uint32_t>(le(4, "uint32")); }
  uint64_t u64() { return le(8, "uint64"); }
  std::string str() {
    uint32_t n = u32();
    need(n, "string");
    std::string s(reinterpret_cast<const char*>(p_ + pos_), n);
    pos_ += n;
    return s;
  }
  const uint8_t* take(std::size_t n, const char* what) {
    need(n, what);
    const uint8_t* at = p_ + pos_;
    pos_ += n;
    return at;
  }
  std::map<std::string, std::string> string_map();
  std::map<uint16_t, uint64_t> u16_u64_map();

  std::size_t pos() const { return pos_; }
  std::size_t left() const { return size_ - pos_; }
  uint64_t offset() const { return base_ + pos_; }  // in a chunk: the position within its records
  [[noreturn]] void fail(const std::string& what) const;

 private:
  void need(std::size_t n, const char* what) const {
    if (n > size_ - pos_) {
      fail(std::string(what) + " of " + std::to_string(n) + " bytes runs past the end of its record (" +
           std::to_string(size_ - pos_) + " bytes left)");
    }
  }
  uint64_t le(int n, const char* what) {
    need(static_cast<std::size_t>(n), what);
    uint64_t v = 0;
    for (int i = 0; i < n; ++i) v |= static_cast<uint64_t>(p_[pos_ + i]) << (8 * i);
    pos_ += static_cast<std::size_t>(n);
    return v;
  }
  const uint8_t* p_;
  std::size_t size_;
  std::size_t pos_ = 0;
  const std::string* file_;
  uint64_t base_;
  const char* where_;
  uint64_t chunk_offset_ = 0;
  bool in_chunk_ = false;
};

}  // namespace kestrel::recording::detail
