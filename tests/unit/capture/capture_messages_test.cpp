// kestrel-capture's messages: what perception reads (DESIGN.md §3), as the simulator writes it.
#include <gtest/gtest.h>

#include <cstring>

#include "capture_messages.hpp"
#include "kestrel/runtime/convert.hpp"

namespace kestrel::capture::process {
namespace {

TEST(CaptureMessages, ImageIs16UC1LittleEndianMillimetres) {
  DepthFrame f;
  f.stamp_ns = 1305031102160407123LL;
  f.camera.pinhole.width = 3;
  f.camera.pinhole.height = 2;
  f.depth_mm = {0, 1, 258, 1000, 65535, 400};
  sensor_msgs::msg::Image m;
  fill_image(f, "camera_depth_optical_frame", &m);
  EXPECT_EQ(m.header().stamp().sec(), 1305031102);
  EXPECT_EQ(m.header().stamp().nanosec(), 160407123u);
  EXPECT_EQ(m.header().frame_id(), "camera_depth_optical_frame");
  EXPECT_EQ(m.width(), 3u);
  EXPECT_EQ(m.height(), 2u);
  EXPECT_EQ(m.step(), 6u);
  EXPECT_EQ(m.encoding(), "16UC1");
  EXPECT_EQ(m.is_bigendian(), 0);
  ASSERT_EQ(m.data().size(), 12u);
  EXPECT_EQ(m.data()[4], 2);  // 258 = 0x0102, low byte first
  EXPECT_EQ(m.data()[5], 1);
  EXPECT_EQ(m.data()[8], 0xff);
}

TEST(CaptureMessages, CameraInfoCarriesTheIntrinsics) {
  CameraModel c;
  c.pinhole = PinholeCamera::d455_848x480();
  c.pinhole.fx = 425.5;
  c.distortion = {0.1, 0.2, 0.3, 0.4, 0.5};
  const auto info = make_camera_info(c, 42, "cam");
  EXPECT_EQ(info.width(), 848u);
  EXPECT_EQ(info.height(), 480u);
  EXPECT_EQ(info.distortion_model(), "plumb_bob");
  EXPECT_EQ(info.d(), (std::vector<double>{0.1, 0.2, 0.3, 0.4, 0.5}));
  EXPECT_EQ(info.k(), (std::array<double, 9>{425.5, 0, 424, 0, 426, 240, 0, 0, 1}));
  EXPECT_EQ(info.p()[0], 425.5);
  EXPECT_EQ(info.p()[3], 0.0);
  EXPECT_EQ(runtime::to_ns(info.header().stamp()), 42);
}

TEST(CaptureMessages, OdometryIsBodyInWorld) {
  PoseSample p;
  p.stamp_ns = 7;
  p.position_m = {1, 2, 3};
  p.q_world_body = Eigen::Quaterniond(Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitZ()));
  p.velocity_body_mps = {0.5, 0, 0};
  const auto m = make_odometry(p);
  EXPECT_EQ(m.header().frame_id(), "world");
  EXPECT_EQ(m.child_frame_id(), "base_link");
  EXPECT_EQ(m.pose().pose().position().z(), 3.0);
  EXPECT_EQ(m.pose().pose().orientation().w(), p.q_world_body.w());
  EXPECT_EQ(m.twist().twist().linear().x(), 0.5);
}

}  // namespace
}  // namespace kestrel::capture::process
