// PCD files (PCL's point cloud format, read by CloudCompare and pcl_viewer) written and read
// through pcl::io, for perception's scans and for any cloud of points (the map's occupied voxel
// centres: kestrel-map-export). Target kestrel_perception_pcd, which links pcl_io and with it
// VTK (components/perception/README.md, "PCL": what that costs a companion computer); the
// flight processes do not link it. Includes PCL: PCL users only.
//
// A scan is written as fields x y z label (pcl::PointXYZL, label = PointClass number) with
// VIEWPOINT = the sensor origin; PCD has no place for the stamp, the frame index or the range
// limit (kestrel-scan-pcd puts the first two in the file name).
#pragma once

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <string>

#include "kestrel/perception/types.hpp"

namespace kestrel::perception::pcl_bridge {

enum class PcdEncoding { kAscii, kBinary };

// Write `<path>.tmp`, then rename it over `path`, so a reader never sees half a file. Returns ""
// or one line naming the file.
std::string save_pcd(const pcl::PointCloud<pcl::PointXYZ>& cloud, const std::string& path, PcdEncoding encoding);
std::string save_pcd(const pcl::PointCloud<pcl::PointXYZL>& cloud, const std::string& path, PcdEncoding encoding);
std::string save_scan_pcd(const Scan& scan, const std::string& path, PcdEncoding encoding);

// Throw std::runtime_error naming the file when it cannot be read or lacks a field the point
// type needs (x y z; and label for a scan); scan_from_pcl's checks apply to a scan's points.
pcl::PointCloud<pcl::PointXYZ> load_pcd_xyz(const std::string& path);
Scan load_scan_pcd(const std::string& path, float max_range_m);

}  // namespace kestrel::perception::pcl_bridge
