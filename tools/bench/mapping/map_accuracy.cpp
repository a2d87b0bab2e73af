// Map accuracy against the simulator's true world (map server issue, item 1), in-process on a
// scenario (default paper_table1) with depth noise, Re-Free and its ablation in the same run:
//   - recall of truly occupied voxels over the observed surface,
//   - the share of observed free voxels wrongly occupied,
//   - ghost voxels left where agents walked, with Re-Free and without it.
// Inputs are truth-fed (components/mapping/README.md, "Accuracy"): the rendered noisy depth
// becomes perception's scan (kestrel_mapping_sim_feed), obstacle lists come from the agents'
// true states, the vehicle pose is exact. Voxel truth: kestrel/evaluation/voxel_truth.hpp.
//   bench_mapping_accuracy [--scenario paper_table1] [--speed 2.0] [--json FILE] [--md FILE]
#include <CLI/CLI.hpp>
#include <cstdio>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include "kestrel/common/config.hpp"
#include "kestrel/common/json.hpp"
#include "kestrel/mapping/map_server.hpp"
#include "kestrel/mapping/map_server_config.hpp"
#include "kestrel/evaluation/sim_feed.hpp"
#include "kestrel/evaluation/voxel_truth.hpp"

using namespace kestrel;
using namespace kestrel::mapping;
using evaluation::VoxelTruth;

namespace {

constexpr double kEvalZMin_m = 0.2;  // voxel rows wholly above perception's ground cut (0.15 m)

struct Score {
  std::size_t static_seen = 0, static_seen_occupied = 0;  // recall
  std::size_t free_seen = 0, free_seen_occupied = 0;      // false-occupied
  std::size_t free_far = 0, free_far_occupied = 0;        // the same, > 1 voxel from any static voxel
  std::size_t ghost_candidates = 0, ghosts = 0;
  std::size_t ghost_candidates_far = 0, ghosts_far = 0;  // more than one voxel from any static voxel
  std::size_t occupied = 0, known = 0;

  void add(const Score& o) {
    static_seen += o.static_seen;
    static_seen_occupied += o.static_seen_occupied;
    free_seen += o.free_seen;
    free_seen_occupied += o.free_seen_occupied;
    free_far += o.free_far;
    free_far_occupied += o.free_far_occupied;
    ghost_candidates += o.ghost_candidates;
    ghosts += o.ghosts;
    ghost_candidates_far += o.ghost_candidates_far;
    ghosts_far += o.ghosts_far;
    occupied += o.occupied;
    known += o.known;
  }
  double recall() const { return static_seen ? double(static_seen_occupied) / static_seen : 0.0; }
  double false_occupied() const { return free_seen ? double(free_seen_occupied) / free_seen : 0.0; }
  double false_occupied_far() const { return free_far ? double(free_far_occupied) / free_far : 0.0; }
};

// state: -1 unknown, 0 free, 1 occupied.
// seen_surface / seen_free: the observation flags to score against (the local grid uses those
// made while the voxel was inside it).
template <class State>
Score score(const VoxelTruth& truth, const Eigen::Vector3i& lo, const Eigen::Vector3i& hi,
            const std::vector<sim::AgentState>& agents_now, std::uint8_t seen_surface, std::uint8_t seen_free,
            State&& state) {
  Score s;
  for (int z = lo.z(); z <= hi.z(); ++z)
    for (int y = lo.y(); y <= hi.y(); ++y)
      for (int x = lo.x(); x <= hi.x(); ++x) {
        const Eigen::Vector3i k(x, y, z);
        const std::uint8_t f = truth.flags(k);
        const int st = state(k);
        s.known += st >= 0;
        s.occupied += st == 1;
        if (f & VoxelTruth::kStatic) {
          if (f & seen_surface) {
            ++s.static_seen;
            s.static_seen_occupied += st == 1;
          }
          continue;
        }
        if (f & VoxelTruth::kSwept) {
          if (!truth.agent_here(agents_now, k)) {
            ++s.ghost_candidates;
            s.ghosts += st == 1;
            if (!truth.near_static(k)) {
              ++s.ghost_candidates_far;
              s.ghosts_far += st == 1;
            }
          }
          continue;
        }
        if (f & seen_free) {
          ++s.free_seen;
          s.free_seen_occupied += st == 1;
          if (!truth.near_static(k)) {
            ++s.free_far;
            s.free_far_occupied += st == 1;
          }
        }
      }
  return s;
}

Score score_local(const VoxelTruth& truth, const LocalOccupancyMap& m, const std::vector<sim::AgentState>& agents) {
  const Eigen::Vector3i lo = m.origin_key().cwiseMax(truth.key_lo());
  const Eigen::Vector3i hi = (m.origin_key() + m.size() - Eigen::Vector3i::Ones()).cwiseMin(truth.key_hi());
  if ((lo.array() > hi.array()).any()) return {};
  return score(truth, lo, hi, agents, VoxelTruth::kSeenSurfaceInGrid, VoxelTruth::kSeenFreeInGrid,
               [&](const Eigen::Vector3i& k) {
    const float v = m.log_odds(k);
    if (v == LocalOccupancyMap::kUnknown) return -1;
    return m.model().occupied(v) ? 1 : 0;
  });
}

Score score_global(const VoxelTruth& truth, MapServer& server, const std::vector<sim::AgentState>& agents) {
  const Eigen::Vector3i lo = truth.key_lo(), hi = truth.key_hi();
  const Eigen::Vector3i n = hi - lo + Eigen::Vector3i::Ones();
  std::vector<std::int8_t> states(static_cast<std::size_t>(n.prod()), -1);
  const auto idx = [&](const Eigen::Vector3i& k) {
    const Eigen::Vector3i l = k - lo;
    return static_cast<std::size_t>(l.x()) + static_cast<std::size_t>(n.x()) * (l.y() + static_cast<std::size_t>(n.y()) * l.z());
  };
  server.global()
      .run([&](GlobalMap& m) {
        m.for_each_leaf(lo, hi, [&](const Eigen::Vector3i& base, int edge, float value) {
          const std::int8_t st = m.model().occupied(value) ? 1 : 0;
          const Eigen::Vector3i a = base.cwiseMax(lo), b = (base + Eigen::Vector3i::Constant(edge - 1)).cwiseMin(hi);
          for (int z = a.z(); z <= b.z(); ++z)
            for (int y = a.y(); y <= b.y(); ++y)
              for (int x = a.x(); x <= b.x(); ++x) states[idx(Eigen::Vector3i(x, y, z))] = st;
        });
        return 0;
      })
      .get();
  return score(truth, lo, hi, agents, VoxelTruth::kSeenSurface, VoxelTruth::kSeenFree,
               [&](const Eigen::Vector3i& k) { return int{states[idx(k)]}; });
}

// Six significant digits, as the committed results files have them.
double fig(double v) { return kestrel::json::significant(v, 6); }

kestrel::json::Json json_score(const Score& s) {
  return {{"recall", fig(s.recall())},
          {"static_seen", s.static_seen},
          {"static_seen_occupied", s.static_seen_occupied},
          {"false_occupied", fig(s.false_occupied())},
          {"free_seen", s.free_seen},
          {"free_seen_occupied", s.free_seen_occupied},
          {"false_occupied_beyond_one_voxel", fig(s.false_occupied_far())},
          {"free_beyond_one_voxel", s.free_far},
          {"free_beyond_one_voxel_occupied", s.free_far_occupied},
          {"ghost_candidates", s.ghost_candidates},
          {"ghosts", s.ghosts},
          {"ghost_candidates_beyond_one_voxel", s.ghost_candidates_far},
          {"ghosts_beyond_one_voxel", s.ghosts_far},
          {"occupied", s.occupied},
          {"known", s.known}};
}

const char* pass(bool ok) { return ok ? "**met**" : "**not met**"; }

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"kestrel map accuracy against the simulator's truth"};
  std::string scenario = "paper_table1";
  std::string map_config = std::string(KESTREL_SOURCE_DIR) + "/config/map.yaml";
  std::string sim_config = std::string(KESTREL_SOURCE_DIR) + "/config/sim.yaml";
  std::string json_path = "mapping_accuracy.json", md_path = "mapping_accuracy.md";
  double speed = 2.0, sample_s = 1.0;
  int max_frames = 0;
  app.add_option("--scenario", scenario, "scenario name or file");
  app.add_option("--map-config", map_config, "map server parameters");
  app.add_option("--sim-config", sim_config, "camera parameters (its camera: section)");
  app.add_option("--speed", speed, "vehicle speed along the scripted path, m/s")->check(CLI::Range(0.2, 10.0));
  app.add_option("--sample-s", sample_s, "score the local grids every this many seconds")->check(CLI::Range(0.1, 60.0));
  app.add_option("--frames", max_frames, "stop after this many frames (0 = the whole path)");
  app.add_option("--json", json_path, "JSON output");
  app.add_option("--md", md_path, "Markdown output");
  CLI11_PARSE(app, argc, argv);

  try {
    const sim::World world = sim::load_world(scenario);
    const sim::DepthCameraConfig camera = sim::DepthCameraConfig::load(sim_config);
    Config cfg = Config::from_file(map_config);
    MapServerConfig with_cfg = read_map_server_config(cfg);
    cfg.finish();
    with_cfg.save_on_exit = false;
    with_cfg.prior_map_path.clear();
    MapServerConfig without_cfg = with_cfg;
    without_cfg.refree.enabled = false;
    MapServer with_refree(with_cfg), without_refree(without_cfg);

    evaluation::FlightOptions path = evaluation::map_flight_options();
    path.speed_mps = speed;
    const evaluation::DepthScanConfig scan_cfg;  // perception's defaults, every pixel
    const evaluation::TruthObstacleConfig obstacle_cfg;
    evaluation::SimFeed feed(world, camera, path, scan_cfg, obstacle_cfg);

    const double res = with_cfg.local.resolution_m;
    const sim::Aabb& b = world.bounds();
    const Eigen::Vector3i key_lo(static_cast<int>(std::floor(b.min.x() / res)), static_cast<int>(std::floor(b.min.y() / res)),
                                 static_cast<int>(std::ceil(kEvalZMin_m / res - 1e-9)));
    const Eigen::Vector3i key_hi(static_cast<int>(std::ceil(b.max.x() / res)) - 1,
                                 static_cast<int>(std::ceil(b.max.y() / res)) - 1,
                                 static_cast<int>(std::ceil(b.max.z() / res)) - 1);
    VoxelTruth truth(world, res, key_lo, key_hi, /*sweep_margin_m=*/res);

    const int frames = max_frames > 0 ? std::min(max_frames, feed.frame_count()) : feed.frame_count();
    std::printf("%s: path %.1f m at %.1f m/s, %d frames; scoring %d x %d x %d voxels\n", scenario.c_str(),
                feed.path().length_m(), speed, frames, key_hi.x() - key_lo.x() + 1, key_hi.y() - key_lo.y() + 1,
                key_hi.z() - key_lo.z() + 1);
    Score local_with, local_without;
    std::vector<double> points, raw, agent_points, dynamic_lists;
    std::size_t refused = 0, refree_applied = 0;
    int samples = 0;
    double next_sample = sample_s;
    evaluation::SimFeedFrame f;
    double t_end = 0.0;
    for (int i = 0; i < frames && feed.next(&f, /*keep_true_depth=*/true); ++i) {
      t_end = f.t_s;
      const std::vector<sim::AgentState> agents = world.agent_states(f.t_s);
      truth.add_agents(agents);
      auto scan = std::make_shared<const Scan>(f.scan);
      auto list = std::make_shared<const ObstacleList>(f.obstacles);
      for (MapServer* s : {&with_refree, &without_refree}) s->on_odometry(f.T_world_body.translation());
      const LocalOccupancyMap& grid = with_refree.local();  // both grids move alike
      const VoxelTruth::KeyRange in_grid{grid.origin_key(), grid.origin_key() + grid.size() - Eigen::Vector3i::Ones()};
      truth.add_view(f.depth.true_depth_m, camera.intrinsics, f.T_world_camera, scan_cfg, &in_grid);
      for (MapServer* s : {&with_refree, &without_refree}) {
        refused += !s->on_scan(scan).accepted;
        s->on_obstacles(list);
        s->global().flush();  // deterministic: the octree never falls behind and drops a scan
      }
      points.push_back(static_cast<double>(f.scan.points_m.size()));
      raw.push_back(static_cast<double>(f.raw_points));
      std::size_t agent_pts = 0;
      for (PointClass c : f.scan.classes) agent_pts += c != PointClass::kStatic;
      agent_points.push_back(static_cast<double>(agent_pts));
      std::size_t dyn = 0;
      for (const TrackedObstacle& o : f.obstacles.obstacles) dyn += o.classification == PointClass::kDynamic;
      dynamic_lists.push_back(static_cast<double>(dyn));
      refree_applied += dyn;
      if (f.t_s + 1e-9 >= next_sample) {
        next_sample += sample_s;
        ++samples;
        local_with.add(score_local(truth, with_refree.local(), agents));
        local_without.add(score_local(truth, without_refree.local(), agents));
      }
      if (i % 100 == 0) std::printf("  frame %d, t = %.1f s, %zu points\n", i, f.t_s, f.scan.points_m.size());
    }
    const std::vector<sim::AgentState> agents_end = world.agent_states(t_end);
    const Score global_with = score_global(truth, with_refree, agents_end);
    const Score global_without = score_global(truth, without_refree, agents_end);

    // Voxels next to a static surface are excluded from the target: depth noise on that surface
    // marks them in both runs (the false-occupied figure counts them), so no Re-Free can tell
    // them from a person's trace. Reported apart.
    const auto removed = [](const Score& w, const Score& wo) {
      return wo.ghosts_far ? 1.0 - static_cast<double>(w.ghosts_far) / static_cast<double>(wo.ghosts_far) : 1.0;
    };
    const auto removed_all = [](const Score& w, const Score& wo) {
      return wo.ghosts ? 1.0 - static_cast<double>(w.ghosts) / static_cast<double>(wo.ghosts) : 1.0;
    };
    const double removed_global = removed(global_with, global_without);
    const double removed_local = removed(local_with, local_without);
    const double removed_global_all = removed_all(global_with, global_without);
    const double removed_local_all = removed_all(local_with, local_without);
    const Percentiles pts = summarize(points), raws = summarize(raw), apts = summarize(agent_points);
    const bool recall_ok = global_with.recall() >= 0.95 && local_with.recall() >= 0.95;
    const bool false_ok = global_with.false_occupied() <= 0.02 && local_with.false_occupied() <= 0.02;
    const bool ghost_ok = removed_global >= 0.95 && removed_local >= 0.95;
    kestrel::json::Json j;
    j["benchmark"] = "mapping_accuracy";
    j["scenario"] = scenario;
    j["seed"] = world.seed();
    j["frames"] = frames;
    j["duration_s"] = fig(t_end);
    j["path_length_m"] = fig(feed.path().length_m());
    j["speed_mps"] = fig(speed);
    j["path_min_clearance_m"] = fig(feed.path().min_clearance_m());
    j["points_per_scan"] = {{"median", fig(pts.p50)},
                            {"max", fig(pts.max)},
                            {"raw_median", fig(raws.p50)},
                            {"on_agents_median", fig(apts.p50)},
                            {"on_agents_max", fig(apts.max)}};
    j["scans_refused"] = refused;
    j["dynamic_obstacle_frames"] = refree_applied;
    j["local_samples"] = samples;
    j["global_with_refree"] = json_score(global_with);
    j["global_without_refree"] = json_score(global_without);
    j["local_with_refree"] = json_score(local_with);
    j["local_without_refree"] = json_score(local_without);
    j["ghosts_removed_global"] = fig(removed_global);
    j["ghosts_removed_local"] = fig(removed_local);
    j["ghosts_removed_global_including_next_to_static"] = fig(removed_global_all);
    j["ghosts_removed_local_including_next_to_static"] = fig(removed_local_all);
    j["targets"] = {{"recall_min", 0.95}, {"false_occupied_max", 0.02}, {"ghosts_removed_min", 0.95}};
    j["met"] = {{"recall", recall_ok}, {"false_occupied", false_ok}, {"ghosts_removed", ghost_ok}};
    std::ofstream(json_path) << kestrel::json::to_text(j);

    std::ofstream md(md_path);
    char line[640];
    md << "# Map accuracy on `" << scenario << "` (seed " << world.seed() << ")\n\n";
    md << "Made by `bench_mapping_accuracy` (tools/bench/mapping/map_accuracy.cpp) with config/map.yaml. " << frames
       << " frames at " << feed.rate_hz() << " Hz (" << t_end << " s) along a scripted path of " << feed.path().length_m()
       << " m at " << speed << " m/s, 1.2 m high, facing along the path; D455 848x480 with the noise of config/sim.yaml. "
       << "Two map servers in the same run get the same scans and obstacle lists, one with Re-Free, one without.\n\n";
    md << "**Truth-fed** (perception is not in this process): the vehicle pose is exact; the scan is the rendered noisy "
          "depth back-projected (every pixel, depth 0.3-5 m, points below 0.15 m cut as ground, 0.1 m voxel means of >= 2 "
          "points, as perception does); point classes and obstacle lists come from the agents' true states (an agent with "
          ">= 5 points within 0.15 m of its surface is observed; dynamic after 0.3 s observed moving >= 0.2 m/s; true "
          "ellipsoid; footprint boxes of the last 1 s of observed frames). Median "
       << pts.p50 << " points per scan (" << raws.p50 << " before the voxel filter), " << apts.max
       << " at most on agents.\n\n";
    md << "Definitions (voxels of 0.1 m, z from 0.2 m to the world's top, the whole world):\n\n"
          "- *truly occupied*: the voxel's closed cube meets a static obstacle (exact);\n"
          "- *swept*: an agent's true shape grown by 0.1 m met the cube at some frame;\n"
          "- *observed surface*: a noise-free return perception keeps (depth 0.3-5 m, above the ground cut) lay in it;\n"
          "- *observed free*: its centre projected into a pixel whose noise-free kept return is deeper than the centre by "
          "more than half the voxel diagonal;\n"
          "- *recall* = truly occupied observed-surface voxels that are occupied in the map / all truly occupied "
          "observed-surface voxels;\n"
          "- *false-occupied* = observed-free voxels neither truly occupied nor swept that are occupied in the map / all "
          "such voxels (also given for those more than one voxel from any truly occupied voxel);\n"
          "- *ghost*: a swept, not truly occupied voxel, occupied in the map while no agent (grown by 0.1 m) is in it. "
          "The target counts ghosts more than one voxel from any truly occupied voxel: next to a static surface the "
          "surface's own depth noise marks voxels in both runs (that is the false-occupied figure), which no Re-Free can "
          "tell from a person's trace; those are reported apart.\n\n"
          "The OctoMap is scored at the end against everything observed; the local grid every "
       << sample_s << " s (summed over " << samples
       << " samples) over its extent, against what was observed while the voxel was inside it.\n\n";
    md << "| map | recall | false-occupied | false-occ. > 1 voxel from static | ghosts > 1 voxel from static | all ghosts |\n";
    md << "| --- | --- | --- | --- | --- | --- |\n";
    const auto row = [&](const char* name, const Score& s) {
      std::snprintf(line, sizeof line,
                    "| %s | %.4f (%zu / %zu) | %.3f%% (%zu / %zu) | %.4f%% (%zu / %zu) | %zu of %zu | %zu of %zu |\n", name,
                    s.recall(), s.static_seen_occupied, s.static_seen, 100.0 * s.false_occupied(), s.free_seen_occupied,
                    s.free_seen, 100.0 * s.false_occupied_far(), s.free_far_occupied, s.free_far, s.ghosts_far,
                    s.ghost_candidates_far, s.ghosts, s.ghost_candidates);
      md << line;
    };
    row("OctoMap at the end, Re-Free", global_with);
    row("OctoMap at the end, no Re-Free", global_without);
    row("local grid, Re-Free", local_with);
    row("local grid, no Re-Free", local_without);
    std::snprintf(line, sizeof line,
                  "\nGhosts removed by Re-Free: **%.1f%%** (OctoMap), **%.1f%%** (local grid); counting the voxels next to "
                  "static surfaces too: %.1f%% and %.1f%%.\n\n",
                  100.0 * removed_global, 100.0 * removed_local, 100.0 * removed_global_all, 100.0 * removed_local_all);
    md << line;
    md << "| target | OctoMap / local grid (Re-Free) | |\n| --- | --- | --- |\n";
    std::snprintf(line, sizeof line, "| recall >= 0.95 | %.4f / %.4f | %s |\n", global_with.recall(), local_with.recall(),
                  pass(recall_ok));
    md << line;
    std::snprintf(line, sizeof line, "| false-occupied <= 2 %% | %.3f%% / %.3f%% | %s |\n", 100 * global_with.false_occupied(),
                  100 * local_with.false_occupied(), pass(false_ok));
    md << line;
    std::snprintf(line, sizeof line, "| Re-Free removes >= 95 %% of the ghosts | %.1f%% / %.1f%% | %s |\n",
                  100 * removed_global, 100 * removed_local, pass(ghost_ok));
    md << line;

    std::printf("\n%-28s %8s %10s %12s %14s %14s\n", "map", "recall", "false-occ%", "beyond 1vx %", "ghosts >1vx",
                "all ghosts");
    const auto print = [](const char* name, const Score& s) {
      std::printf("%-28s %8.4f %10.4f %12.4f %6zu/%-7zu %6zu/%-7zu\n", name, s.recall(), 100 * s.false_occupied(),
                  100 * s.false_occupied_far(), s.ghosts_far, s.ghost_candidates_far, s.ghosts, s.ghost_candidates);
    };
    print("octomap end, Re-Free", global_with);
    print("octomap end, no Re-Free", global_without);
    print("local samples, Re-Free", local_with);
    print("local samples, no Re-Free", local_without);
    std::printf("ghosts removed: %.1f%% (octomap), %.1f%% (local); with those next to static: %.1f%%, %.1f%%\n",
                100 * removed_global, 100 * removed_local, 100 * removed_global_all, 100 * removed_local_all);
    std::printf("targets: recall %s, false-occupied %s, ghosts removed %s; wrote %s and %s\n", recall_ok ? "met" : "NOT met",
                false_ok ? "met" : "NOT met", ghost_ok ? "met" : "NOT met", json_path.c_str(), md_path.c_str());
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_mapping_accuracy: %s\n", e.what());
    return 1;
  }
}
