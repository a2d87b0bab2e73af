// The global map's occupied voxels as points, and kestrel-map-export (.bt -> PCD): known maps
// exported and read back with PCL's own reader, the same points.
#include <gtest/gtest.h>
#include <pcl/io/pcd_io.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <stdexcept>
#include <tuple>

#include "kestrel/mapping_export/occupied_voxels.hpp"

namespace kestrel::mapping {
namespace {

using Eigen::Vector3d;
using Eigen::Vector3f;
using Eigen::Vector3i;
using Cell = std::tuple<int, int, int>;

std::string temp_path(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("kestrel_map_export_test_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  return (dir / name).string();
}

Scan scan_from(const Vector3d& origin, const std::vector<Vector3d>& points) {
  Scan s;
  s.sensor_origin_m = origin;
  s.max_range_m = 10.0;
  for (const auto& p : points) s.points_m.push_back(p.cast<float>());
  return s;
}

// The cell holding a point at resolution 0.1 m, computed here from the point.
Cell cell_of(const Vector3f& p) {
  return {static_cast<int>(std::floor(p.x() / 0.1f)), static_cast<int>(std::floor(p.y() / 0.1f)),
          static_cast<int>(std::floor(p.z() / 0.1f))};
}

std::multiset<Cell> cells_of(const std::vector<Vector3f>& points) {
  std::multiset<Cell> out;
  for (const Vector3f& p : points) out.insert(cell_of(p));
  return out;
}

// A map with one ray per hit from the origin's cell: each end cell is hit once (log-odds of
// 0.7 >= the 0.5 threshold: occupied), the cells crossed on the way are free.
GlobalMap map_with_hits(const std::vector<Vector3d>& hits) {
  GlobalMap map{GlobalMapConfig{}};
  EXPECT_TRUE(map.integrate(scan_from(Vector3d(0.05, 0.05, 0.05), hits)).accepted);
  return map;
}

}  // namespace

TEST(MapExport, OccupiedCellsBecomeTheirCentresAndFreeCellsNothing) {
  const GlobalMap map = map_with_hits({{1.05, 0.05, 0.05}, {0.05, -0.75, 0.05}, {-0.35, 0.45, 0.95}});
  const std::vector<Vector3f> centres = occupied_voxel_centres(map);
  ASSERT_EQ(centres.size(), 3u);  // 3 hits; the ~20 free cells on the rays are not exported
  std::vector<Vector3f> sorted = centres;
  std::sort(sorted.begin(), sorted.end(), [](const Vector3f& a, const Vector3f& b) { return cell_of(a) < cell_of(b); });
  // Cell k spans [0.1 k, 0.1 (k + 1)): centres at 0.1 k + 0.05.
  EXPECT_NEAR((sorted[0] - Vector3f(-0.35f, 0.45f, 0.95f)).norm(), 0.0f, 1e-6f);
  EXPECT_NEAR((sorted[1] - Vector3f(0.05f, -0.75f, 0.05f)).norm(), 0.0f, 1e-6f);
  EXPECT_NEAR((sorted[2] - Vector3f(1.05f, 0.05f, 0.05f)).norm(), 0.0f, 1e-6f);
}

TEST(MapExport, APrunedBlockGivesEveryCellItCovers) {
  // The 8 cells of the aligned 2 x 2 x 2 block at keys 10..11, 4..5, 2..3: after a .bt round
  // trip every occupied node has the same value, so OctoMap prunes them into one leaf of edge 2.
  std::vector<Vector3d> hits;
  for (int x : {10, 11})
    for (int y : {4, 5})
      for (int z : {2, 3}) hits.push_back(Vector3d(x + 0.5, y + 0.5, z + 0.5) * 0.1);
  GlobalMap map = map_with_hits(hits);
  const std::string bt = temp_path("block.bt");
  ASSERT_TRUE(map.save_bt(bt).ok);
  GlobalMap loaded{GlobalMapConfig{}};
  ASSERT_TRUE(loaded.load_bt(bt).ok);
  int block_leaves = 0;
  loaded.for_each_leaf(Vector3i(10, 4, 2), Vector3i(11, 5, 3),
                       [&](const Vector3i&, int edge, float) { block_leaves += edge == 2; });
  EXPECT_EQ(block_leaves, 1) << "the block was not pruned: this test would not test the expansion";
  const std::vector<Vector3f> centres = occupied_voxel_centres(loaded);
  std::multiset<Cell> expected;
  for (const Vector3d& h : hits) expected.insert(cell_of(h.cast<float>()));
  EXPECT_EQ(cells_of(centres), expected);
  EXPECT_THROW(occupied_voxel_centres(loaded, 7), std::length_error);
}

TEST(MapExport, TheToolWritesAPcdThatPclReadsAsTheOccupiedCells) {
  // A wall of hits 2 m ahead, seen from three origins: many occupied cells, some hit twice.
  std::vector<Vector3d> wall;
  for (int y = -10; y <= 10; ++y)
    for (int z = 0; z <= 12; ++z) wall.push_back(Vector3d(2.05, 0.1 * y + 0.05, 0.1 * z + 0.05));
  GlobalMap map{GlobalMapConfig{}};
  for (const Vector3d& o : {Vector3d(0.05, 0.05, 1.05), Vector3d(0.05, -0.55, 0.65), Vector3d(0.35, 0.45, 1.25)}) {
    ASSERT_TRUE(map.integrate(scan_from(o, wall)).accepted);
  }
  // The expected set, from the map's own per-cell answer over a box around everything.
  std::multiset<Cell> expected;
  for (int x = -5; x <= 25; ++x)
    for (int y = -15; y <= 15; ++y)
      for (int z = -5; z <= 20; ++z) {
        if (map.occupied(Vector3d(x + 0.5, y + 0.5, z + 0.5) * 0.1)) expected.insert({x, y, z});
      }
  ASSERT_EQ(expected.size(), wall.size());  // the wall, nothing else: the rays' cells are free

  const std::string bt = temp_path("wall.bt"), pcd = temp_path("wall.pcd");
  ASSERT_TRUE(map.save_bt(bt).ok);
  const std::string tool = std::string(KESTREL_BINARY_DIR) + "/bin/kestrel-map-export";
  const std::string config = std::string(KESTREL_SOURCE_DIR) + "/config/map.yaml";
  for (const char* encoding : {"", " --ascii"}) {
    std::filesystem::remove(pcd);
    ASSERT_EQ(std::system((tool + " --config " + config + encoding + " " + bt + " " + pcd + " > /dev/null").c_str()),
              0);
    pcl::PointCloud<pcl::PointXYZ> cloud;
    ASSERT_EQ(pcl::io::loadPCDFile(pcd, cloud), 0);
    std::vector<Vector3f> points;
    for (const auto& p : cloud) points.push_back(p.getVector3fMap());
    EXPECT_EQ(cells_of(points), expected) << encoding;
    for (const Vector3f& p : points) {  // each a cell centre
      const Vector3f off = p / 0.1f - (p / 0.1f).array().floor().matrix();
      EXPECT_NEAR((off - Vector3f::Constant(0.5f)).norm(), 0.0f, 1e-3f) << p.transpose();
    }
  }
}

TEST(MapExport, TheToolNamesABadMapAndFailsWithoutWriting) {
  const std::string bad = temp_path("bad.bt"), pcd = temp_path("bad.pcd"), log = temp_path("bad.log");
  std::ofstream(bad) << "# Octomap OcTree binary file\nid OcTree\nsize 5\nres 0.1\ndata\n";  // truncated
  const std::string tool = std::string(KESTREL_BINARY_DIR) + "/bin/kestrel-map-export";
  const std::string config = std::string(KESTREL_SOURCE_DIR) + "/config/map.yaml";
  const int rc = std::system((tool + " --config " + config + " " + bad + " " + pcd + " 2> " + log).c_str());
  EXPECT_EQ(WEXITSTATUS(rc), 1);
  EXPECT_FALSE(std::filesystem::exists(pcd));
  std::ifstream in(log);
  const std::string message((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(message.find(bad), std::string::npos) << message;
  const int rc_config =
      std::system((tool + " --config " + config + " --set resolution_m=-1 " + bad + " " + pcd + " 2> " + log).c_str());
  EXPECT_EQ(WEXITSTATUS(rc_config), 2);
}

}  // namespace kestrel::mapping
