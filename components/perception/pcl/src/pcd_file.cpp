#include "kestrel/perception_pcl/pcd_file.hpp"

#include <pcl/PCLPointCloud2.h>
#include <pcl/conversions.h>
#include <pcl/exceptions.h>
#include <pcl/io/pcd_io.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <system_error>
#include <vector>

#include "kestrel/perception_pcl/conversions.hpp"

namespace kestrel::perception::pcl_bridge {
namespace {

template <class PointT>
std::string save(const pcl::PointCloud<PointT>& cloud, const std::string& path, PcdEncoding encoding) {
  const std::string tmp = path + ".tmp";
  pcl::PCDWriter writer;
  try {
    // ASCII with 9 significant digits: every float reads back as itself.
    const int rc = encoding == PcdEncoding::kBinary ? writer.writeBinary(tmp, cloud) : writer.writeASCII(tmp, cloud, 9);
    if (rc != 0) throw pcl::IOException("pcl::PCDWriter returned " + std::to_string(rc));
  } catch (const pcl::PCLException& e) {
    std::remove(tmp.c_str());
    return path + ": PCL could not write the PCD file: " + e.what();
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    const std::string why = std::generic_category().message(errno);
    std::remove(tmp.c_str());
    return path + ": cannot rename " + tmp + " over it: " + why;
  }
  return "";
}

template <class PointT>
pcl::PointCloud<PointT> load(const std::string& path, const std::vector<std::string>& fields) {
  pcl::PCLPointCloud2 blob;
  Eigen::Vector4f origin;
  Eigen::Quaternionf orientation;
  pcl::PCDReader reader;
  // The header first: PCL's reader trusts it and crashes on a file that has none (PCL 1.13).
  int rc = -1, version = 0, data_type = 0;
  unsigned int data_idx = 0;
  try {
    rc = reader.readHeader(path, blob, origin, orientation, version, data_type, data_idx);
    if (rc == 0 && blob.fields.empty()) throw std::runtime_error(path + ": the PCD header names no fields");
    if (rc == 0) rc = reader.read(path, blob, origin, orientation, version);
  } catch (const pcl::PCLException& e) {
    throw std::runtime_error(path + ": PCL could not read it as a PCD file: " + e.what());
  }
  if (rc != 0) throw std::runtime_error(path + ": PCL could not read it as a PCD file");
  for (const std::string& name : fields) {
    const bool found = std::any_of(blob.fields.begin(), blob.fields.end(),
                                   [&](const pcl::PCLPointField& f) { return f.name == name; });
    if (!found) throw std::runtime_error(path + ": the PCD file has no field '" + name + "'");
  }
  pcl::PointCloud<PointT> cloud;
  pcl::fromPCLPointCloud2(blob, cloud);
  cloud.sensor_origin_ = origin;
  cloud.sensor_orientation_ = orientation;
  return cloud;
}

}  // namespace

std::string save_pcd(const pcl::PointCloud<pcl::PointXYZ>& cloud, const std::string& path, PcdEncoding encoding) {
  return save(cloud, path, encoding);
}

std::string save_pcd(const pcl::PointCloud<pcl::PointXYZL>& cloud, const std::string& path, PcdEncoding encoding) {
  return save(cloud, path, encoding);
}

std::string save_scan_pcd(const Scan& scan, const std::string& path, PcdEncoding encoding) {
  return save(to_pcl(scan), path, encoding);
}

pcl::PointCloud<pcl::PointXYZ> load_pcd_xyz(const std::string& path) {
  return load<pcl::PointXYZ>(path, {"x", "y", "z"});
}

Scan load_scan_pcd(const std::string& path, float max_range_m) {
  const auto cloud = load<pcl::PointXYZL>(path, {"x", "y", "z", "label"});
  try {
    return scan_from_pcl(cloud, max_range_m);
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(path + ": " + e.what());
  }
}

}  // namespace kestrel::perception::pcl_bridge
