// ScanPcdWriter (kestrel-scan-pcd): a perception/scan message -> a PCD file that PCL's own
// reader gives back point for point, with the classes as labels and the origin as viewpoint.
#include <gtest/gtest.h>
#include <pcl/io/pcd_io.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "kestrel/mapping_export/scan_pcd_writer.hpp"
#include "map_messages.hpp"

namespace kestrel::mapping {
namespace {

using perception::pcl_bridge::PcdEncoding;

std::string temp_dir(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("kestrel_scan_pcd_test_" + std::to_string(::getpid())) / name)
      .string();
}

kestrel_msgs::msg::Scan message() {
  Scan scan;
  scan.frame_index = 42;
  scan.stamp_s = 1700000000.25;
  scan.sensor_origin_m = Eigen::Vector3d(1.0, -2.0, 1.2);
  scan.max_range_m = 7.61;
  scan.points_m = {{3.0f, -2.0f, 1.0f}, {3.5f, -1.5f, 0.5f}, {2.25f, 0.125f, 1.75f}};
  scan.classes = {PointClass::kStatic, PointClass::kDynamic, PointClass::kUnknown};
  kestrel_msgs::msg::Scan msg;
  msgs::to_msg(scan, &msg);
  // The stamp as perception sends it, integer ns (a double of seconds would lose the last digits).
  msg.header().stamp().sec(1700000000);
  msg.header().stamp().nanosec(250000000);
  return msg;
}

}  // namespace

TEST(ScanPcdWriter, WritesTheScanAsPclReadsIt) {
  for (PcdEncoding encoding : {PcdEncoding::kBinary, PcdEncoding::kAscii}) {
    ScanPcdWriter writer(temp_dir(encoding == PcdEncoding::kBinary ? "binary" : "ascii"), encoding);
    const kestrel_msgs::msg::Scan msg = message();
    std::string path;
    ASSERT_EQ(writer.write(msg, &path), "");
    const std::int64_t stamp_ns =
        static_cast<std::int64_t>(msg.header().stamp().sec()) * 1'000'000'000 + msg.header().stamp().nanosec();
    EXPECT_EQ(std::filesystem::path(path).filename().string(), "scan_000042_" + std::to_string(stamp_ns) + ".pcd");
    EXPECT_EQ(stamp_ns, 1700000000250000000LL);

    pcl::PointCloud<pcl::PointXYZL> cloud;
    ASSERT_EQ(pcl::io::loadPCDFile(path, cloud), 0);
    ASSERT_EQ(cloud.size(), 3u);
    EXPECT_EQ(cloud[0].getVector3fMap(), Eigen::Vector3f(3.0f, -2.0f, 1.0f));
    EXPECT_EQ(cloud[2].getVector3fMap(), Eigen::Vector3f(2.25f, 0.125f, 1.75f));
    EXPECT_EQ(cloud[0].label, 1u);  // static
    EXPECT_EQ(cloud[1].label, 2u);  // dynamic
    EXPECT_EQ(cloud[2].label, 0u);  // unknown
    EXPECT_EQ(cloud.sensor_origin_.head<3>(), Eigen::Vector3f(1.0f, -2.0f, 1.2f));
  }
}

TEST(ScanPcdWriter, AMalformedMessageIsRefusedWithItsFrameAndNothingIsWritten) {
  const std::string dir = temp_dir("refused");
  ScanPcdWriter writer(dir, PcdEncoding::kBinary);
  kestrel_msgs::msg::Scan msg = message();
  msg.cloud().data().resize(10);  // shorter than its row_step says
  std::string path;
  const std::string why = writer.write(msg, &path);
  EXPECT_NE(why.find("scan 42 not written"), std::string::npos) << why;
  EXPECT_TRUE(std::filesystem::is_empty(dir));
}

TEST(ScanPcdWriter, AnUnusableDirectoryIsAnError) {
  const std::string file = temp_dir("a_file");
  std::filesystem::create_directories(std::filesystem::path(file).parent_path());
  std::ofstream(file) << "x";
  EXPECT_THROW(ScanPcdWriter(file + "/sub", PcdEncoding::kBinary), std::runtime_error);
}

}  // namespace kestrel::mapping
