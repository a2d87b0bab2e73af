// The CDR printer against bytes laid out by hand (XCDR1 rules), then against Fast DDS's own
// serialisation of real messages.
#include "kestrel/cli/cdr_yaml.hpp"

#include <gtest/gtest.h>

#include "kestrel/runtime/convert.hpp"
#include "kestrel/runtime/endpoint.hpp"
#include "kestrel/runtime/topics.hpp"
#include "nav_msgs/msg/Odometry.h"
#include "sensor_msgs/msg/Image.h"

using kestrel::cli::cdr_to_yaml;
using kestrel::cli::Schema;

TEST(CdrYaml, HandLaidOutBytesWithAlignment) {
  Schema s;
  s.add_idl("t.idl", "module t { struct S { uint8 a; double b; string c; sequence<int16> d; }; };");
  // header 00 01 (CDR LE) 00 00; a=7 at 0; pad to 8; b=1.5 at 8..15; c: len 3 "hi\0" at 16..22;
  // pad to 24; d: count 2 at 24..27, -2 and 3 at 28..31.
  std::vector<uint8_t> b = {0, 1, 0, 0, 7, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0xF8, 0x3F,
                            3, 0, 0, 0, 'h', 'i', 0, 0, 2, 0, 0, 0, 0xFE, 0xFF, 3, 0};
  EXPECT_EQ(cdr_to_yaml(s, "t::S", b), "a: 7\nb: 1.5\nc: \"hi\"\nd: [-2, 3]\n");
  b.resize(b.size() - 1);
  EXPECT_THROW(cdr_to_yaml(s, "t::S", b), kestrel::cli::CdrError);
  EXPECT_THROW(cdr_to_yaml(s, "t::Nope", b), kestrel::cli::CdrError);
}

TEST(CdrYaml, PrintsWhatFastDdsSerialised) {
  Schema s = Schema::embedded();
  nav_msgs::msg::Odometry odom;
  odom.header().stamp(kestrel::runtime::to_time_msg(int64_t{12'000'000'345}));
  odom.header().frame_id("world");
  odom.child_frame_id("body");
  odom.pose().pose().position().x(1.25);
  odom.pose().pose().orientation().w(1.0);
  odom.twist().twist().linear().z(-0.5);
  odom.pose().covariance()[35] = 0.01;
  auto bytes = kestrel::runtime::detail::serialize(kestrel::topics::odometry.info, &odom);
  std::string yaml = cdr_to_yaml(s, "nav_msgs/msg/Odometry", bytes);
  EXPECT_NE(yaml.find("  stamp:\n    sec: 12\n    nanosec: 345\n  frame_id: \"world\"\nchild_frame_id: \"body\""),
            std::string::npos)
      << yaml;
  EXPECT_NE(yaml.find("      x: 1.25\n"), std::string::npos) << yaml;
  EXPECT_NE(yaml.find("      w: 1\n"), std::string::npos) << yaml;
  EXPECT_NE(yaml.find("      z: -0.5\n"), std::string::npos) << yaml;
  EXPECT_NE(yaml.find("covariance: [0, 0, 0, 0, 0, 0, 0, 0, ...]  # 36 elements"), std::string::npos) << yaml;
}

TEST(CdrYaml, LongByteArraysAreSummarised) {
  Schema s = Schema::embedded();
  sensor_msgs::msg::Image img;
  img.data(std::vector<uint8_t>(1000, 9));
  auto bytes = kestrel::runtime::detail::serialize(kestrel::topics::depth_image.info, &img);
  std::string yaml = cdr_to_yaml(s, "sensor_msgs/msg/Image", bytes);
  EXPECT_NE(yaml.find("data: [...]  # 1000 bytes"), std::string::npos) << yaml;
  kestrel::cli::YamlOptions full;
  full.max_array_items = 100000;
  EXPECT_NE(cdr_to_yaml(s, "sensor_msgs/msg/Image", bytes, full).find("data: [9, 9, 9"), std::string::npos);
}
