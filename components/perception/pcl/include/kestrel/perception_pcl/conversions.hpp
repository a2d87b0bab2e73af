// kestrel_perception's point types <-> PCL's, for users who bring PCL code to the perception
// library's public boundary (filtered_points(), clusters(), scan()). Target
// kestrel_perception_pcl (links pcl_common only). This header includes PCL: only PCL users
// include it; nothing in kestrel_perception does.
//
//   points  std::vector<Eigen::Vector3f>  <->  pcl::PointCloud<pcl::PointXYZ>  (same order)
//   Scan    (points + PointClass)         <->  pcl::PointCloud<pcl::PointXYZL>, label = the
//           PointClass number (Scan_Constants: 0 unknown, 1 static, 2 dynamic), sensor_origin_ =
//           Scan::sensor_origin (what PCD's VIEWPOINT stores), header.stamp = stamp in µs
//           (PCL's convention), header.seq = frame_index, frame_id "world"
//   labels  Dbscan's per-point cluster or kNoise  <->  std::vector<pcl::PointIndices>, one per
//           cluster in cluster order, the shape EuclideanClusterExtraction returns
//
// World frame ENU, metres. Conversions from PCL check what a foreign cloud can get wrong and
// throw std::invalid_argument naming the point (or say what they skipped); nothing is dropped
// silently.
#pragma once

#include <pcl/PointIndices.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <Eigen/Core>
#include <cstddef>
#include <vector>

#include "kestrel/perception/perception.hpp"
#include "kestrel/perception/types.hpp"

namespace kestrel::perception::pcl_bridge {

inline constexpr const char* kWorldFrame = "world";

// An unorganised cloud (height 1), is_dense when every point is finite.
pcl::PointCloud<pcl::PointXYZ> to_pcl(const std::vector<Eigen::Vector3f>& points);
// The cloud's points in order. Non-finite points (PCL marks "no return" in organised clouds with
// NaN) are skipped and counted in *skipped (if given): the perception library takes finite
// points only.
std::vector<Eigen::Vector3f> from_pcl(const pcl::PointCloud<pcl::PointXYZ>& cloud, std::size_t* skipped = nullptr);

// Throws std::invalid_argument when scan.classes is neither empty (all unknown) nor one per point.
pcl::PointCloud<pcl::PointXYZL> to_pcl(const Scan& scan);
// A PCL cloud carries no range limit, so the caller gives max_range_m. Throws
// std::invalid_argument naming the index of a non-finite point or of a label that is no
// PointClass.
Scan scan_from_pcl(const pcl::PointCloud<pcl::PointXYZL>& cloud, float max_range_m);

// Cluster c holds the indices i with labels[i] == c, ascending; kNoise points are in none.
// Throws std::invalid_argument for a label below kNoise.
std::vector<pcl::PointIndices> to_pcl_clusters(const std::vector<int>& labels);
// The clusters of the last frame (Perception::clusters(): members index filtered_points()).
std::vector<pcl::PointIndices> to_pcl_clusters(const std::vector<ClusterInfo>& clusters);
// labels[i] = the cluster holding i, or Dbscan::kNoise. Throws std::invalid_argument for an index
// >= point_count or a point in two clusters.
std::vector<int> labels_from_pcl(const std::vector<pcl::PointIndices>& clusters, std::size_t point_count);

}  // namespace kestrel::perception::pcl_bridge
