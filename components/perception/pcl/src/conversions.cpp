#include "kestrel/perception_pcl/conversions.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "kestrel/perception/dbscan.hpp"

namespace kestrel::perception::pcl_bridge {
namespace {

bool finite(float x, float y, float z) { return std::isfinite(x) && std::isfinite(y) && std::isfinite(z); }

// PCL stamps are microseconds (pcl_conversions: header.stamp.toNSec() / 1000).
std::uint64_t to_pcl_stamp(double stamp_s) {
  return stamp_s > 0.0 ? static_cast<std::uint64_t>(std::llround(stamp_s * 1e6)) : 0;
}

template <class Cloud>
void start_cloud(Cloud* cloud, std::size_t n) {
  cloud->clear();
  cloud->reserve(n);
  cloud->header.frame_id = kWorldFrame;
}

}  // namespace

pcl::PointCloud<pcl::PointXYZ> to_pcl(const std::vector<Eigen::Vector3f>& points) {
  pcl::PointCloud<pcl::PointXYZ> cloud;
  start_cloud(&cloud, points.size());
  bool dense = true;
  for (const Eigen::Vector3f& p : points) {
    cloud.push_back(pcl::PointXYZ(p.x(), p.y(), p.z()));
    dense = dense && p.allFinite();
  }
  cloud.is_dense = dense;
  return cloud;
}

std::vector<Eigen::Vector3f> from_pcl(const pcl::PointCloud<pcl::PointXYZ>& cloud, std::size_t* skipped) {
  std::vector<Eigen::Vector3f> points;
  points.reserve(cloud.size());
  std::size_t bad = 0;
  for (const pcl::PointXYZ& p : cloud) {
    if (finite(p.x, p.y, p.z)) {
      points.emplace_back(p.x, p.y, p.z);
    } else {
      ++bad;
    }
  }
  if (skipped != nullptr) *skipped = bad;
  return points;
}

pcl::PointCloud<pcl::PointXYZL> to_pcl(const Scan& scan) {
  if (!scan.classes.empty() && scan.classes.size() != scan.points.size()) {
    throw std::invalid_argument("to_pcl(Scan): " + std::to_string(scan.classes.size()) + " classes for " +
                                std::to_string(scan.points.size()) + " points");
  }
  pcl::PointCloud<pcl::PointXYZL> cloud;
  start_cloud(&cloud, scan.points.size());
  bool dense = true;
  for (std::size_t i = 0; i < scan.points.size(); ++i) {
    const Eigen::Vector3f& p = scan.points[i];
    pcl::PointXYZL q;
    q.x = p.x();
    q.y = p.y();
    q.z = p.z();
    q.label = scan.classes.empty() ? 0u : static_cast<std::uint32_t>(scan.classes[i]);
    cloud.push_back(q);
    dense = dense && p.allFinite();
  }
  cloud.is_dense = dense;
  cloud.header.stamp = to_pcl_stamp(scan.stamp_s);
  cloud.header.seq = scan.frame_index;
  cloud.sensor_origin_ =
      Eigen::Vector4f(static_cast<float>(scan.sensor_origin.x()), static_cast<float>(scan.sensor_origin.y()),
                      static_cast<float>(scan.sensor_origin.z()), 0.0f);
  cloud.sensor_orientation_ = Eigen::Quaternionf::Identity();  // points are in the world frame
  return cloud;
}

Scan scan_from_pcl(const pcl::PointCloud<pcl::PointXYZL>& cloud, float max_range_m) {
  Scan scan;
  scan.stamp_s = static_cast<double>(cloud.header.stamp) * 1e-6;
  scan.frame_index = cloud.header.seq;
  scan.sensor_origin = cloud.sensor_origin_.head<3>().cast<double>();
  scan.max_range_m = max_range_m;
  scan.points.reserve(cloud.size());
  scan.classes.reserve(cloud.size());
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const pcl::PointXYZL& q = cloud[i];
    if (!finite(q.x, q.y, q.z))
      throw std::invalid_argument("scan_from_pcl: point " + std::to_string(i) + " is not finite");
    if (q.label > static_cast<std::uint32_t>(PointClass::kDynamic)) {
      throw std::invalid_argument("scan_from_pcl: point " + std::to_string(i) + " has label " +
                                  std::to_string(q.label) + ", not a PointClass (0 unknown, 1 static, 2 dynamic)");
    }
    scan.points.emplace_back(q.x, q.y, q.z);
    scan.classes.push_back(static_cast<PointClass>(q.label));
  }
  return scan;
}

std::vector<pcl::PointIndices> to_pcl_clusters(const std::vector<int>& labels) {
  std::vector<pcl::PointIndices> clusters;
  for (std::size_t i = 0; i < labels.size(); ++i) {
    const int c = labels[i];
    if (c == Dbscan::kNoise) continue;
    if (c < 0)
      throw std::invalid_argument("to_pcl_clusters: point " + std::to_string(i) + " has label " + std::to_string(c));
    if (static_cast<std::size_t>(c) >= clusters.size()) clusters.resize(static_cast<std::size_t>(c) + 1);
    clusters[static_cast<std::size_t>(c)].indices.push_back(static_cast<pcl::index_t>(i));
  }
  return clusters;
}

std::vector<pcl::PointIndices> to_pcl_clusters(const std::vector<ClusterInfo>& clusters) {
  std::vector<pcl::PointIndices> out(clusters.size());
  for (std::size_t c = 0; c < clusters.size(); ++c) {
    out[c].indices.assign(clusters[c].members.begin(), clusters[c].members.end());
  }
  return out;
}

std::vector<int> labels_from_pcl(const std::vector<pcl::PointIndices>& clusters, std::size_t point_count) {
  std::vector<int> labels(point_count, Dbscan::kNoise);
  for (std::size_t c = 0; c < clusters.size(); ++c) {
    for (const pcl::index_t i : clusters[c].indices) {
      if (i < 0 || static_cast<std::size_t>(i) >= point_count) {
        throw std::invalid_argument("labels_from_pcl: cluster " + std::to_string(c) + " holds index " +
                                    std::to_string(i) + " of a cloud of " + std::to_string(point_count) + " points");
      }
      int& label = labels[static_cast<std::size_t>(i)];
      if (label != Dbscan::kNoise) {
        throw std::invalid_argument("labels_from_pcl: point " + std::to_string(i) + " is in clusters " +
                                    std::to_string(label) + " and " + std::to_string(c));
      }
      label = static_cast<int>(c);
    }
  }
  return labels;
}

}  // namespace kestrel::perception::pcl_bridge
