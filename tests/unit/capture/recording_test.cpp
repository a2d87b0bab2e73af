// Kestrel's own layout: what the recorder writes, the replay reads back bit for bit — pixels,
// stamps, intrinsics (distortion too) and odometry — and the index rows survive damage.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "kestrel/capture/recorder.hpp"
#include "kestrel/capture/recording_format.hpp"
#include "kestrel/capture/replay_backend.hpp"
#include "synthetic_tum.hpp"
#include "test_support.hpp"

namespace kestrel::capture {
namespace {

using test::CollectingSink;
using test::FakeWaiter;
using test::ScratchDir;

ReplayConfig kestrel_config(const std::string& dir) {
  ReplayConfig c;
  c.path = dir;
  return c;
}

// TUM folder -> replay -> recorder -> Kestrel folder -> replay: the second replay hands on
// exactly what the first did (the frames, their stamps and camera, the odometry).
TEST(Recording, RecordThenReplayRoundTripsLosslessly) {
  ScratchDir tum, rec;
  const auto data = test::write_synthetic_tum(tum.path(), 6);
  ReplayConfig first = kestrel_config(tum.path());
  first.tum_camera.pinhole = data.camera;
  first.tum_camera.distortion = {0.1, -0.25, 1e-3, -2e-4, 1.0 / 3.0};  // carried through exactly
  first.groundtruth.T_body_camera = data.T_body_camera;
  first.publish_odometry = true;
  CollectingSink played;
  {
    ReplayBackend replay(first, std::make_unique<FakeWaiter>());
    replay.run(played);
  }
  ASSERT_EQ(played.frames.size(), 6u);
  {
    RecorderConfig rc;
    rc.dir = rec / "out";
    rc.source = "test: TUM synthetic";
    rc.queue_frames = 100;
    Recorder recorder(rc);
    for (const auto& p : played.poses) recorder.push(p);
    for (const auto& f : played.frames) EXPECT_TRUE(recorder.push(f));
    recorder.close();
    const RecorderStats s = recorder.stats();
    EXPECT_EQ(s.frames_written, 6u);
    EXPECT_EQ(s.poses_written, played.poses.size());
    EXPECT_EQ(s.frames_dropped, 0u);
    EXPECT_EQ(s.write_errors, 0u) << s.last_error;
  }
  ReplayConfig second = kestrel_config(rec / "out");
  second.publish_odometry = true;
  ReplayBackend replay(second, std::make_unique<FakeWaiter>());
  EXPECT_EQ(replay.format(), ReplayFormat::kKestrel);
  CollectingSink again;
  EXPECT_EQ(replay.run(again), RunEnd::kEndOfData);
  EXPECT_TRUE(again.events.empty());
  ASSERT_EQ(again.frames.size(), played.frames.size());
  for (std::size_t i = 0; i < played.frames.size(); ++i) {
    EXPECT_EQ(again.frames[i].stamp_ns, played.frames[i].stamp_ns);
    EXPECT_TRUE(again.frames[i].camera == played.frames[i].camera);
    EXPECT_TRUE(again.frames[i].depth_mm == played.frames[i].depth_mm) << "frame " << i;
    EXPECT_TRUE(again.frames[i].depth_mm == data.depth_mm[i]) << "frame " << i;  // and still what was rendered
  }
  ASSERT_EQ(again.poses.size(), played.poses.size());
  for (std::size_t i = 0; i < played.poses.size(); ++i) {
    const PoseSample &a = again.poses[i], &b = played.poses[i];
    EXPECT_EQ(a.stamp_ns, b.stamp_ns);
    EXPECT_EQ(a.position_m, b.position_m);  // bit for bit
    EXPECT_EQ(a.q_world_body.coeffs(), b.q_world_body.coeffs());
    EXPECT_EQ(a.velocity_body_mps, b.velocity_body_mps);
    EXPECT_EQ(a.angular_velocity_body_radps, b.angular_velocity_body_radps);
  }
}

TEST(Recording, RefusesAFolderThatHoldsARecording) {
  ScratchDir dir;
  RecorderConfig rc;
  rc.dir = dir / "r";
  { Recorder first(rc); }
  try {
    Recorder second(rc);
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), "record folder '" + rc.dir + "' already holds a recording; give a new folder");
  }
}

// A full queue drops (and counts) frames rather than blocking the caller.
TEST(Recording, FullQueueDropsAndCounts) {
  ScratchDir dir;
  RecorderConfig rc;
  rc.dir = dir / "r";
  rc.queue_frames = 1;
  rc.png_compression = 9;  // slow: the writer falls behind
  Recorder recorder(rc);
  DepthFrame f;
  f.camera.pinhole = PinholeCamera::d455_848x480();
  f.depth_mm.assign(848 * 480, 1234);
  int accepted = 0;
  for (int i = 0; i < 20; ++i) {
    f.stamp_ns = i;
    accepted += recorder.push(f) ? 1 : 0;
  }
  recorder.close();
  const RecorderStats s = recorder.stats();
  EXPECT_EQ(s.frames_written, static_cast<uint64_t>(accepted));
  EXPECT_EQ(s.frames_dropped, static_cast<uint64_t>(20 - accepted));
  EXPECT_GE(accepted, 1);
  // What was written replays.
  ReplayBackend replay(kestrel_config(rc.dir), std::make_unique<FakeWaiter>());
  EXPECT_EQ(replay.frame_count(), static_cast<std::size_t>(accepted));
}

TEST(Recording, RowsFormatAndParse) {
  RecordedFrameRow row;
  row.sequence = 42;
  row.stamp_ns = 1305031102160407123LL;
  row.file = "depth/000042_1305031102160407123.png";
  row.camera.pinhole = PinholeCamera::d455_848x480();
  row.camera.pinhole.fx = 425.123456789012345;
  row.camera.distortion = {0.1, 0.2, 0.3, 0.4, 1.0 / 7.0};
  const std::string line = format_depth_row(row);
  std::vector<std::string> fields;
  std::size_t i = 0;
  while (true) {
    const auto j = line.find(',', i);
    fields.push_back(line.substr(i, j == std::string::npos ? std::string::npos : j - i));
    if (j == std::string::npos) break;
    i = j + 1;
  }
  const auto back = parse_depth_row(fields);
  ASSERT_TRUE(back.has_value());
  EXPECT_EQ(back->sequence, 42u);
  EXPECT_EQ(back->stamp_ns, row.stamp_ns);
  EXPECT_EQ(back->file, row.file);
  EXPECT_TRUE(back->camera == row.camera);
  fields[3] = "-848";
  EXPECT_FALSE(parse_depth_row(fields).has_value());
  fields.pop_back();
  EXPECT_FALSE(parse_depth_row(fields).has_value());
}

TEST(Recording, DamagedIndexRowsAreSkippedAndNamed) {
  ScratchDir dir;
  RecorderConfig rc;
  rc.dir = dir / "r";
  {
    Recorder recorder(rc);
    DepthFrame f;
    f.camera.pinhole.width = 4;
    f.camera.pinhole.height = 2;
    f.depth_mm = {1, 2, 3, 4, 5, 6, 7, 8};
    for (int64_t s : {100, 200, 300}) {
      f.stamp_ns = s;
      recorder.push(f);
    }
  }
  {
    std::ofstream index(rc.dir + "/depth.csv", std::ios::app);
    index << "garbage,row\n";
    index << "9,150,depth/x.png,4,2,426,426,2,1,plumb_bob,0,0,0,0,0\n";  // back in time
  }
  std::vector<IndexProblem> problems;
  const Recording r = read_recording(rc.dir, &problems);
  EXPECT_EQ(r.frames.size(), 3u);
  ASSERT_EQ(problems.size(), 2u);
  EXPECT_EQ(problems[0].counter, "index_lines_unparsable");
  EXPECT_NE(problems[0].message.find("depth.csv:5: cannot parse 'garbage,row'"), std::string::npos) << problems[0].message;
  EXPECT_EQ(problems[1].counter, "index_lines_out_of_order");
  EXPECT_EQ(r.source, "");
}

TEST(Recording, MetadataVersionIsChecked) {
  ScratchDir dir;
  test::write_text(dir / "kestrel_depth.yaml", "format: kestrel-depth\nversion: 2\ndepth_unit: mm\nsource: x\ncreated_utc: y\n");
  test::write_text(dir / "depth.csv", "");
  std::vector<IndexProblem> problems;
  try {
    read_recording(dir.path(), &problems);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("key 'version': this build reads version 1, the recording is version 2"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace kestrel::capture
