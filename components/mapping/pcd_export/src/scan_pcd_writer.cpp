#include "kestrel/mapping_export/scan_pcd_writer.hpp"

#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <system_error>

#include "kestrel/mapping/inputs.hpp"
#include "map_messages.hpp"

namespace kestrel::mapping {

ScanPcdWriter::ScanPcdWriter(std::string directory, perception::pcl_bridge::PcdEncoding encoding)
    : directory_(std::move(directory)), encoding_(encoding) {
  std::error_code ec;
  std::filesystem::create_directories(directory_, ec);
  if (ec || !std::filesystem::is_directory(directory_)) {
    throw std::runtime_error(directory_ + ": cannot create the output directory" + (ec ? ": " + ec.message() : ""));
  }
}

std::string ScanPcdWriter::file_name(std::uint32_t frame_index, std::int64_t stamp_ns) {
  char name[64];
  std::snprintf(name, sizeof name, "scan_%06u_%lld.pcd", frame_index, static_cast<long long>(stamp_ns));
  return name;
}

std::string ScanPcdWriter::write(const kestrel_msgs::msg::Scan& msg, std::string* path) {
  Scan decoded;
  const std::string refused = msgs::from_msg(msg, &decoded);
  if (!refused.empty()) return "scan " + std::to_string(msg.frame_index()) + " not written: " + refused;
  perception::Scan scan;
  scan.frame_index = decoded.frame_index;
  scan.stamp_s = decoded.stamp_s;
  scan.sensor_origin = decoded.sensor_origin_m;
  scan.max_range_m = static_cast<float>(decoded.max_range_m);
  scan.points = std::move(decoded.points_m);
  scan.classes.reserve(decoded.classes.size());
  for (PointClass c : decoded.classes) scan.classes.push_back(static_cast<perception::PointClass>(c));
  const std::int64_t stamp_ns =
      static_cast<std::int64_t>(msg.header().stamp().sec()) * 1'000'000'000 + msg.header().stamp().nanosec();
  *path = (std::filesystem::path(directory_) / file_name(msg.frame_index(), stamp_ns)).string();
  return perception::pcl_bridge::save_scan_pcd(scan, *path, encoding_);
}

}  // namespace kestrel::mapping
