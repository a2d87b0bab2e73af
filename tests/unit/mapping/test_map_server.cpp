// config/map.yaml loading, the OctoMap worker (order, dropping, saving while fusing) and the
// MapServer glue: Re-Free pairing with its scan, prior-map seeding, clear, shutdown save.
#include "kestrel/mapping/map_server.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <filesystem>
#include <future>
#include <fstream>

#include "kestrel/common/config.hpp"

namespace kestrel::mapping {
namespace {

using Eigen::Vector3d;
using Eigen::Vector3i;
using ::testing::HasSubstr;

const std::string kConfigPath = std::string(KESTREL_SOURCE_DIR) + "/config/map.yaml";

std::shared_ptr<Scan> scan_from(std::uint32_t frame, const Vector3d& origin, const std::vector<Vector3d>& points) {
  auto s = std::make_shared<Scan>();
  s->frame_index = frame;
  s->stamp_s = 0.1 * frame;
  s->sensor_origin_m = origin;
  s->max_range_m = 10.0;
  for (const auto& p : points) s->points_m.push_back(p.cast<float>());
  return s;
}

// A wall of points at x = 3.05 in front of a sensor at the origin.
std::shared_ptr<Scan> wall_scan(std::uint32_t frame, double x = 3.05) {
  std::vector<Vector3d> pts;
  for (double y = -1.0; y <= 1.0; y += 0.05)
    for (double z = -0.5; z <= 0.5; z += 0.05) pts.emplace_back(x, y, z);
  return scan_from(frame, Vector3d(0.05, 0.05, 0.05), pts);
}

// A "person" (dynamic) whose footprint covers the wall cells around y = 0.
std::shared_ptr<ObstacleList> person_over_wall(std::uint32_t frame) {
  auto list = std::make_shared<ObstacleList>();
  list->frame_index = frame;
  list->stamp_s = 0.1 * frame;
  TrackedObstacle ob;
  ob.classification = PointClass::kDynamic;
  ob.lost = true;  // history only
  ob.history.push_back({0.0, Vector3d(3.05, 0.0, 0.0), Vector3d(0.01, 0.21, 0.21)});
  list->obstacles.push_back(ob);
  return list;
}

MapServerConfig test_config() {
  Config cfg = Config::from_file(kConfigPath);
  MapServerConfig c = read_map_server_config(cfg);
  cfg.finish();
  c.save_on_exit = false;
  return c;
}

TEST(MapConfig, ShippedFileLoadsWithTheDocumentedValues) {
  Config cfg = Config::from_file(kConfigPath);
  const MapServerConfig c = read_map_server_config(cfg);
  EXPECT_NO_THROW(cfg.finish());  // every key read, none unknown
  EXPECT_DOUBLE_EQ(c.local.resolution_m, 0.1);
  EXPECT_EQ(c.local.size_voxels(), Vector3i(100, 100, 40));
  EXPECT_DOUBLE_EQ(c.local.inflation_m, 0.4);
  EXPECT_DOUBLE_EQ(c.local.occupancy.prob_hit, 0.7);
  EXPECT_DOUBLE_EQ(c.global.occupancy.clamp_max, 0.97);
  EXPECT_TRUE(c.refree.enabled);
  EXPECT_EQ(c.max_queued_scans, 8u);
  EXPECT_EQ(c.prior_map_path, "");
  EXPECT_DOUBLE_EQ(c.local_rate_hz, 20.0);
  EXPECT_DOUBLE_EQ(c.odometry_timeout_s, 0.5);
}

// The defaults are the structs' initializers (declare_parameters binds them); the shipped file,
// rendered from those declarations, must load back to exactly them.
TEST(MapConfig, ShippedFileHoldsTheDeclaredDefaults) {
  Config cfg = Config::from_file(kConfigPath);
  const MapServerConfig f = read_map_server_config(cfg);
  const MapServerConfig d = default_map_server_config();
  EXPECT_EQ(f.local.resolution_m, d.local.resolution_m);
  EXPECT_EQ(f.local.size_m, d.local.size_m);
  EXPECT_EQ(f.local.size_m, Vector3d(10.0, 10.0, 4.0));
  EXPECT_EQ(f.local.inflation_m, d.local.inflation_m);
  EXPECT_EQ(f.local.recenter_margin_m, d.local.recenter_margin_m);
  EXPECT_EQ(f.local.max_voxels, d.local.max_voxels);
  EXPECT_EQ(f.local.max_voxels, 16000000u);
  EXPECT_EQ(f.local.threads, d.local.threads);
  EXPECT_EQ(f.local.occupancy.prob_hit, d.local.occupancy.prob_hit);
  EXPECT_EQ(f.local.occupancy.prob_miss, d.local.occupancy.prob_miss);
  EXPECT_EQ(f.local.occupancy.clamp_min, d.local.occupancy.clamp_min);
  EXPECT_EQ(f.local.occupancy.clamp_max, d.local.occupancy.clamp_max);
  EXPECT_EQ(f.local.occupancy.occupied_threshold, d.local.occupancy.occupied_threshold);
  EXPECT_EQ(f.global.resolution_m, d.global.resolution_m);
  EXPECT_EQ(f.global.occupancy.prob_miss, d.global.occupancy.prob_miss);
  EXPECT_EQ(f.global.occupancy.clamp_min, 0.12);  // the same rule as the local grid's
  EXPECT_EQ(f.refree.enabled, d.refree.enabled);
  EXPECT_EQ(f.refree.require_final_class, d.refree.require_final_class);
  EXPECT_EQ(f.refree.max_half_extent_m, d.refree.max_half_extent_m);
  EXPECT_EQ(f.vehicle_radius_m, d.vehicle_radius_m);
  EXPECT_EQ(f.inflation_margin_m, d.inflation_margin_m);
  EXPECT_EQ(f.max_queued_scans, d.max_queued_scans);
  EXPECT_EQ(f.prior_map_path, d.prior_map_path);
  EXPECT_EQ(f.save_path, d.save_path);
  EXPECT_EQ(f.save_path, "map.bt");
  EXPECT_EQ(f.save_on_exit, d.save_on_exit);
  EXPECT_EQ(f.local_rate_hz, d.local_rate_hz);
  EXPECT_EQ(f.octomap_rate_hz, d.octomap_rate_hz);
  EXPECT_EQ(f.odometry_timeout_s, d.odometry_timeout_s);
}

TEST(MapConfig, BadValuesNameFileAndKey) {
  const auto error = [](const std::string& override_kv) {
    try {
      Config cfg = Config::from_file(kConfigPath);
      cfg.apply_override(override_kv);
      read_map_server_config(cfg);
      cfg.finish();
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_THAT(error("resolution_m=0"), HasSubstr("resolution_m"));
  EXPECT_THAT(error("occupancy.prob_miss=0.6"), HasSubstr("occupancy.prob_miss"));
  EXPECT_THAT(error("occupancy.clamp_max=0.4"), HasSubstr("occupied_threshold"));
  // Bounds the closed range admits but the log-odds cannot take.
  EXPECT_THAT(error("occupancy.prob_hit=0.5"), HasSubstr("key 'occupancy.prob_hit': must be in (0.5, 1)"));
  EXPECT_THAT(error("occupancy.clamp_min=0"), HasSubstr("key 'occupancy.clamp_min': must be in (0, 1)"));
  EXPECT_THAT(error("local.size_m=[10, 10]"), HasSubstr("local.size_m"));
  EXPECT_THAT(error("local.recenter_margin_m=3.0"), HasSubstr("recenter_margin_m"));
  // A local map that does not fit: 100 x 100 x 100 m at 0.02 m.
  EXPECT_THAT(error("resolution_m=0.02"), HasSubstr("max_voxels"));
  EXPECT_THAT(error("persistence.save_path=''"), HasSubstr("persistence.save_path"));
  EXPECT_THAT(error("local.odometry_timeout_s=0"), HasSubstr("local.odometry_timeout_s"));
  EXPECT_THAT(error("refree.enabled=maybe"), HasSubstr("refree.enabled"));
  EXPECT_THAT(error("resolution_m=0"), HasSubstr("map.yaml"));
}

TEST(AsyncGlobalMap, RunsJobsInOrderAndDropsOnlyTheOldestScansWhenFull) {
  AsyncGlobalMap async(GlobalMap(GlobalMapConfig{}), 2, RefreeConfig{});
  // Hold the worker so the queue fills.
  std::promise<void> release;
  std::shared_future<void> gate = release.get_future().share();
  auto held = async.run([gate](GlobalMap&) { gate.wait(); });
  for (std::uint32_t f = 0; f < 5; ++f) async.submit(wall_scan(f, 3.05 + 0.1 * f));
  auto order = async.run([](GlobalMap& m) {
    // Runs after the scans that survived: the last two (walls at x = 3.35 and 3.45).
    return std::make_pair(m.occupied(Vector3d(3.35, 0.05, 0.05)), m.occupied(Vector3d(3.05, 0.05, 0.05)));
  });
  EXPECT_EQ(async.stats().scans_dropped, 3u);
  release.set_value();
  const auto [newest, oldest] = order.get();
  EXPECT_TRUE(newest);
  EXPECT_FALSE(oldest);
  async.flush();
  const AsyncGlobalMapStats s = async.stats();
  EXPECT_EQ(s.scans_integrated, 2u);
  EXPECT_EQ(s.queued, 0u);
  EXPECT_EQ(s.integrate_ms.count, 2u);
}

TEST(AsyncGlobalMap, SavesAndSnapshotsWhileScansKeepComing) {
  const std::string path = ::testing::TempDir() + "/kestrel_async_" + std::to_string(::getpid()) + ".bt";
  AsyncGlobalMap async(GlobalMap(GlobalMapConfig{}), 100, RefreeConfig{});
  async.submit(wall_scan(0));
  auto saved = async.save_bt(path);
  async.submit(wall_scan(1, 4.05));  // queued behind the save, not blocked by it
  auto snap = async.snapshot();
  const IoResult r = saved.get();
  ASSERT_TRUE(r.ok) << r.message;
  EXPECT_GT(snap.get().data.size(), 10u);
  async.flush();
  EXPECT_EQ(async.stats().scans_integrated, 2u);
  // The file holds the map as of the save: the first wall, not the second.
  GlobalMap loaded(GlobalMapConfig{});
  ASSERT_TRUE(loaded.load_bt(path).ok);
  EXPECT_TRUE(loaded.occupied(Vector3d(3.05, 0.05, 0.05)));
  EXPECT_FALSE(loaded.known(Vector3d(4.05, 0.05, 0.05)));
  std::filesystem::remove(path);
}

TEST(MapServer, RefreeWaitsForItsScan) {
  MapServer server(test_config());
  server.on_odometry(Vector3d(0.5, 0.0, 0.0));
  server.on_scan(wall_scan(0));
  EXPECT_TRUE(server.local().occupied(Vector3d(3.05, 0.05, 0.05)));
  // Frame 1's obstacles arrive before frame 1's scan: held...
  EXPECT_FALSE(server.on_obstacles(person_over_wall(1)).has_value());
  EXPECT_TRUE(server.local().occupied(Vector3d(3.05, 0.05, 0.05)));
  // ... and applied right after that scan is fused, so its points are freed too.
  server.on_scan(wall_scan(1));
  EXPECT_FALSE(server.local().occupied(Vector3d(3.05, 0.05, 0.05)));
  EXPECT_TRUE(server.local().occupied(Vector3d(3.05, 0.55, 0.05)));  // outside the footprint
  // A list for a frame already fused applies at once.
  server.on_scan(wall_scan(2));
  const auto r = server.on_obstacles(person_over_wall(2));
  ASSERT_TRUE(r.has_value());
  EXPECT_EQ(r->dynamic_applied, 1u);
  EXPECT_FALSE(server.local().occupied(Vector3d(3.05, 0.05, 0.05)));
  // The global map got the same Re-Free, after the same scans.
  server.global().flush();
  const auto global_state = server.global()
                                .run([](GlobalMap& m) {
                                  return std::make_pair(m.occupied(Vector3d(3.05, 0.05, 0.05)),
                                                        m.occupied(Vector3d(3.05, 0.55, 0.05)));
                                })
                                .get();
  EXPECT_FALSE(global_state.first);
  EXPECT_TRUE(global_state.second);
  const MapServerCounters c = server.counters();
  EXPECT_EQ(c.scans, 3u);
  EXPECT_EQ(c.obstacle_lists, 2u);
  EXPECT_EQ(c.refree_obstacles, 2u);
}

TEST(MapServer, PriorMapSeedsTheLocalGridAsItComesIntoView) {
  const std::string prior = ::testing::TempDir() + "/kestrel_prior_" + std::to_string(::getpid()) + ".bt";
  {
    // A prior seen from x = 5 with a wall at x = 8: beyond the first local grid (x -4.5 .. 5.5).
    GlobalMap m(GlobalMapConfig{});
    m.integrate(*scan_from(0, Vector3d(5.05, 0.05, 0.05), {Vector3d(8.05, 0.05, 0.05), Vector3d(8.05, 0.35, 0.05)}));
    ASSERT_TRUE(m.save_bt(prior).ok);
  }
  MapServerConfig c = test_config();
  c.prior_map_path = prior;
  MapServer server(c);
  server.on_odometry(Vector3d(0.5, 0.0, 0.0));
  ASSERT_TRUE(server.load_prior().ok);
  EXPECT_FALSE(server.local().known(Vector3d(8.05, 0.05, 0.05)));
  EXPECT_TRUE(server.local().known(Vector3d(5.45, 0.05, 0.05)));  // the prior's free ray, inside the grid
  // Fly 4 m forward: the grid scrolls and the prior's wall comes in, occupied.
  server.on_odometry(Vector3d(4.5, 0.0, 0.0));
  EXPECT_TRUE(server.local().occupied(Vector3d(8.05, 0.05, 0.05)));
  EXPECT_TRUE(server.local().occupied(Vector3d(8.05, 0.35, 0.05)));
  EXPECT_FALSE(server.local().occupied(Vector3d(7.05, 0.05, 0.05)));
  EXPECT_EQ(server.counters().recenters, 1u);
  // The global map starts from the prior too.
  EXPECT_TRUE(server.global().run([](GlobalMap& m) { return m.occupied(Vector3d(8.05, 0.05, 0.05)); }).get());
  // A bad prior is refused with its name and nothing changes.
  MapServerConfig bad = test_config();
  bad.prior_map_path = prior + ".missing";
  MapServer other(bad);
  const IoResult r = other.load_prior();
  EXPECT_FALSE(r.ok);
  EXPECT_THAT(r.message, HasSubstr(".missing"));
  std::filesystem::remove(prior);
}

TEST(MapServer, ClearAndShutdownSave) {
  const std::string path = ::testing::TempDir() + "/kestrel_exit_" + std::to_string(::getpid()) + ".bt";
  MapServerConfig c = test_config();
  c.save_on_exit = true;
  c.save_path = path;
  MapServer server(c);
  server.on_odometry(Vector3d(0.5, 0.0, 0.0));
  server.on_scan(wall_scan(0));
  server.clear();
  EXPECT_FALSE(server.local().known(Vector3d(3.05, 0.05, 0.05)));
  server.on_scan(wall_scan(1, 2.05));
  const IoResult r = server.shutdown();
  ASSERT_TRUE(r.ok) << r.message;
  GlobalMap loaded(GlobalMapConfig{});
  ASSERT_TRUE(loaded.load_bt(path).ok);
  EXPECT_TRUE(loaded.occupied(Vector3d(2.05, 0.05, 0.05)));
  EXPECT_FALSE(loaded.known(Vector3d(3.05, 0.05, 0.05)));  // cleared before
  std::filesystem::remove(path);
  // A scan whose sensor is outside the local grid is refused locally and counted.
  const ScanResult far = server.on_scan(scan_from(2, Vector3d(50.0, 0.0, 0.0), {Vector3d(51.0, 0.0, 0.0)}));
  EXPECT_FALSE(far.accepted);
  EXPECT_EQ(server.counters().scans_refused, 1u);
  EXPECT_FALSE(server.on_scan(nullptr).accepted);
  EXPECT_FALSE(server.on_obstacles(nullptr).has_value());
  EXPECT_EQ(server.counters().scans_refused, 2u);
}

TEST(AsyncGlobalMap, ScanObserverSeesEveryScanWithItsResult) {
  AsyncGlobalMap async(GlobalMap(GlobalMapConfig{}), 100, RefreeConfig{});
  std::atomic<int> seen{0}, refused{0};
  async.set_scan_observer([&](const ScanResult& r, double ms) {
    ++seen;
    refused += !r.accepted;
    EXPECT_GE(ms, 0.0);
  });
  auto bad = wall_scan(3);
  bad->sensor_origin_m = Vector3d(std::nan(""), 0.0, 0.0);
  for (auto s : {wall_scan(0), wall_scan(1), wall_scan(2), bad}) async.submit(s);
  async.flush();
  EXPECT_EQ(seen, 4);
  EXPECT_EQ(refused, 1);
}

TEST(MapServer, SaveAsyncReportsFromTheWorkerAndKeepsTheMap) {
  MapServer server(test_config());
  server.on_odometry(Vector3d::Zero());
  ASSERT_TRUE(server.on_scan(wall_scan(0)).accepted);
  const auto dir = std::filesystem::temp_directory_path() / "kestrel_test_save_async";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const std::string good = (dir / "map.bt").string();
  const std::string unwritable = (dir / "missing-dir" / "map.bt").string();
  std::promise<IoResult> first, second;
  server.save_async(unwritable, [&](const IoResult& r) { first.set_value(r); });
  server.save_async(good, [&](const IoResult& r) { second.set_value(r); });
  const IoResult a = first.get_future().get(), b = second.get_future().get();
  EXPECT_FALSE(a.ok);
  EXPECT_THAT(a.message, HasSubstr(unwritable));
  EXPECT_TRUE(b.ok) << b.message;
  EXPECT_GT(std::filesystem::file_size(good), 0u);
  // The failed save cost nothing: the wall is still in both maps.
  EXPECT_TRUE(server.local().occupied(Vector3d(3.05, 0.0, 0.0)));
  GlobalMap reread(GlobalMapConfig{});
  ASSERT_TRUE(reread.load_bt(good).ok);
  EXPECT_TRUE(reread.occupied(Vector3d(3.05, 0.0, 0.0)));
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace kestrel::mapping
