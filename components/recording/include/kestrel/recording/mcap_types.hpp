// The records of an MCAP file (https://mcap.dev/spec, format version 0) that Kestrel writes and
// reads, and the error every reader and writer problem becomes. Plain structs: no I/O here.
//
// A file is  <magic><Header><data section: Schema, Channel, Chunk + Message Index ..., Data End>
//            <summary: Schema, Channel, Statistics, Chunk Index><Summary Offset ...><Footer><magic>
// with every integer little endian and every time an integer of nanoseconds since the Unix epoch.
#pragma once

#include <cstdint>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace kestrel::recording {

// "\x89MCAP0\r\n": the first and last 8 bytes of every MCAP file ('0' is the major version).
inline constexpr char kMcapMagic[8] = {'\x89', 'M', 'C', 'A', 'P', '0', '\r', '\n'};

enum class Opcode : uint8_t {
  Header = 0x01,
  Footer = 0x02,
  Schema = 0x03,
  Channel = 0x04,
  Message = 0x05,
  Chunk = 0x06,
  MessageIndex = 0x07,
  ChunkIndex = 0x08,
  Attachment = 0x09,
  AttachmentIndex = 0x0A,
  Statistics = 0x0B,
  Metadata = 0x0C,
  MetadataIndex = 0x0D,
  SummaryOffset = 0x0E,
  DataEnd = 0x0F,
};
const char* to_string(Opcode op);

enum class Compression { None, Zstd, Lz4 };
// The chunk's compression field: "", "zstd", "lz4".
const char* mcap_name(Compression c);
// "none" / "" / "zstd" / "lz4"; false if unknown.
bool parse_compression(const std::string& name, Compression* out);

struct McapHeader {
  std::string profile;  // "ros2"
  std::string library;  // who wrote the file
};

struct McapSchema {
  uint16_t id = 0;
  std::string name;      // "sensor_msgs/msg/Image"
  std::string encoding;  // "ros2msg", "ros2idl", ...
  std::string data;      // the schema text
  uint64_t record_offset = 0;  // where the reader found it (for error messages)
};

struct McapChannel {
  uint16_t id = 0;
  uint16_t schema_id = 0;
  std::string topic;             // "/uav1/vehicle/odometry"
  std::string message_encoding;  // "cdr"
  std::map<std::string, std::string> metadata;
  uint64_t record_offset = 0;
};

struct McapChunkIndex {
  uint64_t message_start_time = 0;
  uint64_t message_end_time = 0;
  uint64_t chunk_start_offset = 0;  // of the Chunk record (its opcode)
  uint64_t chunk_length = 0;        // of the whole record
  std::map<uint16_t, uint64_t> message_index_offsets;
  uint64_t message_index_length = 0;
  std::string compression;
  uint64_t compressed_size = 0;
  uint64_t uncompressed_size = 0;
};

struct McapStatistics {
  uint64_t message_count = 0;
  uint16_t schema_count = 0;
  uint32_t channel_count = 0;
  uint32_t attachment_count = 0;
  uint32_t metadata_count = 0;
  uint32_t chunk_count = 0;
  uint64_t message_start_time = 0;
  uint64_t message_end_time = 0;
  std::map<uint16_t, uint64_t> channel_message_counts;
};

// One message as read: data points into the reader's chunk buffer, valid during the callback.
struct McapMessageView {
  uint16_t channel_id = 0;
  uint32_t sequence = 0;
  uint64_t log_time = 0;
  uint64_t publish_time = 0;
  const uint8_t* data = nullptr;
  std::size_t size = 0;
  uint64_t chunk_offset = 0;     // the chunk record holding it (0: not in a chunk)
  uint64_t offset_in_chunk = 0;  // the message record within the uncompressed chunk
};

// Every problem with a file: "<file>: offset <N>: <what>" (offset in bytes from the file's start;
// inside a chunk, the chunk's offset and the position within its uncompressed records).
class McapError : public std::runtime_error {
 public:
  McapError(const std::string& file, uint64_t offset, const std::string& what);
  McapError(const std::string& file, const std::string& what);  // no offset applies (cannot open)
  const std::string& file() const { return file_; }
  uint64_t offset() const { return offset_; }
  bool has_offset() const { return has_offset_; }

 private:
  std::string file_;
  uint64_t offset_ = 0;
  bool has_offset_ = false;
};

// The disk filled up: the file was finished without the messages that did not fit.
class McapDiskFull : public McapError {
 public:
  using McapError::McapError;
};

}  // namespace kestrel::recording
