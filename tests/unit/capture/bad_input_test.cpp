// Bad input for the replay (capture issue, "Bad input"): a missing folder or index stops start-up
// with one line naming it; a bad frame (missing, corrupt, truncated, wrong depth or size) or a bad
// index line is skipped, counted and named, and the rest plays.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>

#include "kestrel/capture/depth_png.hpp"
#include "kestrel/capture/replay_backend.hpp"
#include "test_support.hpp"

namespace kestrel::capture {
namespace {

using test::CollectingSink;
using test::FakeWaiter;
using test::ScratchDir;
using test::write_png16;
using test::write_text;

constexpr int kW = 64, kH = 48;

std::vector<uint16_t> ramp(int w, int h, uint16_t base) {
  std::vector<uint16_t> v(static_cast<std::size_t>(w) * h);
  for (std::size_t i = 0; i < v.size(); ++i) v[i] = static_cast<uint16_t>(base + 5 * (i % 1000));
  return v;
}

std::string replay_error(const ReplayConfig& c) {
  try {
    ReplayBackend b(c, std::make_unique<FakeWaiter>());
  } catch (const ReplayError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(ReplayBadInput, MissingFolderOrIndexNamesIt) {
  ScratchDir dir;
  EXPECT_EQ(replay_error(test::replay_config(dir / "nope", kW, kH)), "replay folder '" + dir / "nope" + "' does not exist");
  write_text(dir / "file", "x");
  EXPECT_EQ(replay_error(test::replay_config(dir / "file", kW, kH)), "replay folder '" + dir / "file" + "' is not a folder");
  EXPECT_EQ(replay_error(test::replay_config(dir.path(), kW, kH)),
            "replay folder '" + dir.path() + "' holds neither depth.txt (TUM layout) nor kestrel_depth.yaml (a Kestrel recording)");
  ReplayConfig tum = test::replay_config(dir.path(), kW, kH);
  tum.format = ReplayFormat::kTum;
  EXPECT_EQ(replay_error(tum), dir / "depth.txt" + ": cannot open");
  ReplayConfig kestrel = test::replay_config(dir.path(), kW, kH);
  kestrel.format = ReplayFormat::kKestrel;
  EXPECT_EQ(replay_error(kestrel), dir / "kestrel_depth.yaml" + ": missing (not a Kestrel recording)");
}

TEST(ReplayBadInput, IndexWithoutUsableLinesNamesTheFirstProblem) {
  ScratchDir dir;
  write_text(dir / "depth.txt", "# only junk\nhello world\n");
  const std::string e = replay_error(test::replay_config(dir.path(), kW, kH));
  EXPECT_NE(e.find(dir / "depth.txt" + ": no usable frame line (1 lines skipped; first: " + dir / "depth.txt" +
                   ":2: cannot parse 'hello world'"),
            std::string::npos)
      << e;
}

TEST(ReplayBadInput, OdometryAskedForButNoGroundtruth) {
  ScratchDir dir;
  std::filesystem::create_directories(dir / "depth");
  write_png16(dir / "depth/1.png", kW, kH, ramp(kW, kH, 5000));
  write_text(dir / "depth.txt", "1.0 depth/1.png\n");
  ReplayConfig c = test::replay_config(dir.path(), kW, kH);
  c.publish_odometry = true;
  EXPECT_EQ(replay_error(c), dir / "groundtruth.txt" + ": cannot open (replay.odometry.publish is true)");
}

TEST(ReplayBadInput, BadFramesAreSkippedCountedAndNamed) {
  ScratchDir dir;
  std::filesystem::create_directories(dir / "depth");
  const std::vector<uint16_t> good0 = ramp(kW, kH, 5000), good9 = ramp(kW, kH, 10000);
  write_png16(dir / "depth/0.png", kW, kH, good0);
  // 1: missing. 2: text. 3: a real PNG cut in half. 4: 8-bit. 5: 16-bit colour. 6: 16-bit, wrong size. 7: empty.
  write_text(dir / "depth/2.png", "this is not an image\n");
  write_png16(dir / "full.png", kW, kH, ramp(kW, kH, 7000));
  {
    std::ifstream in(dir / "full.png", std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::ofstream(dir / "depth/3.png", std::ios::binary) << bytes.substr(0, bytes.size() / 2);
  }
  cv::imwrite(dir / "depth/4.png", cv::Mat(kH, kW, CV_8UC1, cv::Scalar(7)));
  cv::imwrite(dir / "depth/5.png", cv::Mat(kH, kW, CV_16UC3, cv::Scalar(1000, 2000, 3000)));
  write_png16(dir / "depth/6.png", kW / 2, kH / 2, ramp(kW / 2, kH / 2, 5000));
  write_text(dir / "depth/7.png", "");
  write_png16(dir / "depth/9.png", kW, kH, good9);
  write_text(dir / "depth.txt",
             "0.0 depth/0.png\n1.0 depth/1.png\n2.0 depth/2.png\n3.0 depth/3.png\n4.0 depth/4.png\n"
             "5.0 depth/5.png\n6.0 depth/6.png\n7.0 depth/7.png\n"
             "8.0 depth/0.png extra\n"   // line 9: three fields
             "0.5 depth/0.png\n"         // line 10: back in time
             "9.0 depth/9.png\n");
  ReplayBackend replay(test::replay_config(dir.path(), kW, kH), std::make_unique<FakeWaiter>());
  CollectingSink sink;
  EXPECT_EQ(replay.run(sink), RunEnd::kEndOfData);

  ASSERT_EQ(sink.frames.size(), 2u);
  EXPECT_EQ(sink.frames[0].stamp_ns, 0);
  EXPECT_EQ(sink.frames[1].stamp_ns, 9'000'000'000LL);
  EXPECT_EQ(sink.frames[1].sequence, 1u);  // sequence counts frames handed on
  for (int k = 0; k < 2; ++k) {
    const auto& src = k == 0 ? good0 : good9;
    ASSERT_EQ(sink.frames[k].depth_mm.size(), src.size());
    for (std::size_t i = 0; i < src.size(); ++i) ASSERT_EQ(sink.frames[k].depth_mm[i], src[i] / 5);  // 5000 per metre
  }
  EXPECT_EQ(sink.count("frames_skipped_missing"), 1u);
  EXPECT_EQ(sink.count("frames_skipped_corrupt"), 3u);  // text, truncated, empty
  EXPECT_EQ(sink.count("frames_skipped_format"), 3u);   // 8-bit, colour, wrong size
  EXPECT_EQ(sink.count("index_lines_unparsable"), 1u);
  EXPECT_EQ(sink.count("index_lines_out_of_order"), 1u);

  auto message_for = [&](const std::string& needle) {
    for (const auto& e : sink.events) {
      if (e.message.find(needle) != std::string::npos) return e.message;
    }
    return std::string("(none)");
  };
  EXPECT_NE(message_for("depth/1.png").find("depth.txt:2: " + dir / "depth/1.png" + ": no such file"), std::string::npos);
  EXPECT_NE(message_for("depth/2.png").find("not a PNG file"), std::string::npos);
  EXPECT_NE(message_for("depth/3.png").find("damaged or truncated PNG data"), std::string::npos) << message_for("depth/3.png");
  EXPECT_NE(message_for("depth/4.png").find("8-bit 1-channel 64x48 image, expected 16-bit single-channel depth"),
            std::string::npos);
  EXPECT_NE(message_for("depth/5.png").find("16-bit 3-channel"), std::string::npos);
  EXPECT_NE(message_for("depth/6.png").find("32x24 image, the camera is 64x48"), std::string::npos);
  EXPECT_NE(message_for("depth.txt:9").find("cannot parse '8.0 depth/0.png extra'"), std::string::npos);
}

TEST(DepthPng, RoundTripAndStatus) {
  ScratchDir dir;
  std::vector<uint16_t> px = {0, 1, 65535, 1000, 400, 12345};
  EXPECT_EQ(write_depth_png(dir / "a.png", 3, 2, px.data(), 9), "");
  const DepthPng r = read_depth_png(dir / "a.png");
  EXPECT_EQ(r.status, PngStatus::kOk);
  EXPECT_EQ(r.width, 3);
  EXPECT_EQ(r.height, 2);
  EXPECT_EQ(r.pixels, px);
  EXPECT_FALSE(std::filesystem::exists(dir / "a.png.tmp"));
  EXPECT_EQ(read_depth_png(dir / "none.png").status, PngStatus::kMissing);
  EXPECT_NE(write_depth_png(dir / "no/such/dir/a.png", 3, 2, px.data()), "");
}

}  // namespace
}  // namespace kestrel::capture
