// kestrel_perception_pcl: perception's point types <-> pcl::PointCloud, on hand-made clouds.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

#include "kestrel/perception_pcl/conversions.hpp"

using namespace kestrel::perception;
using namespace kestrel::perception::pcl_bridge;

TEST(PclConversions, PointsGoOverInOrderAndComeBack) {
  const std::vector<Eigen::Vector3f> points = {{1.0f, 2.0f, 3.0f}, {-0.5f, 0.25f, 1e-3f}, {100.0f, -7.0f, 0.0f}};
  const pcl::PointCloud<pcl::PointXYZ> cloud = to_pcl(points);
  ASSERT_EQ(cloud.size(), 3u);
  EXPECT_EQ(cloud.width, 3u);
  EXPECT_EQ(cloud.height, 1u);
  EXPECT_TRUE(cloud.is_dense);
  EXPECT_EQ(cloud.header.frame_id, "world");
  EXPECT_EQ(cloud[1].x, -0.5f);
  EXPECT_EQ(cloud[1].y, 0.25f);
  EXPECT_EQ(cloud[1].z, 1e-3f);
  EXPECT_EQ(cloud[2].x, 100.0f);
  std::size_t skipped = 99;
  EXPECT_EQ(from_pcl(cloud, &skipped), points);
  EXPECT_EQ(skipped, 0u);
}

TEST(PclConversions, NonFinitePointsOfAForeignCloudAreSkippedAndCounted) {
  // An organised 2 x 2 cloud as a PCL driver makes it: "no return" is NaN.
  pcl::PointCloud<pcl::PointXYZ> cloud(2, 2);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  cloud.at(0, 0) = pcl::PointXYZ(1, 1, 1);
  cloud.at(1, 0) = pcl::PointXYZ(nan, nan, nan);
  cloud.at(0, 1) = pcl::PointXYZ(2, 2, std::numeric_limits<float>::infinity());
  cloud.at(1, 1) = pcl::PointXYZ(3, 3, 3);
  cloud.is_dense = false;
  std::size_t skipped = 0;
  const std::vector<Eigen::Vector3f> points = from_pcl(cloud, &skipped);
  EXPECT_EQ(skipped, 2u);
  ASSERT_EQ(points.size(), 2u);
  EXPECT_EQ(points[0], Eigen::Vector3f(1, 1, 1));
  EXPECT_EQ(points[1], Eigen::Vector3f(3, 3, 3));
  EXPECT_FALSE(to_pcl(std::vector<Eigen::Vector3f>{{nan, 0, 0}}).is_dense);
}

TEST(PclConversions, AScanCarriesItsClassesAsLabelsAndItsOriginAsTheViewpoint) {
  Scan scan;
  scan.stamp_s = 12.345678;
  scan.frame_index = 77;
  scan.sensor_origin = {0.5, -1.0, 1.25};
  scan.max_range_m = 7.61f;
  scan.points = {{1, 0, 1}, {2, 0, 1}, {3, 0, 1}};
  scan.classes = {PointClass::kUnknown, PointClass::kStatic, PointClass::kDynamic};
  const pcl::PointCloud<pcl::PointXYZL> cloud = to_pcl(scan);
  ASSERT_EQ(cloud.size(), 3u);
  EXPECT_EQ(cloud[0].label, 0u);
  EXPECT_EQ(cloud[1].label, 1u);
  EXPECT_EQ(cloud[2].label, 2u);
  EXPECT_EQ(cloud[2].x, 3.0f);
  EXPECT_EQ(cloud.header.stamp, 12345678u);  // microseconds
  EXPECT_EQ(cloud.header.seq, 77u);
  EXPECT_EQ(cloud.sensor_origin_, Eigen::Vector4f(0.5f, -1.0f, 1.25f, 0.0f));

  const Scan back = scan_from_pcl(cloud, 7.61f);
  EXPECT_EQ(back.points, scan.points);
  EXPECT_EQ(back.classes, scan.classes);
  EXPECT_EQ(back.frame_index, 77u);
  EXPECT_DOUBLE_EQ(back.stamp_s, 12.345678);
  EXPECT_EQ(back.sensor_origin, scan.sensor_origin);
  EXPECT_EQ(back.max_range_m, 7.61f);
}

TEST(PclConversions, AScanWithoutClassesIsAllUnknownAndAMismatchIsRefused) {
  Scan scan;
  scan.points = {{1, 0, 1}, {2, 0, 1}};
  const auto cloud = to_pcl(scan);
  ASSERT_EQ(cloud.size(), 2u);
  EXPECT_EQ(cloud[0].label, 0u);
  EXPECT_EQ(cloud[1].label, 0u);
  scan.classes = {PointClass::kStatic};
  EXPECT_THROW(to_pcl(scan), std::invalid_argument);
}

TEST(PclConversions, AForeignLabelOrNaNPointIsRefusedByIndex) {
  pcl::PointCloud<pcl::PointXYZL> cloud;
  pcl::PointXYZL p;
  p.x = p.y = p.z = 1.0f;
  p.label = 1;
  cloud.push_back(p);
  p.label = 3;  // no PointClass
  cloud.push_back(p);
  try {
    scan_from_pcl(cloud, 5.0f);
    FAIL() << "label 3 accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("point 1 has label 3"), std::string::npos) << e.what();
  }
  cloud[1].label = 2;
  cloud[0].x = std::numeric_limits<float>::quiet_NaN();
  try {
    scan_from_pcl(cloud, 5.0f);
    FAIL() << "NaN accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("point 0 is not finite"), std::string::npos) << e.what();
  }
}

TEST(PclConversions, DbscanLabelsBecomePclClusterIndicesAndBack) {
  // Points 0, 3, 4 in cluster 0; 1 and 5 in cluster 1; 2 and 6 noise.
  const std::vector<int> labels = {0, 1, Dbscan::kNoise, 0, 0, 1, Dbscan::kNoise};
  const std::vector<pcl::PointIndices> clusters = to_pcl_clusters(labels);
  ASSERT_EQ(clusters.size(), 2u);
  EXPECT_EQ(clusters[0].indices, (pcl::Indices{0, 3, 4}));
  EXPECT_EQ(clusters[1].indices, (pcl::Indices{1, 5}));
  EXPECT_EQ(labels_from_pcl(clusters, labels.size()), labels);
  EXPECT_THROW(to_pcl_clusters(std::vector<int>{0, -5}), std::invalid_argument);
}

TEST(PclConversions, ClusterIndicesFromPclAreChecked) {
  std::vector<pcl::PointIndices> clusters(2);
  clusters[0].indices = {0, 2};
  clusters[1].indices = {2};  // point 2 twice
  EXPECT_THROW(labels_from_pcl(clusters, 3), std::invalid_argument);
  clusters[1].indices = {3};  // beyond the cloud
  EXPECT_THROW(labels_from_pcl(clusters, 3), std::invalid_argument);
  clusters[1].indices = {1};
  EXPECT_EQ(labels_from_pcl(clusters, 4), (std::vector<int>{0, 1, 0, Dbscan::kNoise}));
}

TEST(PclConversions, ThePipelinesClustersBecomeIndicesIntoItsFilteredPoints) {
  std::vector<ClusterInfo> clusters(2);
  clusters[0].members = {4, 1, 7};
  clusters[1].members = {0};
  const auto out = to_pcl_clusters(clusters);
  ASSERT_EQ(out.size(), 2u);
  EXPECT_EQ(out[0].indices, (pcl::Indices{4, 1, 7}));
  EXPECT_EQ(out[1].indices, (pcl::Indices{0}));
}
