// kestrel-test-ros2-samples OUT_DIR: serialises one sample of every standard (ROS 2 mirrored)
// type with the fastddsgen-generated code and writes, per type, <pkg>_<Name>.cdr (the bytes)
// and <pkg>_<Name>.json (the values read back through the generated getters, and the type
// name the generated type support registers). check_samples.js then decodes the bytes with
// Foxglove's ROS 2 CDR reader and ROS 2 Jazzy's own message definitions.
#include <fstream>
#include <iostream>

#include "builtin_interfaces/msg/Duration.h"
#include "geometry_msgs/msg/PoseStamped.h"
#include "geometry_msgs/msg/PoseWithCovariance.h"
#include "geometry_msgs/msg/Twist.h"
#include "geometry_msgs/msg/TwistWithCovariance.h"
#include "kestrel/common/json.hpp"
#include "kestrel/runtime/endpoint.hpp"
#include "kestrel/runtime/topics.hpp"
#include "nav_msgs/msg/Odometry.h"
#include "rosgraph_msgs/msg/Clock.h"
#include "sensor_msgs/msg/CameraInfo.h"
#include "sensor_msgs/msg/Image.h"
#include "sensor_msgs/msg/PointCloud2.h"

namespace {

using kestrel::json::Json;

// JSON of each type, read through the generated getters. Doubles are written so that they read
// back exactly (nlohmann's shortest round-trip form); byte arrays as arrays of numbers.
Json json(const builtin_interfaces::msg::Time& t) { return {{"sec", t.sec()}, {"nanosec", t.nanosec()}}; }
Json json(const builtin_interfaces::msg::Duration& t) { return {{"sec", t.sec()}, {"nanosec", t.nanosec()}}; }
Json json(const rosgraph_msgs::msg::Clock& c) { return {{"clock", json(c.clock())}}; }
Json json(const std_msgs::msg::Header& h) { return {{"stamp", json(h.stamp())}, {"frame_id", h.frame_id()}}; }
Json json(const geometry_msgs::msg::Point& p) { return {{"x", p.x()}, {"y", p.y()}, {"z", p.z()}}; }
Json json(const geometry_msgs::msg::Vector3& p) { return {{"x", p.x()}, {"y", p.y()}, {"z", p.z()}}; }
Json json(const geometry_msgs::msg::Quaternion& q) { return {{"x", q.x()}, {"y", q.y()}, {"z", q.z()}, {"w", q.w()}}; }
Json json(const geometry_msgs::msg::Pose& p) {
  return {{"position", json(p.position())}, {"orientation", json(p.orientation())}};
}
Json json(const geometry_msgs::msg::PoseStamped& p) { return {{"header", json(p.header())}, {"pose", json(p.pose())}}; }
Json json(const geometry_msgs::msg::Twist& t) { return {{"linear", json(t.linear())}, {"angular", json(t.angular())}}; }
Json json(const geometry_msgs::msg::PoseWithCovariance& p) {
  return {{"pose", json(p.pose())}, {"covariance", p.covariance()}};
}
Json json(const geometry_msgs::msg::TwistWithCovariance& t) {
  return {{"twist", json(t.twist())}, {"covariance", t.covariance()}};
}
Json json(const sensor_msgs::msg::RegionOfInterest& r) {
  return {{"x_offset", r.x_offset()},
          {"y_offset", r.y_offset()},
          {"height", r.height()},
          {"width", r.width()},
          {"do_rectify", r.do_rectify()}};
}
Json json(const sensor_msgs::msg::Image& i) {
  return {{"header", json(i.header())},
          {"height", i.height()},
          {"width", i.width()},
          {"encoding", i.encoding()},
          {"is_bigendian", i.is_bigendian()},
          {"step", i.step()},
          {"data", i.data()}};
}
Json json(const sensor_msgs::msg::CameraInfo& c) {
  return {{"header", json(c.header())},
          {"height", c.height()},
          {"width", c.width()},
          {"distortion_model", c.distortion_model()},
          {"d", c.d()},
          {"k", c.k()},
          {"r", c.r()},
          {"p", c.p()},
          {"binning_x", c.binning_x()},
          {"binning_y", c.binning_y()},
          {"roi", json(c.roi())}};
}
Json json(const sensor_msgs::msg::PointField& f) {
  return {{"name", f.name()}, {"offset", f.offset()}, {"datatype", f.datatype()}, {"count", f.count()}};
}
Json json(const sensor_msgs::msg::PointCloud2& c) {
  Json fields = Json::array();
  for (const sensor_msgs::msg::PointField& f : c.fields()) fields.push_back(json(f));
  return {{"header", json(c.header())},
          {"height", c.height()},
          {"width", c.width()},
          {"fields", fields},
          {"is_bigendian", c.is_bigendian()},
          {"point_step", c.point_step()},
          {"row_step", c.row_step()},
          {"data", c.data()},
          {"is_dense", c.is_dense()}};
}
Json json(const nav_msgs::msg::Odometry& o) {
  return {{"header", json(o.header())},
          {"child_frame_id", o.child_frame_id()},
          {"pose", json(o.pose())},
          {"twist", json(o.twist())}};
}

std::string g_out;

template <class T>
void emit(const T& sample) {
  using Name = kestrel::runtime::TypeName<T>;
  kestrel::runtime::TopicInfo info{"", Name::dds, Name::ros, {}};
  std::string ros = Name::ros;  // "sensor_msgs/msg/Image"
  std::string file = ros.substr(0, ros.find('/')) + "_" + ros.substr(ros.rfind('/') + 1);
  auto cdr = kestrel::runtime::detail::serialize(info, &sample);
  std::ofstream(g_out + "/" + file + ".cdr", std::ios::binary).write(reinterpret_cast<const char*>(cdr.data()),
                                                                      static_cast<std::streamsize>(cdr.size()));
  const Json meta = {{"ros_type", ros},
                     {"dds_type_name", kestrel::runtime::detail::generated_type_name(Name::dds)},
                     {"value", json(sample)}};
  std::ofstream(g_out + "/" + file + ".json") << kestrel::json::to_text(meta, -1);
}

void header(std_msgs::msg::Header& h, int32_t sec, const char* frame) {
  h.stamp().sec(sec);
  h.stamp().nanosec(123456789u + static_cast<uint32_t>(sec));
  h.frame_id(frame);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: kestrel-test-ros2-samples OUT_DIR\n";
    return 2;
  }
  g_out = argv[1];

  builtin_interfaces::msg::Time t;
  t.sec(-12);  // negative seconds: signed on the wire
  t.nanosec(999999999u);
  emit(t);
  builtin_interfaces::msg::Duration d;
  d.sec(3);
  d.nanosec(5u);
  emit(d);
  rosgraph_msgs::msg::Clock clock;
  clock.clock().sec(1700000042);
  clock.clock().nanosec(7u);
  emit(clock);
  std_msgs::msg::Header h;
  header(h, 1700000000, "world");
  emit(h);

  geometry_msgs::msg::Point p;
  p.x(1.5);
  p.y(-2.25);
  p.z(1e-300);
  emit(p);
  geometry_msgs::msg::Vector3 v;
  v.x(0.1);
  v.y(0.2);
  v.z(-0.3);
  emit(v);
  geometry_msgs::msg::Quaternion q;
  q.x(0.5);
  q.y(-0.5);
  q.z(0.5);
  q.w(0.5);
  emit(q);
  geometry_msgs::msg::Pose pose;
  pose.position(p);
  pose.orientation(q);
  emit(pose);
  geometry_msgs::msg::PoseStamped ps;
  header(ps.header(), 42, "map");
  ps.pose(pose);
  emit(ps);
  geometry_msgs::msg::Twist tw;
  tw.linear(v);
  tw.angular().z(0.75);
  emit(tw);
  geometry_msgs::msg::PoseWithCovariance pwc;
  pwc.pose(pose);
  for (int i = 0; i < 36; ++i) pwc.covariance()[i] = 0.01 * i;
  emit(pwc);
  geometry_msgs::msg::TwistWithCovariance twc;
  twc.twist(tw);
  for (int i = 0; i < 36; ++i) twc.covariance()[i] = -0.5 * i;
  emit(twc);

  sensor_msgs::msg::RegionOfInterest roi;
  roi.x_offset(10);
  roi.y_offset(20);
  roi.height(30);
  roi.width(40);
  roi.do_rectify(true);
  emit(roi);
  sensor_msgs::msg::Image img;
  header(img.header(), 7, "camera_depth_optical_frame");
  img.height(2);
  img.width(3);
  img.encoding("16UC1");
  img.is_bigendian(0);
  img.step(6);
  img.data({1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 255});
  emit(img);
  sensor_msgs::msg::CameraInfo ci;
  header(ci.header(), 8, "camera_depth_optical_frame");
  ci.height(480);
  ci.width(848);
  ci.distortion_model("plumb_bob");
  ci.d({0.1, -0.2, 0.001, 0.002, 0.0});
  ci.k({426, 0, 424, 0, 426, 240, 0, 0, 1});
  ci.r({1, 0, 0, 0, 1, 0, 0, 0, 1});
  ci.p({426, 0, 424, 0, 0, 426, 240, 0, 0, 0, 1, 0});
  ci.binning_x(1);
  ci.binning_y(2);
  ci.roi(roi);
  emit(ci);
  sensor_msgs::msg::PointField pf;
  pf.name("x");
  pf.offset(0);
  pf.datatype(sensor_msgs::msg::PointField_Constants::FLOAT32);
  pf.count(1);
  emit(pf);
  sensor_msgs::msg::PointCloud2 pc;
  header(pc.header(), 9, "world");
  pc.height(1);
  pc.width(2);
  pc.fields().push_back(pf);
  pf.name("class");
  pf.offset(12);
  pf.datatype(sensor_msgs::msg::PointField_Constants::UINT8);
  pc.fields().push_back(pf);
  pc.is_bigendian(false);
  pc.point_step(13);
  pc.row_step(26);
  pc.data(std::vector<uint8_t>(26, 7));
  pc.is_dense(true);
  emit(pc);
  nav_msgs::msg::Odometry odom;
  header(odom.header(), 10, "world");
  odom.child_frame_id("body");
  odom.pose(pwc);
  odom.twist(twc);
  emit(odom);
  return 0;
}
