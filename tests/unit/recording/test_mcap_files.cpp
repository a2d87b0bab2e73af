// Writing and reading whole files: every compression, seeking with the chunk indexes, and every kind
// of bad input the issue lists (truncated, corrupt CRC, wrong magic, not MCAP, a full disk).
#include <gtest/gtest.h>
#include <sys/mount.h>
#include <unistd.h>

#include <cstring>
#include <filesystem>
#include <random>

#include "kestrel/recording/mcap_reader.hpp"
#include "kestrel/recording/mcap_recover.hpp"
#include "kestrel/recording/mcap_writer.hpp"
#include "test_files.hpp"

namespace kestrel::recording {
namespace {

struct Sent {
  uint16_t channel;
  uint64_t log_time;
  std::vector<uint8_t> data;
};

// 3 channels, `count` messages 1 ms apart, sizes from 1 byte to 20 KB, compressible and not.
std::vector<Sent> make_messages(int count, uint32_t seed = 1) {
  std::mt19937 rng(seed);
  std::vector<Sent> out;
  for (int i = 0; i < count; ++i) {
    Sent s;
    s.channel = static_cast<uint16_t>(1 + i % 3);
    s.log_time = 1'000'000'000ull + 1'000'000ull * static_cast<uint64_t>(i);
    const std::size_t size = 1 + rng() % (i % 7 == 0 ? 20000 : 300);
    s.data.resize(size);
    for (std::size_t k = 0; k < size; ++k) s.data[k] = static_cast<uint8_t>(i % 2 == 0 ? rng() : k / 16);
    out.push_back(std::move(s));
  }
  return out;
}

void write_messages(const std::string& path, const std::vector<Sent>& msgs, Compression c, uint64_t chunk_size) {
  McapWriterOptions o;
  o.compression = c;
  o.chunk_size = chunk_size;
  McapWriter w(path, o);
  const uint16_t s = w.add_schema("a/msg/B", "ros2msg", "uint8[] data\n");
  for (int i = 0; i < 3; ++i) w.add_channel(s, "/c" + std::to_string(i + 1), "cdr", {});
  uint32_t seq = 0;
  for (const auto& m : msgs) w.write(m.channel, seq++, m.log_time, m.log_time - 5, m.data.data(), m.data.size());
  w.close();
}

std::vector<Sent> read_all(const McapReader& r, const McapReadOptions& o = {}) {
  std::vector<Sent> out;
  r.read_messages(o, [&](const McapMessageView& m) {
    out.push_back({m.channel_id, m.log_time, std::vector<uint8_t>(m.data, m.data + m.size)});
    return true;
  });
  return out;
}

void expect_same(const std::vector<Sent>& a, const std::vector<Sent>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(a[i].channel, b[i].channel) << i;
    ASSERT_EQ(a[i].log_time, b[i].log_time) << i;
    ASSERT_EQ(a[i].data, b[i].data) << i;
  }
}

class EachCompression : public ::testing::TestWithParam<Compression> {};

TEST_P(EachCompression, WritesChunksWithIndexesAndReadsEveryMessageBack) {
  const std::string path = test::fresh_dir("roundtrip") + "/f.mcap";
  const auto msgs = make_messages(1500);
  write_messages(path, msgs, GetParam(), 64 * 1024);
  McapReader r(path);
  ASSERT_TRUE(r.indexed()) << r.summary_problem();
  EXPECT_EQ(r.statistics().message_count, msgs.size());
  EXPECT_EQ(r.statistics().channel_message_counts.at(1), 500u);
  EXPECT_EQ(r.statistics().message_start_time, msgs.front().log_time);
  EXPECT_EQ(r.statistics().message_end_time, msgs.back().log_time);
  EXPECT_GT(r.chunk_indexes().size(), 10u);
  EXPECT_EQ(r.chunk_indexes().size(), r.statistics().chunk_count);
  for (const auto& c : r.chunk_indexes()) EXPECT_EQ(c.compression, mcap_name(GetParam()));
  expect_same(read_all(r), msgs);
  const auto problems = r.verify();
  EXPECT_TRUE(problems.empty()) << problems.front();
}

INSTANTIATE_TEST_SUITE_P(Mcap, EachCompression, ::testing::Values(Compression::None, Compression::Zstd, Compression::Lz4),
                         [](const auto& info) { return std::string(info.param == Compression::None ? "none" : mcap_name(info.param)); });

// Offset of the n-th chunk (in file order).
uint64_t chunk_offset(const McapReader& r, std::size_t n) { return r.chunk_indexes().at(n).chunk_start_offset; }

// Spoils one byte of a chunk's (uncompressed) records: the CRC must catch it.
void corrupt_byte(const std::string& path, uint64_t at) {
  auto bytes = test::read_file(path);
  bytes.at(at) ^= 0x5a;
  test::write_file(path, bytes);
}

TEST(McapFiles, SeeksWithTheChunkIndexesInsteadOfReadingEarlierChunks) {
  const std::string path = test::fresh_dir("seek") + "/f.mcap";
  const auto msgs = make_messages(900);
  write_messages(path, msgs, Compression::None, 16 * 1024);
  uint64_t later = 0;
  {
    McapReader r(path);
    ASSERT_GT(r.chunk_indexes().size(), 6u);
    later = r.chunk_indexes()[5].message_start_time;
    // Ruin chunk 1: a reader that scanned from the start would fail on it.
    corrupt_byte(path, chunk_offset(r, 1) + r.chunk_indexes()[1].chunk_length - 3);
  }
  McapReader r(path);
  McapReadOptions o;
  o.start_time = later;
  const auto got = read_all(r, o);
  std::vector<Sent> want;
  for (const auto& m : msgs) {
    if (m.log_time >= later) want.push_back(m);
  }
  expect_same(got, want);
  EXPECT_THROW(read_all(r), McapError);  // from the start, the spoiled chunk is read and refused
}

TEST(McapFiles, ChunkWithBadCrcNamesTheFileAndTheChunkOffset) {
  const std::string path = test::fresh_dir("crc") + "/f.mcap";
  write_messages(path, make_messages(300), Compression::None, 8 * 1024);
  uint64_t at = 0;
  {
    McapReader r(path);
    at = chunk_offset(r, 2);
    corrupt_byte(path, at + r.chunk_indexes()[2].chunk_length - 1);
  }
  McapReader r(path);
  try {
    read_all(r);
    FAIL() << "a corrupt chunk was read";
  } catch (const McapError& e) {
    EXPECT_EQ(e.offset(), at);
    EXPECT_NE(std::string(e.what()).find(path + ": offset " + std::to_string(at) + ": chunk CRC"), std::string::npos)
        << e.what();
  }
  const auto problems = r.verify();
  ASSERT_FALSE(problems.empty());
  EXPECT_NE(problems.front().find("CRC"), std::string::npos) << problems.front();
}

TEST(McapFiles, CorruptZstdChunkIsAnErrorNotACrash) {
  const std::string path = test::fresh_dir("zstd_bad") + "/f.mcap";
  write_messages(path, make_messages(300), Compression::Zstd, 8 * 1024);
  uint64_t at = 0;
  {
    McapReader r(path);
    at = chunk_offset(r, 1);
    const auto& c = r.chunk_indexes()[1];
    for (uint64_t k = 0; k < 8; ++k) corrupt_byte(path, at + c.chunk_length - c.compressed_size + 4 + k);
  }
  McapReader r(path);
  try {
    read_all(r);
    FAIL() << "a corrupt chunk was read";
  } catch (const McapError& e) {
    EXPECT_EQ(e.offset(), at) << e.what();
  }
}

TEST(McapFiles, TruncatedFileIsScannedUpToItsLastCompleteChunk) {
  const std::string dir = test::fresh_dir("truncated");
  const std::string path = dir + "/f.mcap";
  const auto msgs = make_messages(600);
  write_messages(path, msgs, Compression::Zstd, 16 * 1024);
  uint64_t cut = 0;
  uint64_t kept_until = 0;  // log time of the last message of the last complete chunk
  {
    McapReader r(path);
    ASSERT_GT(r.chunk_indexes().size(), 4u);
    cut = chunk_offset(r, 3) + r.chunk_indexes()[3].chunk_length / 2;  // half of chunk 3 is on disk
    kept_until = r.chunk_indexes()[2].message_end_time;
  }
  std::filesystem::resize_file(path, cut);
  McapReader r(path);
  EXPECT_FALSE(r.indexed());
  EXPECT_NE(r.summary_problem().find("no MCAP magic at the end"), std::string::npos) << r.summary_problem();
  EXPECT_NE(r.damage().find("runs past the end of the file"), std::string::npos) << r.damage();
  EXPECT_LT(r.damage_offset(), cut);
  std::vector<Sent> want;
  for (const auto& m : msgs) {
    if (m.log_time <= kept_until) want.push_back(m);
  }
  expect_same(read_all(r), want);
  EXPECT_EQ(r.statistics().message_count, want.size());

  const RecoverResult rec = recover(path, dir + "/recovered.mcap", {});
  EXPECT_EQ(rec.messages, want.size());
  EXPECT_NE(rec.damage.find("offset " + std::to_string(r.damage_offset())), std::string::npos) << rec.damage;
  McapReader recovered(dir + "/recovered.mcap");
  EXPECT_TRUE(recovered.indexed()) << recovered.summary_problem();
  expect_same(read_all(recovered), want);
  EXPECT_TRUE(recovered.verify().empty());
}

TEST(McapFiles, CorruptSummaryFallsBackToScanning) {
  const std::string path = test::fresh_dir("summary") + "/f.mcap";
  const auto msgs = make_messages(200);
  write_messages(path, msgs, Compression::Lz4, 8 * 1024);
  const auto size = std::filesystem::file_size(path);
  corrupt_byte(path, size - 8 - 29 - 30);  // inside the summary offsets, covered by the summary CRC
  McapReader r(path);
  EXPECT_FALSE(r.indexed());
  EXPECT_NE(r.summary_problem().find("summary CRC"), std::string::npos) << r.summary_problem();
  EXPECT_TRUE(r.damage().empty()) << r.damage();  // the scan reached the Data End
  expect_same(read_all(r), msgs);
}

std::string error_of(const std::string& path) {
  try {
    McapReader r(path);
  } catch (const McapError& e) {
    return e.what();
  }
  return "";
}

TEST(McapFiles, NotMcapWrongMagicAndVersionAreRefusedWithTheOffset) {
  const std::string dir = test::fresh_dir("magic");
  test::write_file(dir + "/text.mcap", {'h', 'e', 'l', 'l', 'o', ' ', 'w', 'o', 'r', 'l', 'd', '\n'});
  EXPECT_EQ(error_of(dir + "/text.mcap"), dir + "/text.mcap: offset 0: not an MCAP file: it starts with 68 65 6c 6c 6f "
                                                  "20 77 6f (an MCAP file starts with 89 4d 43 41 50 30 0d 0a)");
  test::write_file(dir + "/empty.mcap", {});
  EXPECT_NE(error_of(dir + "/empty.mcap").find("offset 0: not an MCAP file: 0 bytes"), std::string::npos);

  write_messages(dir + "/good.mcap", make_messages(20), Compression::Zstd, 4096);
  auto bytes = test::read_file(dir + "/good.mcap");
  bytes[5] = '1';
  test::write_file(dir + "/v1.mcap", bytes);
  EXPECT_NE(error_of(dir + "/v1.mcap").find("offset 5: MCAP major version '1' is not supported"), std::string::npos);
  bytes[5] = '0';
  bytes[6] = '\n';
  test::write_file(dir + "/lf.mcap", bytes);
  EXPECT_NE(error_of(dir + "/lf.mcap").find("offset 6: wrong magic"), std::string::npos);
  bytes[6] = '\r';
  bytes[8] = 0x03;  // the first record is not a Header
  test::write_file(dir + "/noheader.mcap", bytes);
  EXPECT_NE(error_of(dir + "/noheader.mcap").find("offset 8: the first record is Schema (0x03), not a Header"),
            std::string::npos);
  EXPECT_NE(error_of(dir + "/missing.mcap").find("cannot open"), std::string::npos);
}

TEST(McapFiles, RefusesToOverwriteAnExistingFile) {
  const std::string path = test::fresh_dir("exists") + "/f.mcap";
  write_messages(path, make_messages(5), Compression::None, 4096);
  try {
    McapWriter w(path, {});
    FAIL();
  } catch (const McapError& e) {
    EXPECT_NE(std::string(e.what()).find("exists already"), std::string::npos);
  }
}

// A real full disk: a 1 MiB tmpfs (needs root to mount; skipped otherwise).
TEST(McapFiles, FullDiskFinishesTheFileAndSaysSo) {
  if (::geteuid() != 0) GTEST_SKIP() << "mounting a small tmpfs needs root";
  const std::string dir = test::fresh_dir("full");
  ASSERT_EQ(::mount("tmpfs", dir.c_str(), "tmpfs", 0, "size=1m"), 0) << std::strerror(errno);
  const std::string path = dir + "/f.mcap";
  McapWriterOptions o;
  o.compression = Compression::None;
  o.chunk_size = 32 * 1024;
  std::string error;
  uint64_t sent = 0;
  {
    McapWriter w(path, o);
    const uint16_t c = w.add_channel(w.add_schema("a/msg/B", "ros2msg", "uint8[] data\n"), "/c", "cdr", {});
    const std::vector<uint8_t> data(4000, 7);
    try {
      for (; sent < 100000; ++sent) w.write(c, 0, 1000 + sent, 1000 + sent, data.data(), data.size());
    } catch (const McapDiskFull& e) {
      error = e.what();
      EXPECT_GT(w.messages_lost(), 0u);
      EXPECT_TRUE(w.closed());
    }
  }
  EXPECT_NE(error.find(path + ": offset "), std::string::npos) << error;
  EXPECT_NE(error.find("disk full"), std::string::npos) << error;
  EXPECT_NE(error.find("the file is complete and readable"), std::string::npos) << error;
  {
    McapReader r(path);
    EXPECT_TRUE(r.indexed()) << r.summary_problem();
    EXPECT_TRUE(r.verify().empty());
    EXPECT_GT(r.statistics().message_count, 100u);
    EXPECT_LT(r.statistics().message_count, sent);
    EXPECT_EQ(read_all(r).size(), r.statistics().message_count);
  }
  EXPECT_EQ(::umount(dir.c_str()), 0);
}

}  // namespace
}  // namespace kestrel::recording
