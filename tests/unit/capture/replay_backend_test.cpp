// The replay backend on a dataset the test renders itself (synthetic_tum.hpp): every frame
// handed on bit-exact, in order, with its stamp and the configured intrinsics, at the requested
// rate (the fake clock records when each item was due), looping and stepping; ground-truth poses
// as odometry at their stamps, ahead of the frames that need them.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <thread>

#include "kestrel/capture/replay_backend.hpp"
#include "synthetic_tum.hpp"
#include "test_support.hpp"

namespace kestrel::capture {
namespace {

using test::CollectingSink;
using test::FakeWaiter;
using test::ScratchDir;

constexpr int kFrames = 8;

class ReplayTum : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new ScratchDir();
    data_ = new test::SyntheticTum(test::write_synthetic_tum(dir_->path(), kFrames));
  }
  static void TearDownTestSuite() {
    delete data_;
    delete dir_;
  }
  ReplayConfig config() const {
    ReplayConfig c;
    c.path = dir_->path();
    c.tum_camera.pinhole = data_->camera;
    c.groundtruth.T_body_camera = data_->T_body_camera;
    return c;
  }
  static ScratchDir* dir_;
  static test::SyntheticTum* data_;
};
ScratchDir* ReplayTum::dir_ = nullptr;
test::SyntheticTum* ReplayTum::data_ = nullptr;

TEST_F(ReplayTum, EveryFrameBitExactInOrderWithItsStampAndIntrinsics) {
  auto waiter = std::make_unique<FakeWaiter>();
  FakeWaiter* clock = waiter.get();
  ReplayBackend replay(config(), std::move(waiter));
  EXPECT_EQ(replay.format(), ReplayFormat::kTum);
  EXPECT_EQ(replay.frame_count(), static_cast<std::size_t>(kFrames));
  CollectingSink sink;
  EXPECT_EQ(replay.run(sink), RunEnd::kEndOfData);
  ASSERT_EQ(sink.frames.size(), static_cast<std::size_t>(kFrames));
  EXPECT_TRUE(sink.events.empty());
  for (int i = 0; i < kFrames; ++i) {
    const DepthFrame& f = sink.frames[i];
    EXPECT_EQ(f.sequence, static_cast<uint64_t>(i));
    EXPECT_EQ(f.stamp_ns, data_->frame_stamps_ns[i]);
    EXPECT_EQ(f.origin, data_->files[i]);
    EXPECT_EQ(f.camera.pinhole.width, 848);
    EXPECT_EQ(f.camera.pinhole.height, 480);
    EXPECT_EQ(f.camera.pinhole.fx, 426.0);
    EXPECT_EQ(f.camera.pinhole.cx, 424.0);
    EXPECT_EQ(f.camera.distortion_model, "plumb_bob");
    EXPECT_TRUE(f.depth_mm == data_->depth_mm[i]) << "frame " << i << " differs from what was rendered";
  }
  // At the recorded pace: frame i is due i * 33.333 ms after the start.
  ASSERT_EQ(clock->waits.size(), static_cast<std::size_t>(kFrames));
  for (int i = 0; i < kFrames; ++i) EXPECT_EQ(clock->waits[i], i * test::kFramePeriodNs);
  // The rendered frames are not trivial: a good share of the pixels sees something within range.
  std::size_t valid = 0;
  for (uint16_t v : data_->depth_mm[0]) valid += v != 0;
  EXPECT_GT(valid, data_->depth_mm[0].size() / 4);
}

TEST_F(ReplayTum, FasterAndSlowerRates) {
  for (double rate : {2.0, 0.5, 3.0}) {
    auto waiter = std::make_unique<FakeWaiter>();
    FakeWaiter* clock = waiter.get();
    ReplayConfig c = config();
    c.rate_factor = rate;
    ReplayBackend replay(c, std::move(waiter));
    CollectingSink sink;
    replay.run(sink);
    ASSERT_EQ(clock->waits.size(), static_cast<std::size_t>(kFrames));
    for (int i = 0; i < kFrames; ++i) {
      EXPECT_EQ(clock->waits[i], std::llround(i * test::kFramePeriodNs / rate)) << "rate " << rate << " frame " << i;
    }
  }
}

// Shifted stamps: the system clock at the start plus the due offset; the recorded spacing / rate.
TEST_F(ReplayTum, ShiftedStampsFollowTheWallClock) {
  auto waiter = std::make_unique<FakeWaiter>(1'800'000'000'000'000'000LL);
  ReplayConfig c = config();
  c.stamps = StampMode::kShifted;
  c.rate_factor = 2.0;
  ReplayBackend replay(c, std::move(waiter));
  CollectingSink sink;
  replay.run(sink);
  ASSERT_EQ(sink.frames.size(), static_cast<std::size_t>(kFrames));
  for (int i = 0; i < kFrames; ++i) {
    EXPECT_EQ(sink.frames[i].stamp_ns, 1'800'000'000'000'000'000LL + std::llround(i * test::kFramePeriodNs / 2.0));
  }
}

// Looping: pass 2 starts one nominal interval after the last frame; recorded stamps repeat,
// shifted stamps run on.
TEST_F(ReplayTum, LoopsRepeatTheSequenceAfterOneInterval) {
  for (StampMode mode : {StampMode::kRecorded, StampMode::kShifted}) {
    auto waiter = std::make_unique<FakeWaiter>(0);
    FakeWaiter* clock = waiter.get();
    ReplayConfig c = config();
    c.loop = true;
    c.stamps = mode;
    ReplayBackend replay(c, std::move(waiter));
    CollectingSink sink;
    sink.backend = &replay;
    sink.stop_after_frames = 2 * kFrames + 1;
    EXPECT_EQ(replay.run(sink), RunEnd::kStopped);
    ASSERT_EQ(sink.frames.size(), static_cast<std::size_t>(2 * kFrames + 1));
    const int64_t period = kFrames * test::kFramePeriodNs;  // span (7 intervals) + one interval
    EXPECT_EQ(replay.timeline().loop_period_ns(), period);
    EXPECT_EQ(clock->waits[kFrames], period);
    EXPECT_EQ(clock->waits[2 * kFrames], 2 * period);
    EXPECT_EQ(sink.count("loops"), 2u);
    EXPECT_EQ(sink.frames[kFrames].sequence, static_cast<uint64_t>(kFrames));  // sequence runs on
    EXPECT_TRUE(sink.frames[kFrames + 3].depth_mm == data_->depth_mm[3]);
    if (mode == StampMode::kRecorded) {
      EXPECT_EQ(sink.frames[kFrames].stamp_ns, data_->frame_stamps_ns[0]);
    } else {
      EXPECT_EQ(sink.frames[kFrames].stamp_ns, period);  // system start 0 + due
      EXPECT_EQ(sink.frames[2 * kFrames].stamp_ns, 2 * period);
    }
  }
}

// Ground truth as odometry: one pose per groundtruth.txt line (all within 1 s of the frames),
// stamped as recorded, equal to the body pose the frames were rendered from (the file holds the
// camera's optical pose; the replay applies T_body_camera^-1), each handed on lead_s before it is due.
TEST_F(ReplayTum, GroundtruthPosesBecomeOdometryAtTheirStamps) {
  auto waiter = std::make_unique<FakeWaiter>();
  FakeWaiter* clock = waiter.get();
  ReplayConfig c = config();
  c.publish_odometry = true;
  c.odometry_lead_s = 0.05;
  ReplayBackend replay(c, std::move(waiter));
  struct OrderSink : CollectingSink {
    void on_frame(const DepthFrame& f) override {
      CollectingSink::on_frame(f);
      newest_pose_at_frame.push_back(poses.empty() ? 0 : poses.back().stamp_ns);
    }
    std::vector<int64_t> newest_pose_at_frame;
  } sink;
  EXPECT_EQ(replay.run(sink), RunEnd::kEndOfData);
  ASSERT_EQ(sink.poses.size(), data_->pose_stamps_ns.size());
  for (std::size_t i = 0; i < sink.poses.size(); ++i) {
    const PoseSample& p = sink.poses[i];
    EXPECT_EQ(p.stamp_ns, data_->pose_stamps_ns[i]);
    EXPECT_NEAR((p.position_m - data_->T_world_body[i].translation()).norm(), 0.0, 1e-9);
    EXPECT_NEAR(p.q_world_body.angularDistance(Eigen::Quaterniond(data_->T_world_body[i].linear())), 0.0, 1e-9);
    // Flying +x at 1 m/s with a 0.05 rad/s yaw: the body-frame velocity is about (1, -0.05 t, 0).
    EXPECT_NEAR(p.velocity_body_mps.norm(), 1.0, 1e-6);
    EXPECT_NEAR(p.angular_velocity_body_radps.z(), 0.05, 1e-6);
  }
  // Every frame found the pose after its own stamp already handed on: its bracket is complete.
  ASSERT_EQ(sink.frames.size(), static_cast<std::size_t>(kFrames));
  for (int i = 0; i < kFrames; ++i) EXPECT_GE(sink.newest_pose_at_frame[i], sink.frames[i].stamp_ns) << i;
  // The first pose is 20 ms before the first frame: it is the origin; it is due 50 ms early (clamped
  // to the start by the clock, which never runs back). The first frame is due 20 ms after the start.
  EXPECT_EQ(clock->waits.front(), -50'000'000);
  EXPECT_NE(std::find(clock->waits.begin(), clock->waits.end(), 20'000'000), clock->waits.end());
}

TEST_F(ReplayTum, SteppedPacingReleasesOneFramePerStep) {
  ReplayConfig c = config();
  c.pacing = ReplayPacing::kStepped;
  auto waiter = std::make_unique<FakeWaiter>();
  FakeWaiter* clock = waiter.get();
  ReplayBackend replay(c, std::move(waiter));
  struct CountingSink : CollectingSink {  // the runner thread appends; the test reads only the count until join
    void on_frame(const DepthFrame& f) override {
      CollectingSink::on_frame(f);
      handed_on = frames.size();
    }
    std::atomic<std::size_t> handed_on{0};
  } sink;
  EXPECT_TRUE(replay.step(2));
  RunEnd end = RunEnd::kEndOfData;
  std::thread runner([&] { end = replay.run(sink); });
  auto wait_for_step_state = [&] {
    for (int i = 0; i < 20000 && !replay.waiting_for_step(); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    return replay.waiting_for_step();
  };
  ASSERT_TRUE(wait_for_step_state());
  EXPECT_EQ(sink.handed_on.load(), 2u);  // two steps, two frames, then it waits
  replay.step(3);
  for (int i = 0; i < 20000 && sink.handed_on < 5; ++i) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  ASSERT_TRUE(wait_for_step_state());
  EXPECT_EQ(sink.handed_on.load(), 5u);
  replay.stop();
  runner.join();
  EXPECT_EQ(end, RunEnd::kStopped);
  EXPECT_TRUE(clock->waits.empty());  // stepping never waits on the clock
  for (std::size_t i = 0; i < sink.frames.size(); ++i) {
    EXPECT_EQ(sink.frames[i].stamp_ns, data_->frame_stamps_ns[i]);
    EXPECT_TRUE(sink.frames[i].depth_mm == data_->depth_mm[i]);
  }
}

TEST_F(ReplayTum, StopInterruptsAWait) {
  ReplayConfig c = config();
  ReplayBackend replay(c);  // the real clock: 8 frames take 233 ms
  CollectingSink sink;
  sink.backend = &replay;
  sink.stop_after_frames = 1;
  EXPECT_EQ(replay.run(sink), RunEnd::kStopped);
  EXPECT_EQ(sink.frames.size(), 1u);
}

TEST_F(ReplayTum, DescribeSaysWhatItPlays) {
  ReplayConfig c = config();
  c.rate_factor = 2.0;
  c.loop = true;
  c.publish_odometry = true;
  ReplayBackend replay(c, std::make_unique<FakeWaiter>());
  const std::string d = replay.describe();
  EXPECT_NE(d.find("tum layout, 8 frames, 2x recorded speed, looping, recorded stamps"), std::string::npos) << d;
  EXPECT_NE(d.find("odometry from groundtruth.txt"), std::string::npos) << d;
}

}  // namespace
}  // namespace kestrel::capture
