#include "kestrel/runtime/topics.hpp"

#include <gtest/gtest.h>

#include <set>

using namespace kestrel::runtime;

TEST(Registry, EveryTopicOnceWithRos2TypeNames) {
  std::set<std::string> names;
  for (const auto& t : all_topics()) {
    EXPECT_TRUE(names.insert(t.name).second) << "duplicate topic " << t.name;
    EXPECT_EQ(t.dds_type_name.find("::msg::dds_::"), t.dds_type_name.find("::")) << t.dds_type_name;
    EXPECT_EQ(t.dds_type_name.back(), '_');
  }
  EXPECT_EQ(kestrel::topics::depth_image.info.dds_type_name, "sensor_msgs::msg::dds_::Image_");
  EXPECT_EQ(kestrel::topics::odometry.info.ros_type_name, "nav_msgs/msg/Odometry");
  EXPECT_EQ(kestrel::topics::health.info.dds_type_name, "kestrel_msgs::msg::dds_::Health_");
}

TEST(Registry, DesignQosPresets) {
  using R = Qos::Reliability;
  using D = Qos::Durability;
  EXPECT_EQ(kestrel::topics::depth_image.info.qos.reliability, R::BestEffort);
  EXPECT_EQ(kestrel::topics::perception_scan.info.qos.depth, 2);
  EXPECT_EQ(kestrel::topics::octomap.info.qos.durability, D::TransientLocal);
  EXPECT_EQ(kestrel::topics::planner_trajectory.info.qos.reliability, R::Reliable);
  EXPECT_EQ(kestrel::topics::local_map.info.qos.describe(), "best effort, keep last 1, volatile");
}

TEST(Registry, LargeHighRateSamplesStayOnTheHost) {
  // Raw depth and per-frame scans are never for Wi-Fi; intrinsics and everything else are.
  EXPECT_TRUE(kestrel::topics::depth_image.info.host_local);
  EXPECT_TRUE(kestrel::topics::perception_scan.info.host_local);
  EXPECT_FALSE(kestrel::topics::depth_camera_info.info.host_local);
  EXPECT_FALSE(kestrel::topics::local_map.info.host_local);
  EXPECT_FALSE(kestrel::topics::health.info.host_local);
}

TEST(Registry, FindsByRegistryOrWireName) {
  ASSERT_NE(find_topic("vehicle/odometry"), nullptr);
  EXPECT_EQ(find_topic("rt/uav2/vehicle/odometry")->name, "vehicle/odometry");
  EXPECT_EQ(find_topic("rt//vehicle/odometry"), nullptr);
  EXPECT_EQ(find_topic("rt/a/b/vehicle/odometry"), nullptr);
  EXPECT_EQ(find_topic("vehicle/odometri"), nullptr);
  EXPECT_EQ(wire_name("uav1", "system/health"), "rt/uav1/system/health");
}
