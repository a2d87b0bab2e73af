// kestrel_perception_pcd: scans and clouds written as PCD and read back with PCL's own reader
// (pcl::io::loadPCDFile), as CloudCompare or pcl_viewer would open them.
#include <gtest/gtest.h>
#include <pcl/io/pcd_io.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <stdexcept>

#include "kestrel/perception_pcl/conversions.hpp"
#include "kestrel/perception_pcl/pcd_file.hpp"

using namespace kestrel::perception;
using namespace kestrel::perception::pcl_bridge;

namespace {

std::string temp_path(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("kestrel_pcd_test_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  return (dir / name).string();
}

Scan random_scan(std::size_t n) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> u(-5.0f, 5.0f);
  Scan scan;
  scan.sensor_origin = {1.5, -2.25, 1.2};
  for (std::size_t i = 0; i < n; ++i) {
    scan.points.emplace_back(u(rng), u(rng), u(rng));
    scan.classes.push_back(static_cast<PointClass>(i % 3));
  }
  return scan;
}

}  // namespace

class PcdScanRoundTrip : public ::testing::TestWithParam<PcdEncoding> {};

TEST_P(PcdScanRoundTrip, PclsReaderGetsTheSamePointsLabelsAndViewpoint) {
  const Scan scan = random_scan(1000);
  const std::string path = temp_path(GetParam() == PcdEncoding::kBinary ? "scan_binary.pcd" : "scan_ascii.pcd");
  ASSERT_EQ(save_scan_pcd(scan, path, GetParam()), "");
  EXPECT_FALSE(std::filesystem::exists(path + ".tmp"));

  pcl::PointCloud<pcl::PointXYZL> cloud;  // PCL's own reader, not ours
  ASSERT_EQ(pcl::io::loadPCDFile(path, cloud), 0);
  ASSERT_EQ(cloud.size(), scan.points.size());
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    ASSERT_EQ(cloud[i].getVector3fMap(), scan.points[i]) << i;  // bit for bit, ASCII too (9 digits)
    ASSERT_EQ(cloud[i].label, static_cast<std::uint32_t>(scan.classes[i])) << i;
  }
  EXPECT_EQ(cloud.sensor_origin_.head<3>(), Eigen::Vector3f(1.5f, -2.25f, 1.2f));

  const Scan back = load_scan_pcd(path, 7.0f);
  EXPECT_EQ(back.points, scan.points);
  EXPECT_EQ(back.classes, scan.classes);
  EXPECT_EQ(back.sensor_origin, scan.sensor_origin.cast<float>().cast<double>());
  EXPECT_EQ(back.max_range_m, 7.0f);
}

INSTANTIATE_TEST_SUITE_P(Encodings, PcdScanRoundTrip, ::testing::Values(PcdEncoding::kAscii, PcdEncoding::kBinary));

TEST(PcdFile, AnEmptyScanIsAValidFileOfNoPoints) {
  const std::string path = temp_path("empty.pcd");
  ASSERT_EQ(save_scan_pcd(Scan{}, path, PcdEncoding::kBinary), "");
  pcl::PointCloud<pcl::PointXYZL> cloud;
  ASSERT_EQ(pcl::io::loadPCDFile(path, cloud), 0);
  EXPECT_EQ(cloud.size(), 0u);
}

TEST(PcdFile, AnXyzCloudRoundTrips) {
  const std::vector<Eigen::Vector3f> points = {{0.05f, 0.15f, 0.25f}, {-3.95f, 2.05f, 0.35f}};
  const std::string path = temp_path("xyz.pcd");
  ASSERT_EQ(save_pcd(to_pcl(points), path, PcdEncoding::kAscii), "");
  EXPECT_EQ(from_pcl(load_pcd_xyz(path)), points);
}

TEST(PcdFile, ErrorsNameTheFile) {
  const std::string dir_missing = temp_path("no/such/dir/scan.pcd");
  const std::string why = save_scan_pcd(random_scan(3), dir_missing, PcdEncoding::kBinary);
  EXPECT_NE(why.find(dir_missing), std::string::npos) << why;

  const std::string xyz_only = temp_path("xyz_only.pcd");
  ASSERT_EQ(save_pcd(to_pcl(std::vector<Eigen::Vector3f>{{1, 2, 3}}), xyz_only, PcdEncoding::kAscii), "");
  try {
    load_scan_pcd(xyz_only, 5.0f);
    FAIL() << "a cloud without labels read as a scan";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(xyz_only + ": the PCD file has no field 'label'"), std::string::npos)
        << e.what();
  }

  const std::string garbage = temp_path("garbage.pcd");
  std::ofstream(garbage) << "not a point cloud\n";
  EXPECT_THROW(load_pcd_xyz(garbage), std::runtime_error);
  EXPECT_THROW(load_pcd_xyz(temp_path("absent.pcd")), std::runtime_error);

  // A binary scan cut in the middle of its data.
  const std::string cut = temp_path("cut.pcd");
  ASSERT_EQ(save_scan_pcd(random_scan(100), cut, PcdEncoding::kBinary), "");
  std::filesystem::resize_file(cut, std::filesystem::file_size(cut) - 800);
  EXPECT_THROW(load_scan_pcd(cut, 5.0f), std::runtime_error);
}

TEST(PcdFile, AForeignLabelInAFileIsRefusedWithFileAndPoint) {
  pcl::PointCloud<pcl::PointXYZL> cloud;
  pcl::PointXYZL p;
  p.x = p.y = p.z = 0.5f;
  p.label = 9;
  cloud.push_back(p);
  const std::string path = temp_path("bad_label.pcd");
  ASSERT_EQ(save_pcd(cloud, path, PcdEncoding::kBinary), "");
  try {
    load_scan_pcd(path, 5.0f);
    FAIL() << "label 9 accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(path + ": scan_from_pcl: point 0 has label 9"), std::string::npos) << e.what();
  }
}
