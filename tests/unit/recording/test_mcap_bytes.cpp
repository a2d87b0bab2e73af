// The exact bytes of a tiny file, worked out by hand from the MCAP specification, field by field:
// one schema, one channel, one message in one uncompressed chunk, its message index, the data end,
// the summary (schema, channel, statistics, chunk index), four summary offsets and the footer.
#include <gtest/gtest.h>

#include "kestrel/recording/mcap_reader.hpp"
#include "kestrel/recording/mcap_writer.hpp"
#include "test_files.hpp"

namespace kestrel::recording {
namespace {

using test::Bytes;

const std::string kMagic = std::string("\x89MCAP0\r\n", 8);
const std::vector<uint8_t> kPayload = {0x00, 0x01, 0x00, 0x00, 0x2a};  // CDR little endian, int8 42

// The file the writer must produce, built from the specification's tables.
std::vector<uint8_t> expected_tiny_file() {
  Bytes f;
  f.raw(kMagic);
  // 8: Header (op 0x01): profile "ros2", library "t" -> 13 bytes of content.
  f.u8(0x01).u64(13).str("ros2").str("t");
  EXPECT_EQ(f.size(), 30u);
  // 30: Schema (0x03): id 1, name, encoding, data (uint32-prefixed) -> 2 + 11 + 11 + 11 = 35.
  Bytes schema;
  schema.u8(0x03).u64(35).u16(1).str("a/msg/B").str("ros2msg").str("int8 x\n");
  f.raw(schema.b);
  // 74: Channel (0x04): id 1, schema 1, topic, encoding, metadata map {k: v} (4 + 1 + 4 + 1 bytes).
  Bytes channel;
  channel.u8(0x04).u64(31).u16(1).u16(1).str("/t").str("cdr").u32(10).str("k").str("v");
  f.raw(channel.b);
  EXPECT_EQ(f.size(), 114u);
  // The chunk's records: one Message (0x05): channel 1, sequence 7, log 100, publish 90, 5 bytes.
  Bytes records;
  records.u8(0x05).u64(27).u16(1).u32(7).u64(100).u64(90).raw(kPayload);
  EXPECT_EQ(records.size(), 36u);
  const uint32_t records_crc = test::bitwise_crc32(records.b.data(), records.size());
  // 114: Chunk (0x06): start 100, end 100, uncompressed size 36, CRC, compression "", records.
  f.u8(0x06).u64(8 + 8 + 8 + 4 + 4 + 8 + 36).u64(100).u64(100).u64(36).u32(records_crc).str("").u64(36).raw(records.b);
  EXPECT_EQ(f.size(), 199u);
  // 199: Message Index (0x07): channel 1, entries (log time 100, offset 0 in the records).
  f.u8(0x07).u64(22).u16(1).u32(16).u64(100).u64(0);
  EXPECT_EQ(f.size(), 230u);
  // 230: Data End (0x0F): CRC of every byte before it.
  const uint32_t data_crc = test::bitwise_crc32(f.b.data(), f.size());
  f.u8(0x0F).u64(4).u32(data_crc);
  const uint64_t summary_start = f.size();
  EXPECT_EQ(summary_start, 243u);
  f.raw(schema.b);   // 243
  f.raw(channel.b);  // 287
  // 327: Statistics (0x0B): 1 message, 1 schema, 1 channel, 0 attachments, 0 metadata, 1 chunk,
  // start 100, end 100, channel counts {1: 1}.
  f.u8(0x0B).u64(56).u64(1).u16(1).u32(1).u32(0).u32(0).u32(1).u64(100).u64(100).u32(10).u16(1).u64(1);
  // 392: Chunk Index (0x08): times, chunk at 114 (85 bytes), message index offsets {1: 199},
  // message index length 31, compression "", compressed and uncompressed size 36.
  f.u8(0x08).u64(74).u64(100).u64(100).u64(114).u64(85).u32(10).u16(1).u64(199).u64(31).str("").u64(36).u64(36);
  EXPECT_EQ(f.size(), 475u);
  // 475: Summary Offsets (0x0E), one per group: opcode, start, length.
  f.u8(0x0E).u64(17).u8(0x03).u64(243).u64(44);
  f.u8(0x0E).u64(17).u8(0x04).u64(287).u64(40);
  f.u8(0x0E).u64(17).u8(0x0B).u64(327).u64(65);
  f.u8(0x0E).u64(17).u8(0x08).u64(392).u64(83);
  // 579: Footer (0x02): summary start, summary offset start, CRC from the summary start through
  // the footer's summary_offset_start field.
  f.u8(0x02).u64(20).u64(summary_start).u64(475);
  const uint32_t summary_crc = test::bitwise_crc32(f.b.data() + summary_start, f.size() - summary_start);
  f.u32(summary_crc);
  f.raw(kMagic);
  EXPECT_EQ(f.size(), 616u);
  return f.b;
}

TEST(McapBytes, TinyFileIsExactlyWhatTheSpecificationGives) {
  const std::string path = test::fresh_dir("bytes") + "/tiny.mcap";
  McapWriterOptions o;
  o.library = "t";
  o.compression = Compression::None;
  {
    McapWriter w(path, o);
    const uint16_t s = w.add_schema("a/msg/B", "ros2msg", "int8 x\n");
    const uint16_t c = w.add_channel(s, "/t", "cdr", {{"k", "v"}});
    w.write(c, 7, 100, 90, kPayload.data(), kPayload.size());
    w.close();
  }
  const std::vector<uint8_t> want = expected_tiny_file();
  const std::vector<uint8_t> got = test::read_file(path);
  ASSERT_EQ(got.size(), want.size());
  for (std::size_t i = 0; i < want.size(); ++i) {
    ASSERT_EQ(static_cast<int>(got[i]), static_cast<int>(want[i])) << "first difference at byte " << i;
  }
}

TEST(McapBytes, ReaderReadsTheHandWrittenFile) {
  const std::string path = test::fresh_dir("bytes_read") + "/tiny.mcap";
  test::write_file(path, expected_tiny_file());
  McapReader r(path);
  EXPECT_TRUE(r.indexed()) << r.summary_problem();
  EXPECT_EQ(r.header().profile, "ros2");
  ASSERT_EQ(r.schemas().size(), 1u);
  EXPECT_EQ(r.schemas().at(1).data, "int8 x\n");
  ASSERT_EQ(r.channels().size(), 1u);
  EXPECT_EQ(r.channels().at(1).metadata.at("k"), "v");
  EXPECT_EQ(r.statistics().message_count, 1u);
  int n = 0;
  r.read_messages({}, [&](const McapMessageView& m) {
    EXPECT_EQ(m.sequence, 7u);
    EXPECT_EQ(m.log_time, 100u);
    EXPECT_EQ(m.publish_time, 90u);
    EXPECT_EQ(std::vector<uint8_t>(m.data, m.data + m.size), kPayload);
    EXPECT_EQ(m.chunk_offset, 114u);
    ++n;
    return true;
  });
  EXPECT_EQ(n, 1);
  EXPECT_TRUE(r.verify().empty());
}

}  // namespace
}  // namespace kestrel::recording
