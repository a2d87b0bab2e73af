// perception/scan messages -> one PCD file each (kestrel-scan-pcd), decoded by kestrel-map's
// own from_msg, so a file holds exactly the points and classes the map server fuses. Fields
// x y z label (label = the class, Scan_Constants), VIEWPOINT = the sensor origin. Tool-only:
// includes generated message code and links PCL's I/O.
#pragma once

#include <cstdint>
#include <string>

#include "kestrel/perception_pcl/pcd_file.hpp"
#include "kestrel_msgs/msg/Scan.h"

namespace kestrel::mapping {

class ScanPcdWriter {
 public:
  // Creates `directory` if needed; throws std::runtime_error naming it when it cannot.
  ScanPcdWriter(std::string directory, perception::pcl_bridge::PcdEncoding encoding);

  // Writes <directory>/scan_<frame_index, 6 digits>_<stamp in ns>.pcd (sortable by name, and the
  // two fields PCD has no place for). Returns "" with *path set, or one line saying why nothing
  // was written (a malformed message, a write error).
  std::string write(const kestrel_msgs::msg::Scan& msg, std::string* path);

  static std::string file_name(std::uint32_t frame_index, std::int64_t stamp_ns);

 private:
  std::string directory_;
  perception::pcl_bridge::PcdEncoding encoding_;
};

}  // namespace kestrel::mapping
