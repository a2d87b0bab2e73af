// Kestrel's voxel filter + DBSCAN against PCL's VoxelGrid + EuclideanClusterExtraction (the
// reference, kestrel/perception_pcl/reference.hpp) on the same simulated D455 frames: a
// scripted paper_table1 flight (848 x 480, the camera of config/sim.yaml, noise on), each
// frame back-projected with the shipped settings, then filtered and clustered by both, one
// thread pinned to one core. Per stage median and p99 of wall and thread-CPU time, the ratios
// PCL / Kestrel from the same run, and the agreement on every frame.
//
//   bench_perception_pcl [--scenario paper_table1] [--seed 1] [--frames 0] [--cpu 0]
//                        [--out tools/bench/perception/results]
#include <time.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>

#include "kestrel/common/clock.hpp"
#include "kestrel/common/stats.hpp"
#include "kestrel/perception/depth_projection.hpp"
#include "kestrel/perception/perception_config.hpp"
#include "kestrel/perception_pcl/agreement.hpp"
#include "kestrel/perception_pcl/reference.hpp"
#include "pin_cpu.hpp"
#include "sim_flight_run.hpp"

using namespace kestrel;
using namespace kestrel::perception;
using namespace kestrel::perception::bench;

namespace {

using Json = nlohmann::ordered_json;  // keys in the order written

// Figures to 4 decimals (0.1 µs in ms): what a person reads, and diffs stay small between runs.
double fig(double v) { return std::round(v * 1e4) / 1e4; }

// Wall and CPU time of one call, appended to the two series.
struct Timed {
  std::vector<double> wall_ms, cpu_ms;
  void run(const std::function<void()>& fn) {
    const double c0 = thread_cpu_ms();
    const auto w0 = SteadyClock::now();
    fn();
    wall_ms.push_back(ms_since(w0));
    cpu_ms.push_back(thread_cpu_ms() - c0);
  }
  Json json() const {
    const Percentiles w = summarize(wall_ms), c = summarize(cpu_ms);
    return {{"wall_p50_ms", fig(w.p50)},
            {"wall_p99_ms", fig(w.p99)},
            {"cpu_p50_ms", fig(c.p50)},
            {"cpu_p99_ms", fig(c.p99)}};
  }
};

std::vector<double> sums(const std::vector<double>& a, const std::vector<double>& b) {
  std::vector<double> s(a.size());
  for (std::size_t i = 0; i < a.size(); ++i) s[i] = a[i] + b[i];
  return s;
}

// PCL / Kestrel at the median and at p99 of CPU time.
Json ratio(const std::vector<double>& pcl_cpu, const std::vector<double>& ours_cpu) {
  const Percentiles p = summarize(pcl_cpu), o = summarize(ours_cpu);
  return {{"cpu_p50", fig(p.p50 / std::max(1e-9, o.p50))}, {"cpu_p99", fig(p.p99 / std::max(1e-9, o.p99))}};
}

// Everything measured over the timed frames of one run.
struct Results {
  Timed ours_filter, ours_cluster, pcl_filter, pcl_cluster;
  std::vector<double> raw_points, voxel_points, ari;
  std::size_t unmatched_voxels = 0, ours_clusters = 0, pcl_clusters = 0, identical = 0;
  double max_centroid_diff_m = 0.0;

  Timed ours_total() const {
    return {sums(ours_filter.wall_ms, ours_cluster.wall_ms), sums(ours_filter.cpu_ms, ours_cluster.cpu_ms)};
  }
  Timed pcl_total() const {
    return {sums(pcl_filter.wall_ms, pcl_cluster.wall_ms), sums(pcl_filter.cpu_ms, pcl_cluster.cpu_ms)};
  }
  double ari_min() const { return ari.empty() ? 0.0 : *std::min_element(ari.begin(), ari.end()); }
};

// Renders, back-projects, filters and clusters every frame with both, timing the stages after
// the warm-up, and measures the agreement on each timed frame.
Results run_frames(SimFlightRun* run, const PerceptionConfig& config, int frames, int warmup) {
  VoxelFilter ours_filter(config.filter);
  Dbscan ours_cluster(config.cluster);
  pcl_bridge::PclVoxelGrid pcl_filter(config.filter);
  pcl_bridge::PclEuclideanClusters pcl_cluster(config.cluster.eps_m, config.cluster.min_points);
  Results r;
  std::vector<Eigen::Vector3f> raw, ours_voxels, pcl_voxels;
  std::vector<std::uint32_t> counts;
  std::vector<Eigen::Vector2f> z_ranges;
  std::vector<int> ours_labels, pcl_labels;
  const int n = frames > 0 ? std::min(frames + warmup, run->frame_count()) : run->frame_count();
  for (int k = 0; k < n; ++k) {
    const DepthImageView view = run->render(k);
    const Eigen::Isometry3d T_world_camera = run->flight().pose(run->stamp(k)) * run->camera_config().T_body_camera;
    project_depth(view, run->camera_config().intrinsics, T_world_camera, config.projection, &raw);
    if (raw.empty()) continue;  // on the ground the camera sees nothing
    const bool timed = k >= warmup;
    Timed scratch;
    int ours_n = 0, pcl_n = 0;
    (timed ? r.ours_filter : scratch).run([&] { ours_filter.filter(raw, &ours_voxels, &counts, &z_ranges); });
    (timed ? r.ours_cluster : scratch).run([&] { ours_n = ours_cluster.cluster(ours_voxels, &ours_labels); });
    // PCL clusters the same filtered points Kestrel does, so the two cluster stages compare
    // on identical input (the voxel outputs agree to float rounding anyway).
    (timed ? r.pcl_filter : scratch).run([&] { pcl_filter.filter(raw, &pcl_voxels); });
    (timed ? r.pcl_cluster : scratch).run([&] { pcl_n = pcl_cluster.cluster(ours_voxels, &pcl_labels); });
    if (!timed) continue;
    const pcl_bridge::VoxelAgreement va =
        pcl_bridge::compare_voxels(ours_voxels, pcl_voxels, config.filter.voxel_size_m);
    r.unmatched_voxels += va.unmatched;
    r.max_centroid_diff_m = std::max(r.max_centroid_diff_m, va.max_centroid_diff_m);
    r.ours_clusters += static_cast<std::size_t>(ours_n);
    r.pcl_clusters += static_cast<std::size_t>(pcl_n);
    r.identical += static_cast<std::size_t>(pcl_bridge::identical_clusters(pcl_labels, ours_labels));
    r.ari.push_back(pcl_bridge::adjusted_rand_index(ours_labels, pcl_labels));
    r.raw_points.push_back(static_cast<double>(raw.size()));
    r.voxel_points.push_back(static_cast<double>(ours_voxels.size()));
  }
  return r;
}

Json to_json(const Results& r, const PerceptionConfig& config) {
  const Timed ours_t = r.ours_total(), pcl_t = r.pcl_total();
  Json j;
  j["settings"] = {{"voxel_size_m", config.filter.voxel_size_m},
                   {"min_points_per_voxel", config.filter.min_points_per_voxel},
                   {"eps_m", config.cluster.eps_m},
                   {"min_points", config.cluster.min_points}};
  j["load"] = {{"raw_points_p50", summarize(r.raw_points).p50}, {"voxels_p50", summarize(r.voxel_points).p50}};
  j["kestrel"] = {{"voxel_filter", r.ours_filter.json()}, {"dbscan", r.ours_cluster.json()}, {"total", ours_t.json()}};
  j["pcl"] = {
      {"voxel_grid", r.pcl_filter.json()}, {"euclidean_clusters", r.pcl_cluster.json()}, {"total", pcl_t.json()}};
  j["pcl_over_kestrel"] = {{"filter", ratio(r.pcl_filter.cpu_ms, r.ours_filter.cpu_ms)},
                           {"cluster", ratio(r.pcl_cluster.cpu_ms, r.ours_cluster.cpu_ms)},
                           {"total", ratio(pcl_t.cpu_ms, ours_t.cpu_ms)}};
  j["agreement"] = {{"unmatched_voxels", r.unmatched_voxels},
                    {"max_centroid_diff_m", r.max_centroid_diff_m},
                    {"dbscan_clusters", r.ours_clusters},
                    {"euclidean_clusters", r.pcl_clusters},
                    {"identical_clusters", r.identical},
                    {"ari_mean", summarize(r.ari).mean},
                    {"ari_min", r.ari_min()}};
  return j;
}

void print_table(const Results& r) {
  std::printf(
      "| stage | Kestrel cpu p50 / p99 (ms) | PCL cpu p50 / p99 (ms) | PCL / Kestrel p50 / p99 |\n|---|---|---|---|\n");
  const Timed ours_t = r.ours_total(), pcl_t = r.pcl_total();
  const std::pair<const char*, std::pair<const Timed*, const Timed*>> rows[] = {
      {"voxel filter", {&r.ours_filter, &r.pcl_filter}},
      {"clustering", {&r.ours_cluster, &r.pcl_cluster}},
      {"total", {&ours_t, &pcl_t}}};
  for (const auto& [name, pair] : rows) {
    const Percentiles o = summarize(pair.first->cpu_ms), p = summarize(pair.second->cpu_ms);
    std::printf("| %s | %.3f / %.3f | %.3f / %.3f | x%.1f / x%.1f |\n", name, o.p50, o.p99, p.p50, p.p99, p.p50 / o.p50,
                p.p99 / o.p99);
  }
  std::printf(
      "agreement: %zu unmatched voxels, centroids within %.2g m; clusters %zu DBSCAN, %zu Euclidean, %zu identical; "
      "ARI mean %.5f, lowest %.5f\n",
      r.unmatched_voxels, r.max_centroid_diff_m, r.ours_clusters, r.pcl_clusters, r.identical, summarize(r.ari).mean,
      r.ari_min());
}

}  // namespace

int main(int argc, char** argv) {
  std::string scenario = "paper_table1", out = std::string(KESTREL_SOURCE_DIR) + "/tools/bench/perception/results";
  std::string config_path = std::string(KESTREL_SOURCE_DIR) + "/config/perception.yaml";
  std::uint32_t seed = 1;
  int frames = 0, cpu = 0;
  CLI::App app{
      "Kestrel's voxel filter + DBSCAN against PCL's VoxelGrid + Euclidean clustering on simulated D455 frames"};
  app.add_option("--scenario", scenario);
  app.add_option("--seed", seed);
  app.add_option("--frames", frames, "frames to time (0: the whole flight)");
  app.add_option("--cpu", cpu, "core to pin to (-1: do not pin)");
  app.add_option("--out", out, "directory for pcl_reference.json");
  app.add_option("--config", config_path);
  CLI11_PARSE(app, argc, argv);
  pin_to_cpu(cpu);
  kestrel::Config file = kestrel::Config::from_file(config_path);
  const PerceptionConfig config = load_perception_config(file);
  file.finish();
  SimFlightRun run(scenario, seed, FlightOptions{}, std::string(KESTREL_SOURCE_DIR) + "/config/sim.yaml");
  const Results r = run_frames(&run, config, frames, /*warmup=*/30);

  Json root;
  root["benchmark"] = "perception_pcl_reference";
  root["scenario"] = scenario;
  root["seed"] = seed;
  root["frames"] = r.ari.size();
  root["pinned_cpu"] = cpu;
  root["command"] = "build/bin/bench_perception_pcl --scenario " + scenario + " --seed " + std::to_string(seed) +
                    " --frames " + std::to_string(frames) + " --cpu " + std::to_string(cpu);
  root.update(to_json(r, config));
  std::filesystem::create_directories(out);
  std::ofstream(out + "/pcl_reference.json") << root.dump(2) << "\n";
  std::printf("%zu frames of %s (seed %u), pinned to cpu %d; %.0f raw points, %.0f voxels (medians)\n", r.ari.size(),
              scenario.c_str(), seed, cpu, summarize(r.raw_points).p50, summarize(r.voxel_points).p50);
  print_table(r);
  return 0;
}
