// Per-frame latency of the perception pipeline at 848 x 480 on paper_table1 frames (depth
// noise on, vehicle flying), single thread pinned to one core: median and p99 per stage and
// total, in wall-clock and in this thread's CPU time (the machine may be shared; CPU time is
// what the work costs). The same frames also go through the pipeline with the paper's
// kd-tree reference index, measured in the same run, for the ratio.
//
//   bench_perception_latency [--scenario paper_table1] [--seed 1] [--frames 0] [--cpu 0] [--out report/perception]

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>

#include <CLI/CLI.hpp>

#include "kestrel/common/json.hpp"
#include "kestrel/common/stats.hpp"
#include "kestrel/perception/perception.hpp"
#include "pin_cpu.hpp"
#include "sim_flight_run.hpp"

using namespace kestrel;
using namespace kestrel::perception;
using namespace kestrel::perception::bench;

namespace {

struct Series {
  std::vector<double> project, filter, cluster, track, classify, output, total;
  void add(const StageTimes& s) {
    project.push_back(s.project_ms);
    filter.push_back(s.filter_ms);
    cluster.push_back(s.cluster_ms);
    track.push_back(s.track_ms);
    classify.push_back(s.classify_ms);
    output.push_back(s.output_ms);
    total.push_back(s.total_ms);
  }
  std::vector<std::pair<std::string, const std::vector<double>*>> stages() const {
    return {{"project", &project}, {"filter", &filter},     {"cluster", &cluster}, {"track", &track},
            {"classify", &classify}, {"output", &output}, {"total", &total}};
  }
  // Per stage {p50_ms, p99_ms, mean_ms, max_ms}, to 6 significant digits.
  json::Json stages_json() const {
    json::Json j;
    for (const auto& [name, v] : stages()) {
      const Percentiles p = summarize(*v);
      j[name] = {{"p50_ms", json::significant(p.p50, 6)},
                 {"p99_ms", json::significant(p.p99, 6)},
                 {"mean_ms", json::significant(p.mean, 6)},
                 {"max_ms", json::significant(p.max, 6)}};
    }
    return j;
  }
};

}  // namespace

int main(int argc, char** argv) {
  std::string scenario = "paper_table1", out = "report/perception";
  std::string config_path = std::string(KESTREL_SOURCE_DIR) + "/config/perception.yaml";
  std::string camera_config = std::string(KESTREL_SOURCE_DIR) + "/config/sim_camera.yaml";
  std::uint32_t seed = 1;
  int frames = 0, cpu = 0, warmup = 30;
  CLI::App app{"Perception per-frame latency on simulated D455 frames"};
  app.add_option("--scenario", scenario);
  app.add_option("--seed", seed);
  app.add_option("--frames", frames, "frames to time (0: the whole flight)");
  app.add_option("--cpu", cpu, "core to pin to (-1: do not pin)");
  app.add_option("--out", out);
  app.add_option("--config", config_path);
  CLI11_PARSE(app, argc, argv);

  pin_to_cpu(cpu);
  kestrel::Config file = kestrel::Config::from_file(config_path);
  PerceptionConfig config = load_perception_config(file);
  file.finish();
  if (!std::ifstream(camera_config)) camera_config.clear();
  SimFlightRun run(scenario, seed, FlightOptions{}, camera_config);
  config.T_body_camera = run.camera_config().T_body_camera;
  PerceptionConfig kd_config = config;
  kd_config.classify.voting.index = VotingConfig::Index::kKdTree;
  Perception image(config), kdtree(kd_config);

  Series image_wall, image_cpu, kd_wall, kd_cpu;
  std::vector<double> raw_points, voxels, clusters;
  const int n = frames > 0 ? std::min(frames + warmup, run.frame_count()) : run.frame_count();
  for (int k = 0; k < n; ++k) {
    for (const StampedPose& p : run.odometry_until(run.stamp(k) + 0.02)) {
      image.add_odometry(p);
      kdtree.add_odometry(p);
    }
    const DepthImageView view = run.render(k);
    const bool ok = image.process(view, run.camera_config().intrinsics) == FrameStatus::kOk;
    const bool ok_kd = kdtree.process(view, run.camera_config().intrinsics) == FrameStatus::kOk;
    if (k < warmup || !ok || !ok_kd) continue;
    image_wall.add(image.health().last);
    image_cpu.add(image.health().last_cpu);
    kd_wall.add(kdtree.health().last);
    kd_cpu.add(kdtree.health().last_cpu);
    raw_points.push_back(image.raw_points().size());
    voxels.push_back(image.filtered_points().size());
    clusters.push_back(image.clusters().size());
  }

  const double classify_ratio = summarize(kd_cpu.classify).p50 / std::max(1e-9, summarize(image_cpu.classify).p50);
  const double total_ratio = summarize(kd_cpu.total).p50 / std::max(1e-9, summarize(image_cpu.total).p50);
  using json::significant;
  json::Json root;
  root["benchmark"] = "perception_latency";
  root["scenario"] = scenario;
  root["seed"] = seed;
  root["frames"] = image_wall.total.size();
  root["image"] = "848x480 16UC1";
  root["pinned_cpu"] = cpu;
  root["load"] = {{"raw_points_p50", summarize(raw_points).p50},
                  {"filtered_points_p50", summarize(voxels).p50},
                  {"clusters_p50", summarize(clusters).p50}};
  root["ours_wall"] = image_wall.stages_json();
  root["ours_cpu"] = image_cpu.stages_json();
  root["kdtree_reference_wall"] = kd_wall.stages_json();
  root["kdtree_reference_cpu"] = kd_cpu.stages_json();
  root["kdtree_over_image_classify_cpu_p50"] = significant(classify_ratio, 6);
  root["kdtree_over_image_total_cpu_p50"] = significant(total_ratio, 6);
  root["target"] = {{"total_p50_ms", 8.0}, {"total_p99_ms", 15.0}};
  std::filesystem::create_directories(out);
  std::ofstream(out + "/latency.json") << json::to_text(root);

  std::printf("%zu frames of %s (seed %u), 848x480, pinned to cpu %d; %.0f raw points, %.0f filtered, %.0f clusters (medians)\n",
              image_wall.total.size(), scenario.c_str(), seed, cpu, summarize(raw_points).p50, summarize(voxels).p50,
              summarize(clusters).p50);
  std::printf("| stage | wall p50 | wall p99 | cpu p50 | cpu p99 | kd-tree cpu p50 |\n|---|---|---|---|---|---|\n");
  const auto wall = image_wall.stages(), cpu_s = image_cpu.stages(), kd = kd_cpu.stages();
  for (std::size_t i = 0; i < wall.size(); ++i) {
    const Percentiles w = summarize(*wall[i].second), c = summarize(*cpu_s[i].second), d = summarize(*kd[i].second);
    std::printf("| %s | %.2f | %.2f | %.2f | %.2f | %.2f |\n", wall[i].first.c_str(), w.p50, w.p99, c.p50, c.p99, d.p50);
  }
  std::printf("kd-tree reference / image index (cpu p50): classify x%.1f, total x%.2f\n", classify_ratio, total_ratio);
  return 0;
}
