// kestrel_msgs <-> kestrel_mapping conversions (components/mapping/process/map_messages.hpp):
// round trips, clouds laid out differently from ours, every refusal of a malformed cloud, the
// obstacle ellipsoid (inflation, quaternion), and the LocalMap bitsets.
#include "map_messages.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <functional>
#include <limits>

#include <Eigen/Geometry>

#include "kestrel/mapping/local_map.hpp"
#include "sensor_msgs/msg/PointField.h"

namespace kestrel::mapping {
namespace {

using Eigen::Vector3d;
using ::testing::HasSubstr;
namespace PF = sensor_msgs::msg::PointField_Constants;

Scan sample_scan() {
  Scan s;
  s.frame_index = 42;
  s.stamp_s = 1700000000.25;
  s.sensor_origin_m = Vector3d(1.0, -2.0, 1.5);
  s.max_range_m = 6.1;
  s.points_m = {{1.5f, 2.5f, -0.5f}, {3.0f, 0.0f, 1.0f}, {std::nanf(""), 0.0f, 0.0f}};
  s.classes = {PointClass::kStatic, PointClass::kDynamic, PointClass::kUnknown};
  return s;
}

sensor_msgs::msg::PointField field(const char* name, std::uint32_t offset, std::uint8_t type) {
  sensor_msgs::msg::PointField f;
  f.name(name);
  f.offset(offset);
  f.datatype(type);
  f.count(1);
  return f;
}

TEST(ScanMessage, RoundTripKeepsEveryField) {
  const Scan in = sample_scan();
  kestrel_msgs::msg::Scan msg;
  msgs::to_msg(in, &msg);
  EXPECT_EQ(msg.cloud().point_step(), 13u);
  EXPECT_EQ(msg.cloud().data().size(), 39u);
  Scan out;
  ASSERT_EQ(msgs::from_msg(msg, &out), "");
  EXPECT_EQ(out.frame_index, 42u);
  EXPECT_NEAR(out.stamp_s, in.stamp_s, 1e-6);
  EXPECT_EQ(out.sensor_origin_m, in.sensor_origin_m);
  EXPECT_FLOAT_EQ(static_cast<float>(out.max_range_m), 6.1f);
  ASSERT_EQ(out.points_m.size(), 3u);
  EXPECT_EQ(out.points_m[0], in.points_m[0]);
  EXPECT_EQ(out.points_m[1], in.points_m[1]);
  EXPECT_TRUE(std::isnan(out.points_m[2].x()));  // passed on: the map counts it
  EXPECT_EQ(out.classes, in.classes);
}

// A producer with another layout: class first, padding, xyz at 4/8/12, two rows with row padding.
TEST(ScanMessage, ReadsAnyLayoutOfTheFields) {
  kestrel_msgs::msg::Scan msg;
  auto& c = msg.cloud();
  c.fields({field("class", 0, PF::UINT8), field("x", 4, PF::FLOAT32), field("y", 8, PF::FLOAT32),
            field("z", 12, PF::FLOAT32), field("intensity", 16, PF::FLOAT32)});
  c.point_step(20);
  c.width(2);
  c.height(2);
  c.row_step(48);  // 8 bytes of row padding
  c.data(std::vector<std::uint8_t>(96, 0));
  for (int i = 0; i < 4; ++i) {
    std::uint8_t* p = c.data().data() + (i / 2) * 48 + (i % 2) * 20;
    const float xyz[3] = {float(i), float(10 * i), float(-i)};
    std::memcpy(p + 4, xyz, 12);
    p[0] = static_cast<std::uint8_t>(i == 3 ? 7 : i);  // 7: not a class -> unknown
  }
  Scan out;
  ASSERT_EQ(msgs::from_msg(msg, &out), "");
  ASSERT_EQ(out.points_m.size(), 4u);
  for (int i = 0; i < 4; ++i) EXPECT_EQ(out.points_m[i], Eigen::Vector3f(float(i), float(10 * i), float(-i)));
  EXPECT_EQ(out.classes, (std::vector<PointClass>{PointClass::kUnknown, PointClass::kStatic, PointClass::kDynamic,
                                                  PointClass::kUnknown}));
}

TEST(ScanMessage, WithoutAClassFieldEveryPointIsUnclassified) {
  kestrel_msgs::msg::Scan msg;
  msgs::to_msg(sample_scan(), &msg);
  msg.cloud().fields().pop_back();
  Scan out;
  ASSERT_EQ(msgs::from_msg(msg, &out), "");
  EXPECT_TRUE(out.classes.empty());
  EXPECT_EQ(out.points_m.size(), 3u);
}

TEST(ScanMessage, MalformedCloudsAreRefusedWithTheReason) {
  const auto refusal = [](const std::function<void(kestrel_msgs::msg::Scan&)>& spoil) {
    kestrel_msgs::msg::Scan msg;
    msgs::to_msg(sample_scan(), &msg);
    spoil(msg);
    Scan out;
    return msgs::from_msg(msg, &out);
  };
  EXPECT_THAT(refusal([](auto& m) { m.cloud().fields().erase(m.cloud().fields().begin() + 2); }),
              HasSubstr("lacks a field x, y or z"));
  EXPECT_THAT(refusal([](auto& m) { m.cloud().fields()[0].datatype(PF::FLOAT64); }), HasSubstr("field x must be one FLOAT32"));
  EXPECT_THAT(refusal([](auto& m) { m.cloud().fields()[1].count(3); }), HasSubstr("field y must be one FLOAT32"));
  EXPECT_THAT(refusal([](auto& m) { m.cloud().fields()[2].offset(10); }), HasSubstr("inside point_step 13"));
  EXPECT_THAT(refusal([](auto& m) { m.cloud().fields()[3].datatype(PF::INT8); }), HasSubstr("class must be one UINT8"));
  EXPECT_THAT(refusal([](auto& m) { m.cloud().is_bigendian(true); }), HasSubstr("big-endian"));
  EXPECT_THAT(refusal([](auto& m) { m.cloud().data().resize(38); }), HasSubstr("38 bytes"));
  EXPECT_THAT(refusal([](auto& m) { m.cloud().row_step(12); }), HasSubstr("row_step 12"));
  // A huge width is refused before anything is allocated for it.
  EXPECT_THAT(refusal([](auto& m) { m.cloud().width(1u << 23); }), HasSubstr("more than"));
  EXPECT_THAT(refusal([](auto& m) { m.cloud().width(4); }), HasSubstr("scan 42"));
}

TEST(ScanMessage, EmptyCloudIsAValidEmptyScan) {
  Scan in = sample_scan();
  in.points_m.clear();
  in.classes.clear();
  kestrel_msgs::msg::Scan msg;
  msgs::to_msg(in, &msg);
  Scan out;
  ASSERT_EQ(msgs::from_msg(msg, &out), "");
  EXPECT_TRUE(out.points_m.empty());
}

kestrel_msgs::msg::ObstacleArray one_obstacle(const Eigen::Quaterniond& q) {
  kestrel_msgs::msg::ObstacleArray a;
  a.header().stamp().sec(100);
  a.header().stamp().nanosec(500000000);
  a.frame_index(7);
  kestrel_msgs::msg::Obstacle o;
  o.id(3);
  o.classification(kestrel_msgs::msg::Obstacle_Constants::CLASS_DYNAMIC);
  o.class_final(true);
  o.position().x(2.0);
  o.velocity().y(1.5);
  o.semi_axes().x(0.3);
  o.semi_axes().y(0.2);
  o.semi_axes().z(0.9);
  o.inflation_m(0.1f);
  o.orientation().x(q.x());
  o.orientation().y(q.y());
  o.orientation().z(q.z());
  o.orientation().w(q.w());
  kestrel_msgs::msg::ObstacleFootprint f;
  f.stamp().sec(100);
  f.center().x(1.9);
  f.half_extent().z(0.9);
  o.history().push_back(f);
  a.obstacles().push_back(o);
  return a;
}

TEST(ObstacleMessage, EllipsoidGetsItsInflationAndANormalisedRotation) {
  // A quaternion of norm 2 for a 90 degree yaw: normalised before use.
  const Eigen::Quaterniond yaw(Eigen::AngleAxisd(M_PI / 2, Vector3d::UnitZ()));
  const Eigen::Quaterniond q(2 * yaw.w(), 2 * yaw.x(), 2 * yaw.y(), 2 * yaw.z());
  ObstacleList list;
  ASSERT_EQ(msgs::from_msg(one_obstacle(q), &list), "");
  EXPECT_EQ(list.frame_index, 7u);
  EXPECT_DOUBLE_EQ(list.stamp_s, 100.5);
  ASSERT_EQ(list.obstacles.size(), 1u);
  const TrackedObstacle& t = list.obstacles[0];
  EXPECT_EQ(t.id, 3u);
  EXPECT_EQ(t.classification, PointClass::kDynamic);
  EXPECT_TRUE(t.class_final);
  EXPECT_FALSE(t.lost);
  EXPECT_NEAR((t.ellipsoid.semi_axes - Vector3d(0.4, 0.3, 1.0)).norm(), 0.0, 1e-6);  // + inflation 0.1
  EXPECT_NEAR((t.ellipsoid.rotation - yaw.toRotationMatrix()).norm(), 0.0, 1e-12);
  EXPECT_DOUBLE_EQ(t.ellipsoid.stamp, 100.5);
  EXPECT_EQ(t.ellipsoid.velocity, Vector3d(0.0, 1.5, 0.0));
  ASSERT_EQ(t.history.size(), 1u);
  EXPECT_DOUBLE_EQ(t.history[0].stamp_s, 100.0);
  EXPECT_EQ(t.history[0].center_m, Vector3d(1.9, 0.0, 0.0));
}

TEST(ObstacleMessage, ZeroQuaternionIsSkippedByRefreeNotFatal) {
  ObstacleList list;
  ASSERT_EQ(msgs::from_msg(one_obstacle(Eigen::Quaterniond(0, 0, 0, 0)), &list), "");
  EXPECT_FALSE(list.obstacles[0].ellipsoid.rotation.allFinite());
  LocalOccupancyMap map(LocalMapConfig{}, Vector3d::Zero());
  const RefreeResult r = map.refree(list, RefreeConfig{});
  EXPECT_EQ(r.dynamic_applied, 1u);
  EXPECT_EQ(r.invalid_skipped, 1u);  // the ellipsoid; the footprint box is still used
}

TEST(ObstacleMessage, UnknownClassificationRefusesTheList) {
  auto a = one_obstacle(Eigen::Quaterniond::Identity());
  a.obstacles()[0].classification(9);
  ObstacleList list;
  EXPECT_THAT(msgs::from_msg(a, &list), HasSubstr("classification 9"));
}

TEST(ObstacleMessage, RoundTrip) {
  ObstacleList in;
  in.frame_index = 5;
  in.stamp_s = 12.0;
  TrackedObstacle t;
  t.id = 9;
  t.classification = PointClass::kDynamic;
  t.lost = true;
  t.ellipsoid.position = Vector3d(1, 2, 0.9);
  t.ellipsoid.semi_axes = Vector3d(0.3, 0.3, 0.9);
  t.ellipsoid.stamp = 12.0;
  t.history.push_back({11.9, Vector3d(1, 1.9, 0.9), Vector3d(0.3, 0.3, 0.9)});
  in.obstacles.push_back(t);
  kestrel_msgs::msg::ObstacleArray msg;
  msgs::to_msg(in, &msg);
  ObstacleList out;
  ASSERT_EQ(msgs::from_msg(msg, &out), "");
  ASSERT_EQ(out.obstacles.size(), 1u);
  EXPECT_TRUE(out.obstacles[0].lost);
  EXPECT_EQ(out.obstacles[0].ellipsoid.position, t.ellipsoid.position);
  EXPECT_EQ(out.obstacles[0].ellipsoid.semi_axes, t.ellipsoid.semi_axes);
  EXPECT_NEAR(out.obstacles[0].history[0].stamp_s, 11.9, 1e-6);
}

TEST(LocalMapMessage, BitsetsSurviveTheWire) {
  LocalGrid g(Vector3d(-1.0, -2.0, 0.0), 0.1, Eigen::Vector3i(13, 7, 5), 0.25);
  g.set_occupied({3, 4, 2}, true);
  g.set_occupied({12, 6, 4}, true);
  g.set_unknown({0, 0, 0}, true);
  g.update_inflation();
  kestrel_msgs::msg::LocalMap msg;
  msgs::to_msg(g, 5.5, &msg);
  EXPECT_EQ(msg.size_x(), 13u);
  EXPECT_EQ(msg.header().frame_id(), "world");
  const LocalGrid back = msgs::from_msg(msg);
  EXPECT_EQ(back.occupied_bits(), g.occupied_bits());
  EXPECT_EQ(back.inflated_bits(), g.inflated_bits());
  EXPECT_EQ(back.unknown_bits(), g.unknown_bits());
  EXPECT_EQ(back.origin(), g.origin());
  EXPECT_FLOAT_EQ(static_cast<float>(back.inflation()), 0.25f);
  msg.occupied().pop_back();
  EXPECT_THROW(msgs::from_msg(msg), std::invalid_argument);
}

TEST(OctomapMessage, CarriesTheBinaryStream) {
  OctomapSnapshot snap;
  snap.resolution_m = 0.1;
  snap.data = {1, -2, 3};
  kestrel_msgs::msg::Octomap msg;
  msgs::to_msg(snap, 3.0, &msg);
  EXPECT_TRUE(msg.binary());
  EXPECT_EQ(msg.id(), "OcTree");
  EXPECT_DOUBLE_EQ(msg.resolution(), 0.1);
  EXPECT_EQ(msg.data(), snap.data);
}

}  // namespace
}  // namespace kestrel::mapping
