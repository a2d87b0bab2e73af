// The replay backend on an MCAP recording made of exactly what kestrel-capture (and the simulator)
// publish: every frame bit-exact with its stamp and the intrinsics published with it, the odometry
// as poses, at the recorded pace; and the files it cannot replay, each with a message naming it.
#include <gtest/gtest.h>

#include "capture_messages.hpp"
#include "kestrel/capture/replay_backend.hpp"
#include "kestrel/recording/mcap_writer.hpp"
#include "kestrel/recording/ros2_schema.hpp"
#include "kestrel/runtime/endpoint.hpp"
#include "kestrel/runtime/topics.hpp"
#include "test_support.hpp"

namespace kestrel::capture {
namespace {

using test::CollectingSink;
using test::FakeWaiter;
using test::ScratchDir;

constexpr int kFrames = 6;
constexpr int64_t kStart = 1'700'000'000'000'000'000;
constexpr int64_t kPeriod = 33'333'333;

DepthFrame frame(int i) {
  DepthFrame f;
  f.stamp_ns = kStart + i * kPeriod;
  f.camera.pinhole = PinholeCamera::d455_848x480();
  f.camera.pinhole.fx = 420.0 + i;  // changes with every frame: each must get its own
  f.depth_mm.resize(848 * 480);
  for (std::size_t k = 0; k < f.depth_mm.size(); ++k) f.depth_mm[k] = static_cast<uint16_t>((k * 7 + i * 1000) % 65536);
  return f;
}

template <class T>
std::vector<uint8_t> cdr(const runtime::Topic<T>& topic, const T& msg) {
  return runtime::detail::serialize(topic.info, &msg);
}

// A recording as `kestrel record` writes it: per frame the image, then its camera_info (the
// simulator's order), odometry at 100 Hz; with_depth false leaves the images out.
std::string write_recording(const std::string& path, bool with_depth = true) {
  recording::McapWriterOptions o;
  o.chunk_size = 2u << 20;  // two or three frames a chunk: frames come from several chunks
  recording::McapWriter w(path, o);
  auto channel = [&](const runtime::TopicInfo& t) {
    const recording::SchemaText s = recording::schema_for(t.ros_type_name);
    return w.add_channel(w.add_schema(s.name, s.encoding, s.data), "/uav1/" + t.name, "cdr", {});
  };
  const uint16_t image = channel(topics::depth_image.info), info = channel(topics::depth_camera_info.info),
                 odom = channel(topics::odometry.info);
  for (int i = 0; i < kFrames; ++i) {
    const DepthFrame f = frame(i);
    const uint64_t t = static_cast<uint64_t>(f.stamp_ns) + 2'000'000;
    for (int k = 0; k < 3; ++k) {
      PoseSample p;
      p.stamp_ns = f.stamp_ns + k * 10'000'000;
      p.position_m = Eigen::Vector3d(i, k, 1.5);
      const auto m = cdr(topics::odometry, process::make_odometry(p));
      w.write(odom, 0, t, t, m.data(), m.size());
    }
    if (with_depth) {
      sensor_msgs::msg::Image img;
      process::fill_image(f, "camera_depth_optical_frame", &img);
      const auto m = cdr(topics::depth_image, img);
      w.write(image, 0, t, t, m.data(), m.size());
    }
    const auto m = cdr(topics::depth_camera_info, process::make_camera_info(f.camera, f.stamp_ns, "cam"));
    w.write(info, 0, t, t, m.data(), m.size());
  }
  w.close();
  return path;
}

TEST(McapReplay, EveryFrameBitExactWithItsOwnIntrinsicsAndTheOdometry) {
  ScratchDir dir;
  ReplayConfig c;
  c.path = write_recording(dir / "flight.mcap");
  c.publish_odometry = true;
  auto waiter = std::make_unique<FakeWaiter>();
  FakeWaiter* clock = waiter.get();
  ReplayBackend replay(c, std::move(waiter));
  EXPECT_EQ(replay.format(), ReplayFormat::kMcap);
  ASSERT_EQ(replay.frame_count(), static_cast<std::size_t>(kFrames));
  EXPECT_EQ(replay.pose_count(), static_cast<std::size_t>(3 * kFrames));
  CollectingSink sink;
  EXPECT_EQ(replay.run(sink), RunEnd::kEndOfData);
  EXPECT_TRUE(sink.events.empty()) << sink.events.front().message;
  ASSERT_EQ(sink.frames.size(), static_cast<std::size_t>(kFrames));
  for (int i = 0; i < kFrames; ++i) {
    const DepthFrame want = frame(i);
    EXPECT_EQ(sink.frames[i].stamp_ns, want.stamp_ns);
    EXPECT_EQ(sink.frames[i].camera.pinhole.fx, 420.0 + i);
    EXPECT_EQ(sink.frames[i].camera.pinhole.width, 848);
    EXPECT_TRUE(sink.frames[i].depth_mm == want.depth_mm) << "frame " << i;
  }
  ASSERT_EQ(sink.poses.size(), static_cast<std::size_t>(3 * kFrames));
  EXPECT_EQ(sink.poses[4].position_m, Eigen::Vector3d(1, 1, 1.5));
  EXPECT_EQ(sink.poses[4].stamp_ns, kStart + kPeriod + 10'000'000);
  // Frames at the recorded pace (poses lead them by 0.1 s, so the schedule starts 0.1 s early).
  std::vector<int64_t> frame_waits;
  for (int64_t w : clock->waits) frame_waits.push_back(w);
  EXPECT_NE(std::find(frame_waits.begin(), frame_waits.end(), 5 * kPeriod), frame_waits.end());
}

TEST(McapReplay, FilesItCannotReplayAreNamed) {
  ScratchDir dir;
  ReplayConfig c;
  {
    std::ofstream(dir / "notes.mcap") << "not a recording";
    c.path = dir / "notes.mcap";
    try {
      ReplayBackend r(c, std::make_unique<FakeWaiter>());
      FAIL();
    } catch (const ReplayError& e) {
      EXPECT_NE(std::string(e.what()).find("notes.mcap' is not a folder"), std::string::npos) << e.what();
    }
  }
  c.path = write_recording(dir / "no_depth.mcap", false);
  try {
    ReplayBackend r(c, std::make_unique<FakeWaiter>());
    FAIL();
  } catch (const ReplayError& e) {
    EXPECT_NE(std::string(e.what()).find("no_depth.mcap: /uav1/camera/depth/image_rect_raw holds no message (a "
                                         "recording made without depth?)"),
              std::string::npos)
        << e.what();
  }
  write_recording(dir / "cut.mcap");
  std::filesystem::resize_file(dir / "cut.mcap", std::filesystem::file_size(dir / "cut.mcap") / 2);
  c.path = dir / "cut.mcap";
  try {
    ReplayBackend r(c, std::make_unique<FakeWaiter>());
    FAIL();
  } catch (const ReplayError& e) {
    EXPECT_NE(std::string(e.what()).find("kestrel bag recover"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace kestrel::capture
