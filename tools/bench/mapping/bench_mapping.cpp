// Mapping benchmark: per frame, the local-grid update (ray casting + Re-Free), its export to
// the planner's inflated LocalGrid, and the OctoMap integration (same cells, same rule), each
// as median and p99, with OctoMap's own insertPointCloud on the same scans as the baseline.
// Also: agreement with the baseline, false-occupied voxels with and without Re-Free against
// the scene's truth, and the cost of a map/octomap snapshot and a .bt save.
// Scenes: "synthetic" (a closed room, synthetic_scene.hpp) or a simulator scenario such as
// "paper_table1" (kestrel_sim_world rendered along a scripted path, every 848 x 480 pixel,
// filtered as perception does: kestrel/evaluation/sim_feed.hpp).
//   bench_mapping [--scene synthetic|paper_table1|<scenario>] [--frames 150] [--pixel-step 2]
//                 [--seed 1] [--json mapping_bench.json] [--frames-cache FILE]
//                 [--local-size 10 10 4] [--threads 1] [--max-range 5]
#include <octomap/OcTree.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <memory>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "kestrel/common/clock.hpp"
#include "kestrel/common/json.hpp"
#include "kestrel/common/stats.hpp"
#include "kestrel/mapping/global_map.hpp"
#include "kestrel/mapping/local_map.hpp"
#include "kestrel/evaluation/sim_feed.hpp"
#include "frame_cache.hpp"
#include "synthetic_scene.hpp"

#include <time.h>

using namespace kestrel;
using namespace kestrel::mapping;

namespace {

struct Series {
  std::string name;
  std::string what;
  std::vector<double> ms;      // wall clock
  std::vector<double> cpu_ms;  // this thread's CPU time: less disturbed on a shared machine
};

// Times one call into a series (wall and thread CPU time).
class Stopwatch {
 public:
  explicit Stopwatch(Series* s) : s_(s), wall_(SteadyClock::now()), cpu_(thread_cpu_ms()) {}
  ~Stopwatch() {
    s_->ms.push_back(ms_since(wall_));
    s_->cpu_ms.push_back(thread_cpu_ms() - cpu_);
  }

 private:
  Series* s_;
  SteadyClock::time_point wall_;
  double cpu_;
};


// Six significant digits, as the committed results files have them.
double fig(double v) { return kestrel::json::significant(v, 6); }

kestrel::json::Json json_stats(const Percentiles& p) {
  return {{"median_ms", fig(p.p50)}, {"p99_ms", fig(p.p99)}, {"mean_ms", fig(p.mean)}, {"max_ms", fig(p.max)},
          {"count", p.count}};
}

using StaticBox = std::function<bool(const Eigen::Vector3d&, const Eigen::Vector3d&)>;

// Occupied voxels of the local map that meet nothing static even with a one-voxel tolerance.
std::pair<std::size_t, std::size_t> false_occupied(const LocalOccupancyMap& m, const StaticBox& static_box) {
  std::size_t occupied = 0, wrong = 0;
  const double res = m.config().resolution_m;
  for (int z = 0; z < m.size().z(); ++z)
    for (int y = 0; y < m.size().y(); ++y)
      for (int x = 0; x < m.size().x(); ++x) {
        const Eigen::Vector3i k = m.origin_key() + Eigen::Vector3i(x, y, z);
        if (!m.model().occupied(m.log_odds(k))) continue;
        ++occupied;
        const Eigen::Vector3d lo = k.cast<double>() * res - Eigen::Vector3d::Constant(res);
        const Eigen::Vector3d hi = lo + Eigen::Vector3d::Constant(3 * res);
        if (!static_box(lo, hi)) ++wrong;
      }
  return {occupied, wrong};
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"kestrel mapping benchmark"};
  int frames = 150;
  unsigned seed = 1;
  int pixel_step = 0;  // 0: 2 for the synthetic scene, 1 (all 848 x 480) for a simulator scenario
  std::string json_path = "mapping_bench.json";
  std::string cache_path;
  std::vector<double> local_size{10.0, 10.0, 4.0};
  int threads = 1;
  double max_range = 0.0;
  std::string scene_name = "synthetic";
  app.add_option("--scene", scene_name, "synthetic, or a simulator scenario (paper_table1)");
  app.add_option("--frames", frames, "frames at 30 Hz")->check(CLI::Range(10, 10000));
  app.add_option("--seed", seed, "scene seed");
  app.add_option("--pixel-step", pixel_step, "use every n-th pixel of 848x480 (default 2 synthetic, 1 simulator)")
      ->check(CLI::Range(0, 8));
  app.add_option("--json", json_path, "where to write the JSON results");
  app.add_option("--frames-cache", cache_path, "reuse generated frames from this file (written if missing)");
  app.add_option("--local-size", local_size, "local grid extent x y z, m (a grid larger than the room never forgets)")
      ->expected(3);
  app.add_option("--threads", threads, "threads casting rays into the local grid")->check(CLI::Range(1, 16));
  app.add_option("--max-range", max_range, "override the scans' max range (m; default 5)")->check(CLI::Range(0.5, 20.0));
  CLI11_PARSE(app, argc, argv);

  if (pixel_step == 0) pixel_step = scene_name == "synthetic" ? 2 : 1;
  bench::SceneConfig sc;
  sc.seed = seed;
  sc.pixel_step = pixel_step;
  bench::SyntheticScene scene(sc);
  const bool synthetic = scene_name == "synthetic";
  std::unique_ptr<sim::World> world;
  if (!synthetic) world = std::make_unique<sim::World>(sim::load_world(scene_name));
  std::vector<bench::Frame> input;
  const std::string tag = "v2 " + scene_name + " seed " + std::to_string(seed) + " frames " + std::to_string(frames) +
                          " step " + std::to_string(pixel_step);
  std::string scene_text;
  if (cache_path.empty() || !bench::load_frames(cache_path, tag, &input)) {
    input.clear();
    if (synthetic) {
      std::printf("generating %d frames (848x480 every %d px, voxel filter %.2f m)...\n", frames, pixel_step,
                  sc.voxel_filter_m);
      for (int i = 0; i < frames; ++i) input.push_back(scene.frame(i));
    } else {
      evaluation::DepthScanConfig dc;  // perception's filtering
      dc.pixel_stride = pixel_step;
      evaluation::SimFeed feed(*world, sim::DepthCameraConfig::load(std::string(KESTREL_SOURCE_DIR) + "/config/sim.yaml"),
                                evaluation::map_flight_options(), dc, evaluation::TruthObstacleConfig{});
      std::printf("rendering %d of %d frames of %s (848x480 every %d px, perception's filtering)...\n",
                  std::min(frames, feed.frame_count()), feed.frame_count(), scene_name.c_str(), pixel_step);
      evaluation::SimFeedFrame f;
      for (int i = 0; i < frames && feed.next(&f); ++i) {
        input.push_back(bench::Frame{f.scan, f.obstacles, f.T_world_body.translation(), f.raw_points});
      }
      frames = static_cast<int>(input.size());
    }
    if (!cache_path.empty()) bench::save_frames(cache_path, tag, input);
  }
  frames = static_cast<int>(input.size());
  if (synthetic) {
    std::ostringstream os;
    os << "synthetic room 20x20x3 m, " << sc.pillars << " pillars, " << sc.people << " walking people, D455 848x480 every "
       << pixel_step << " px, voxel filter " << sc.voxel_filter_m << " m";
    scene_text = os.str();
  } else {
    std::ostringstream os;
    os << scene_name << " (kestrel_sim_world, noisy D455 848x480 every " << pixel_step
       << " px, scripted path at 2 m/s; perception's filtering: depth 0.3-5 m, ground cut 0.15 m, 0.1 m voxel means of >= 2 points)";
    scene_text = os.str();
  }
  const StaticBox static_box = synthetic ? StaticBox([&](const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
    return scene.static_box(lo, hi);
  })
                                         : StaticBox([&](const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
                                             sim::Aabb b;
                                             b.min = lo;
                                             b.max = hi;
                                             return world->static_occupied_box(b);
                                           });
  if (max_range > 0.0) {
    for (bench::Frame& f : input) f.scan.max_range_m = max_range;
  }
  std::vector<double> points, raw;
  for (const bench::Frame& f : input) {
    points.push_back(static_cast<double>(f.scan.points_m.size()));
    raw.push_back(static_cast<double>(f.raw_points));
  }

  LocalMapConfig lc;  // the defaults of config/map.yaml
  lc.inflation_m = 0.4;
  lc.size_m = Eigen::Vector3d(local_size[0], local_size[1], local_size[2]);
  lc.threads = threads;
  LocalOccupancyMap local(lc, input.front().vehicle_m);
  LocalMapConfig lc_plain = lc;
  lc_plain.threads = 1;
  LocalOccupancyMap local_no_refree(lc_plain, input.front().vehicle_m);
  GlobalMap global(GlobalMapConfig{});
  octomap::OcTree baseline(0.1);  // OctoMap's defaults = ours
  const RefreeConfig refree;
  RefreeConfig no_refree;
  no_refree.enabled = false;

  Series integrate{"local_integrate", "local grid: ray casting one scan", {}, {}};
  Series refree_ms{"local_refree", "local grid: Re-Free of the frame's obstacles", {}, {}};
  Series local_update{"local_update", "local grid per scan: scroll + integrate + Re-Free", {}, {}};
  Series local_export{"local_export", "local grid -> inflated LocalGrid (map/local, 20 Hz)", {}, {}};
  Series inflation{"inflation_recompute", "LocalGrid::update_inflation on the exported grid", {}, {}};
  Series octo{"octomap_update", "our OctoMap path per scan: integrate + Re-Free", {}, {}};
  Series octo_integrate{"octomap_integrate", "our OctoMap path: integrate only", {}, {}};
  Series base{"octomap_insertPointCloud", "baseline: OcTree::insertPointCloud(scan, origin, max_range)", {}, {}};
  Series snapshot_ms{"octomap_snapshot", "writeBinaryData for map/octomap (every 30th frame)", {}, {}};
  std::size_t recenters = 0, cells_updated = 0;

  ScanResult r;
  for (const bench::Frame& f : input) {
    {
      Stopwatch all(&local_update);
      recenters += local.recenter(f.vehicle_m);
      {
        Stopwatch w(&integrate);
        r = local.integrate(f.scan);
      }
      Stopwatch w(&refree_ms);
      local.refree(f.obstacles, refree);
    }
    cells_updated += r.cells_hit + r.cells_missed;
    if (!r.accepted) std::printf("refused: %s\n", r.refusal.c_str());

    LocalGrid grid(Eigen::Vector3d::Zero(), 1.0, Eigen::Vector3i::Ones(), 0.0);
    {
      Stopwatch w(&local_export);
      grid = local.to_local_grid();
    }
    {
      Stopwatch w(&inflation);
      grid.update_inflation();
    }

    local_no_refree.recenter(f.vehicle_m);
    local_no_refree.integrate(f.scan);

    {
      Stopwatch all(&octo);
      {
        Stopwatch w(&octo_integrate);
        global.integrate(f.scan);
      }
      global.refree(f.obstacles, refree);
    }

    octomap::Pointcloud cloud;
    cloud.reserve(f.scan.points_m.size());
    for (const auto& p : f.scan.points_m) cloud.push_back(p.x(), p.y(), p.z());
    const Eigen::Vector3d& o = f.scan.sensor_origin_m;
    {
      Stopwatch w(&base);
      baseline.insertPointCloud(cloud, octomap::point3d(o.x(), o.y(), o.z()), f.scan.max_range_m);
    }

    if (f.scan.frame_index % 30 == 29) {
      Stopwatch w(&snapshot_ms);
      const OctomapSnapshot snap = global.snapshot();
    }
  }

  // Save cost.
  const std::string bt_path = (std::filesystem::temp_directory_path() / "kestrel_bench_map.bt").string();
  auto t0 = SteadyClock::now();
  const IoResult saved = global.save_bt(bt_path);
  const double save_ms = ms_since(t0);
  const auto bt_bytes = saved.ok ? std::filesystem::file_size(bt_path) : 0;
  std::filesystem::remove(bt_path);

  // Agreement of our OctoMap path with the baseline, voxel by voxel (without Re-Free, which the
  // baseline lacks: a second pass of ours with Re-Free off).
  GlobalMap plain(GlobalMapConfig{});
  for (const bench::Frame& f : input) plain.integrate(f.scan);
  baseline.expand();
  std::size_t compared = 0, agree = 0;
  for (auto it = baseline.begin_leafs(), end = baseline.end_leafs(); it != end; ++it) {
    const octomap::OcTreeKey k = it.getKey();
    const auto v = plain.log_odds(Eigen::Vector3i(k[0] - 32768, k[1] - 32768, k[2] - 32768));
    const int a = !v ? 0 : (*v >= 0.0f ? 2 : 1);
    const int b = it->getLogOdds() >= 0.0f ? 2 : 1;
    ++compared;
    agree += a == b;
  }
  // Local vs global (ours, both with Re-Free) over the final local grid, cells both know.
  std::size_t both = 0, same_state = 0, same_value = 0;
  for (int z = 0; z < local.size().z(); ++z)
    for (int y = 0; y < local.size().y(); ++y)
      for (int x = 0; x < local.size().x(); ++x) {
        const Eigen::Vector3i k = local.origin_key() + Eigen::Vector3i(x, y, z);
        const float a = local.log_odds(k);
        const auto b = global.log_odds(k);
        if (a == LocalOccupancyMap::kUnknown || !b) continue;
        ++both;
        same_state += local.model().occupied(a) == local.model().occupied(*b);
        same_value += a == *b;
      }
  const auto [occ_refree, wrong_refree] = false_occupied(local, static_box);
  const auto [occ_plain, wrong_plain] = false_occupied(local_no_refree, static_box);

  const std::vector<Series*> all = {&integrate, &refree_ms,      &local_update, &local_export, &inflation,
                                    &octo,      &octo_integrate, &base,         &snapshot_ms};
  std::map<std::string, Percentiles> s, cpu;
  for (Series* x : all) {
    s[x->name] = summarize(x->ms);
    cpu[x->name] = summarize(x->cpu_ms);
  }
  const Percentiles pts = summarize(points), raws = summarize(raw);
  const double ratio_octo = s["octomap_insertPointCloud"].p50 / s["octomap_integrate"].p50;
  const double ratio_local = s["octomap_insertPointCloud"].p50 / s["local_update"].p50;
  const double cpu_ratio_octo = cpu["octomap_insertPointCloud"].p50 / cpu["octomap_integrate"].p50;
  const double cpu_ratio_local = cpu["octomap_insertPointCloud"].p50 / cpu["local_update"].p50;

  std::printf("\n%d frames, points per scan after the voxel filter: median %.0f, max %.0f (raw %.0f)\n", frames,
              pts.p50, pts.max, raws.p50);
  std::printf("%-26s %10s %10s %10s %10s   %s\n", "per frame", "median ms", "p99 ms", "cpu med", "cpu p99", "what");
  for (Series* x : all) {
    std::printf("%-26s %10.3f %10.3f %10.3f %10.3f   %s\n", x->name.c_str(), s[x->name].p50, s[x->name].p99,
                cpu[x->name].p50, cpu[x->name].p99, x->what.c_str());
  }
  std::printf("insertPointCloud / our OctoMap integrate (median): %.2fx wall, %.2fx cpu\n", ratio_octo, cpu_ratio_octo);
  std::printf("insertPointCloud / local update (median): %.2fx wall, %.2fx cpu\n", ratio_local, cpu_ratio_local);
  std::printf("voxel states equal to insertPointCloud's: %zu of %zu (%.4f%%)\n", agree, compared,
              100.0 * agree / std::max<std::size_t>(compared, 1));
  std::printf("local vs our OctoMap over the final local grid: %zu of %zu states equal, %zu log-odds identical\n",
              same_state, both, same_value);
  std::printf("false-occupied voxels in the local grid: %zu of %zu with Re-Free, %zu of %zu without\n", wrong_refree,
              occ_refree, wrong_plain, occ_plain);
  std::printf(".bt save %.1f ms, %zu bytes, %zu leaves; scrolls %zu\n", save_ms, static_cast<std::size_t>(bt_bytes),
              global.leaf_count(), recenters);

  std::ostringstream scene_line;
  scene_line << scene_text << ", max range " << input.front().scan.max_range_m << " m";
  kestrel::json::Json j;
  j["benchmark"] = "mapping";
  j["scene"] = scene_line.str();
  j["frames"] = frames;
  j["points_per_scan"] = {{"median", fig(pts.p50)}, {"max", fig(pts.max)}, {"raw_median", fig(raws.p50)}};
  j["local_threads"] = threads;
  j["local_grid"] = {{"size_voxels", {local.size().x(), local.size().y(), local.size().z()}},
                     {"resolution_m", fig(lc.resolution_m)},
                     {"inflation_m", fig(lc.inflation_m)}};
  kestrel::json::Json& timings = j["timings"] = kestrel::json::Json::object();
  for (const Series* x : all) {
    timings[x->name] = {{"wall", json_stats(s[x->name])}, {"thread_cpu", json_stats(cpu[x->name])}};
  }
  j["ratio_insertPointCloud_over_octomap_integrate"] = fig(ratio_octo);
  j["ratio_insertPointCloud_over_local_update"] = fig(ratio_local);
  j["cpu_ratio_insertPointCloud_over_octomap_integrate"] = fig(cpu_ratio_octo);
  j["cpu_ratio_insertPointCloud_over_local_update"] = fig(cpu_ratio_local);
  j["agreement_with_insertPointCloud"] = {{"voxels", compared}, {"equal_state", agree}};
  j["local_vs_octomap"] = {{"voxels", both}, {"equal_state", same_state}, {"equal_log_odds", same_value}};
  j["false_occupied"] = {{"with_refree", wrong_refree},
                         {"occupied_with_refree", occ_refree},
                         {"without_refree", wrong_plain},
                         {"occupied_without_refree", occ_plain}};
  j["bt_save_ms"] = fig(save_ms);
  j["bt_bytes"] = bt_bytes;
  j["octomap_leaves"] = global.leaf_count();
  j["cells_updated_per_scan_mean"] = fig(static_cast<double>(cells_updated) / frames);
  std::ofstream(json_path) << kestrel::json::to_text(j);
  std::printf("wrote %s\n", json_path.c_str());
  return 0;
}
