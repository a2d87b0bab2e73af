// GlobalMap (OctoMap): the same known answers as the local map, cell-for-cell agreement with
// it, agreement with OctoMap's own insertPointCloud, .bt save/load round trip, bad files.
#include "kestrel/mapping/global_map.hpp"

#include <octomap/OcTree.h>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include "kestrel/mapping/local_map.hpp"

namespace kestrel::mapping {
namespace {

using Eigen::Vector3d;
using Eigen::Vector3f;
using Eigen::Vector3i;
using ::testing::HasSubstr;

double lo(double p) { return std::log(p / (1.0 - p)); }

Scan scan_from(const Vector3d& origin, const std::vector<Vector3d>& points, double max_range = 10.0) {
  Scan s;
  s.sensor_origin_m = origin;
  s.max_range_m = max_range;
  for (const auto& p : points) s.points_m.push_back(p.cast<float>());
  return s;
}

// A 6 x 5 x 3 m room with two boxes, seen from a few poses: points on the surfaces, with a
// share of rays left long (beyond max range) as a depth camera's far returns are.
std::vector<Scan> room_scans(int frames, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Scan> scans;
  for (int f = 0; f < frames; ++f) {
    const Vector3d origin(1.0 + 0.13 * f, 2.5 + 0.07 * f, 1.2);
    std::vector<Vector3d> pts;
    for (int i = 0; i < 3000; ++i) {
      const double a = u(rng);
      Vector3d p;
      if (a < 0.3) {
        p = Vector3d(6.0, 5.0 * u(rng), 3.0 * u(rng));  // far wall
      } else if (a < 0.45) {
        p = Vector3d(6.0 * u(rng), 5.0 * u(rng), 0.0);  // floor
      } else if (a < 0.6) {
        p = Vector3d(3.0 + 0.6 * u(rng), 1.0, 1.5 * u(rng));  // box face
      } else if (a < 0.75) {
        p = Vector3d(4.0, 3.0 + 0.8 * u(rng), 2.0 * u(rng));  // another box face
      } else {
        p = Vector3d(9.0 + 3.0 * u(rng), 5.0 * u(rng), 3.0 * u(rng));  // beyond max range
      }
      pts.push_back(p);
    }
    Scan s = scan_from(origin, pts, 6.0);
    s.frame_index = static_cast<std::uint32_t>(f);
    scans.push_back(s);
  }
  return scans;
}

TEST(GlobalMap, SingleRayKnownAnswer) {
  GlobalMap m(GlobalMapConfig{});
  const ScanResult r = m.integrate(scan_from(Vector3d(0.05, 0.05, 0.05), {Vector3d(1.05, 0.05, 0.05)}));
  ASSERT_TRUE(r.accepted);
  EXPECT_EQ(r.cells_hit, 1u);
  EXPECT_EQ(r.cells_missed, 10u);
  for (int x = 0; x < 10; ++x) EXPECT_NEAR(*m.log_odds(Vector3i(x, 0, 0)), lo(0.4), 1e-6);
  EXPECT_NEAR(*m.log_odds(Vector3i(10, 0, 0)), lo(0.7), 1e-6);
  EXPECT_FALSE(m.log_odds(Vector3i(11, 0, 0)).has_value());
  EXPECT_FALSE(m.log_odds(Vector3i(5, 1, 0)).has_value());
  EXPECT_EQ(m.leaf_count(), 11u);
  // Negative coordinates: key -1 is [-0.1, 0), key -4 is [-0.4, -0.3).
  m.integrate(scan_from(Vector3d(-0.05, -0.05, -0.05), {Vector3d(-0.35, -0.05, -0.05)}));
  EXPECT_NEAR(*m.log_odds(Vector3i(-4, -1, -1)), lo(0.7), 1e-6);
  for (int x = -3; x <= -1; ++x) EXPECT_NEAR(*m.log_odds(Vector3i(x, -1, -1)), lo(0.4), 1e-6);
  EXPECT_FALSE(m.log_odds(Vector3i(-5, -1, -1)).has_value());
  EXPECT_TRUE(m.occupied(Vector3d(-0.35, -0.05, -0.05)));
}

TEST(GlobalMap, ScanTooWideForTheBitWindowGivesTheSameAnswerThroughTheHashSet) {
  // A point 430 m away makes the scan's key box 2500^3 cells, beyond the bit window.
  GlobalMap m(GlobalMapConfig{});
  const ScanResult r = m.integrate(scan_from(Vector3d(0.05, 0.05, 0.05),
                                             {Vector3d(1.05, 0.05, 0.05), Vector3d(-249.95, 250.05, 250.05)}, 1000.0));
  ASSERT_TRUE(r.accepted);
  EXPECT_EQ(r.cells_hit, 2u);
  for (int x = 0; x < 10; ++x) EXPECT_NEAR(*m.log_odds(Vector3i(x, 0, 0)), lo(0.4), 1e-6);
  EXPECT_NEAR(*m.log_odds(Vector3i(10, 0, 0)), lo(0.7), 1e-6);
  EXPECT_NEAR(*m.log_odds(Vector3i(-2500, 2500, 2500)), lo(0.7), 1e-6);
  // Each cell once: the long ray crosses 3 * 2500 cells besides its end; it shares only the
  // sensor's cell with the short one (it runs towards -x).
  EXPECT_EQ(r.cells_missed, 10u + 3u * 2500u - 1u);
  EXPECT_EQ(m.leaf_count(), r.cells_hit + r.cells_missed);
}

TEST(GlobalMap, AgreesWithTheLocalMapCellForCell) {
  LocalMapConfig lc;
  lc.size_m = Vector3d(6.0, 6.0, 4.0);
  LocalOccupancyMap local(lc, Vector3d(3.0, 2.5, 1.5));
  GlobalMap global(GlobalMapConfig{});
  for (const Scan& s : room_scans(12, 1)) {
    ASSERT_TRUE(local.integrate(s).accepted);
    ASSERT_TRUE(global.integrate(s).accepted);
  }
  std::size_t known = 0, occupied = 0;
  for (int z = 0; z < local.size().z(); ++z)
    for (int y = 0; y < local.size().y(); ++y)
      for (int x = 0; x < local.size().x(); ++x) {
        const Vector3i k = local.origin_key() + Vector3i(x, y, z);
        const float a = local.log_odds(k);
        const auto b = global.log_odds(k);
        ASSERT_EQ(a != LocalOccupancyMap::kUnknown, b.has_value()) << k.transpose();
        if (!b) continue;
        ASSERT_EQ(a, *b) << k.transpose();
        ++known;
        occupied += local.model().occupied(a);
      }
  EXPECT_GT(known, 20000u);
  EXPECT_GT(occupied, 1000u);
  // Rays leave the 6 x 6 x 4 m local grid; the global map keeps those cells too.
  std::size_t beyond_local = 0;
  global.for_each_leaf(Vector3i(60, -100, -100), Vector3i(200, 100, 100),
                       [&](const Vector3i&, int, float) { ++beyond_local; });
  EXPECT_GT(beyond_local, 500u);
}

TEST(GlobalMap, AgreesWithOctomapInsertPointCloud) {
  GlobalMap ours(GlobalMapConfig{});
  octomap::OcTree theirs(0.1);  // OctoMap's defaults are ours
  const auto scans = room_scans(12, 2);
  for (const Scan& s : scans) {
    ours.integrate(s);
    octomap::Pointcloud cloud;
    for (const auto& p : s.points_m) cloud.push_back(p.x(), p.y(), p.z());
    const Vector3d& o = s.sensor_origin_m;
    theirs.insertPointCloud(cloud, octomap::point3d(o.x(), o.y(), o.z()), s.max_range_m);
  }
  // Compare the state (unknown / free / occupied) of every cell either map knows.
  std::size_t cells = 0, same = 0;
  const auto state = [](std::optional<float> v) { return !v ? 0 : (*v >= 0.0f ? 2 : 1); };
  theirs.expand();  // insertPointCloud prunes identical siblings; compare voxel by voxel
  for (auto it = theirs.begin_leafs(), end = theirs.end_leafs(); it != end; ++it) {
    ASSERT_EQ(it.getDepth(), 16u);
    const octomap::OcTreeKey k = it.getKey();
    const Vector3i key(k[0] - 32768, k[1] - 32768, k[2] - 32768);
    ++cells;
    same += state(ours.log_odds(key)) == state(std::optional<float>(it->getLogOdds()));
  }
  EXPECT_GT(cells, 20000u);
  std::printf("cell states agreeing with insertPointCloud: %zu of %zu\n", same, cells);
  // Different rounding in the two traversals (OctoMap's runs in float from a float origin)
  // flips a few cells at voxel corners; the update rule is the same.
  EXPECT_GT(static_cast<double>(same) / cells, 0.995) << same << " of " << cells;
}

TEST(GlobalMap, BadScansAreRefusedOrCounted) {
  GlobalMap m(GlobalMapConfig{});
  m.integrate(scan_from(Vector3d(0.05, 0.05, 0.05), {Vector3d(1.05, 0.05, 0.05)}));
  const std::size_t leaves = m.leaf_count();
  // Origin beyond the octree's +-3276.8 m.
  ScanResult r = m.integrate(scan_from(Vector3d(4000.0, 0.0, 0.0), {Vector3d(4001.0, 0.0, 0.0)}));
  EXPECT_FALSE(r.accepted);
  EXPECT_THAT(r.refusal, HasSubstr("outside the octree's bounds"));
  // Near the edge: rays that leave the key range stop there; end points outside are counted.
  r = m.integrate(scan_from(Vector3d(3276.0, 0.05, 0.05), {Vector3d(3277.5, 0.05, 0.05)}));
  EXPECT_TRUE(r.accepted);
  EXPECT_EQ(r.hits_outside, 1u);
  EXPECT_EQ(r.cells_missed, 8u);  // keys 32760 .. 32767
  r = m.integrate(scan_from(Vector3d(0.05, 0.05, 0.05), {Vector3d(std::nan(""), 0, 0)}));
  EXPECT_EQ(r.invalid, 1u);
  EXPECT_EQ(m.leaf_count(), leaves + 8);
}

class GlobalMapFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::path(::testing::TempDir()) /
           ("kestrel_mapping_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  static void write(const std::string& p, const std::string& bytes) { std::ofstream(p, std::ios::binary) << bytes; }

  // Every cell's occupied state in a box around the room.
  static std::vector<int> states(const GlobalMap& m) {
    std::vector<int> out;
    for (int z = -2; z < 32; z += 1)
      for (int y = -2; y < 52; y += 1)
        for (int x = -2; x < 125; x += 1) {
          const auto v = m.log_odds(Vector3i(x, y, z));
          out.push_back(!v ? 0 : (m.model().occupied(*v) ? 2 : 1));
        }
    return out;
  }
  std::filesystem::path dir_;
};

TEST_F(GlobalMapFiles, SaveLoadRoundTrip) {
  GlobalMap m(GlobalMapConfig{});
  for (const Scan& s : room_scans(6, 3)) m.integrate(s);
  const IoResult saved = m.save_bt(path("map.bt"));
  ASSERT_TRUE(saved.ok) << saved.message;
  EXPECT_FALSE(std::filesystem::exists(path("map.bt.tmp")));

  GlobalMap loaded(GlobalMapConfig{});
  const IoResult r = loaded.load_bt(path("map.bt"));
  ASSERT_TRUE(r.ok) << r.message;
  EXPECT_THAT(r.message, HasSubstr("map.bt"));
  const auto a = states(m), b = states(loaded);
  EXPECT_EQ(a, b);
  EXPECT_GT(std::count(a.begin(), a.end(), 2), 500);
  // .bt keeps max-likelihood occupancy only: loaded cells sit at the clamping bounds.
  std::size_t checked = 0;
  loaded.for_each_leaf(Vector3i(-100, -100, -100), Vector3i(200, 200, 200), [&](const Vector3i& k, int, float v) {
    const auto original = m.log_odds(k);
    ASSERT_TRUE(original.has_value());
    EXPECT_NEAR(v, m.model().occupied(*original) ? lo(0.97) : lo(0.12), 1e-6);
    ++checked;
  });
  EXPECT_GT(checked, 1000u);

  // The file is a standard OctoMap file: OctoMap itself reads the same occupancy.
  octomap::OcTree direct(0.1);
  ASSERT_TRUE(direct.readBinary(path("map.bt")));
  EXPECT_EQ(direct.getNumLeafNodes(), loaded.leaf_count());
}

TEST_F(GlobalMapFiles, SnapshotIsOctomapBinaryData) {
  GlobalMap m(GlobalMapConfig{});
  for (const Scan& s : room_scans(4, 4)) m.integrate(s);
  const OctomapSnapshot snap = m.snapshot();
  EXPECT_EQ(snap.id, "OcTree");
  EXPECT_DOUBLE_EQ(snap.resolution_m, 0.1);
  // What octomap_msgs::binaryMsgToMap does: readBinaryData into a tree of that resolution.
  octomap::OcTree tree(snap.resolution_m);
  std::stringstream ss(std::string(snap.data.begin(), snap.data.end()));
  tree.readBinaryData(ss);
  EXPECT_EQ(tree.getNumLeafNodes(), snap.leaf_count);
  std::size_t checked = 0;
  for (auto it = tree.begin_leafs(), end = tree.end_leafs(); it != end; ++it) {
    if (it.getDepth() != 16) continue;
    const octomap::OcTreeKey k = it.getKey();
    const auto v = m.log_odds(Vector3i(k[0] - 32768, k[1] - 32768, k[2] - 32768));
    ASSERT_TRUE(v.has_value());
    ASSERT_EQ(tree.isNodeOccupied(*it), m.model().occupied(*v));
    ++checked;
  }
  EXPECT_GT(checked, 1000u);
}

TEST_F(GlobalMapFiles, UnreadableOrCorruptFilesAreRefusedAndTheMapIsKept) {
  GlobalMap m(GlobalMapConfig{});
  for (const Scan& s : room_scans(3, 5)) m.integrate(s);
  const auto before = states(m);
  ASSERT_TRUE(m.save_bt(path("good.bt")).ok);
  std::ifstream in(path("good.bt"), std::ios::binary);
  const std::string good((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());

  const auto refused = [&](const std::string& file) {
    const IoResult r = m.load_bt(file);
    EXPECT_FALSE(r.ok) << file;
    EXPECT_THAT(r.message, HasSubstr(file));
    return r.message;
  };
  EXPECT_THAT(refused(path("missing.bt")), HasSubstr("No such file"));
  EXPECT_THAT(refused(dir_.string()), HasSubstr("is a directory"));
  write(path("garbage.bt"), std::string(5000, '\x5a'));
  EXPECT_THAT(refused(path("garbage.bt")), HasSubstr("not an OctoMap binary file"));
  write(path("truncated.bt"), good.substr(0, good.size() / 2));
  EXPECT_THAT(refused(path("truncated.bt")), HasSubstr("truncated"));
  write(path("header_only.bt"), good.substr(0, good.find("data\n")));
  EXPECT_THAT(refused(path("header_only.bt")), HasSubstr("no 'data' line"));
  write(path("trailing.bt"), good + "xx");
  EXPECT_THAT(refused(path("trailing.bt")), HasSubstr("unexpected bytes"));
  std::string wrong_size = good;
  wrong_size.replace(wrong_size.find("size "), 5, "size 1");
  write(path("wrong_size.bt"), wrong_size);
  EXPECT_THAT(refused(path("wrong_size.bt")), HasSubstr("nodes"));
  std::string deep = good.substr(0, good.find("data\n") + 5);
  for (int i = 0; i < 40; ++i) deep += std::string("\x03\x00", 2);  // child 0 has children, 40 levels
  write(path("deep.bt"), deep);
  EXPECT_THAT(refused(path("deep.bt")), HasSubstr("depth"));
  // Another resolution.
  octomap::OcTree coarse(0.2);
  coarse.updateNode(octomap::point3d(1, 1, 1), true);
  coarse.writeBinary(path("coarse.bt"));
  EXPECT_THAT(refused(path("coarse.bt")), HasSubstr("resolution 0.2 m"));

  EXPECT_EQ(states(m), before);  // nothing lost
}

TEST_F(GlobalMapFiles, UnwritablePathIsReportedAndTheMapIsKept) {
  GlobalMap m(GlobalMapConfig{});
  for (const Scan& s : room_scans(2, 6)) m.integrate(s);
  const auto before = states(m);
  const IoResult r = m.save_bt(path("no/such/dir/map.bt"));
  EXPECT_FALSE(r.ok);
  EXPECT_THAT(r.message, HasSubstr("no/such/dir/map.bt"));
  EXPECT_FALSE(m.save_bt("").ok);
  EXPECT_EQ(states(m), before);
  // An existing file is replaced only by a complete new one.
  ASSERT_TRUE(m.save_bt(path("map.bt")).ok);
  ASSERT_TRUE(m.save_bt(path("map.bt")).ok);
  GlobalMap loaded(GlobalMapConfig{});
  EXPECT_TRUE(loaded.load_bt(path("map.bt")).ok);
}

}  // namespace
}  // namespace kestrel::mapping
