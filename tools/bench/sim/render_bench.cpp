// bench_sim_render: how long the simulated D455 takes for one 848x480 frame, one core.
//
// Scenes: "clutter" (200 static primitives and 50 moving agents packed into 16 x 16 x 3 m, so
// that many are within the 6 m range in every view: the stress case) and the dense_env1
// scenario (200 static, 100 agents over 50 x 50 m: the realistic case). The camera flies a
// fixed path through each at 30 Hz. Reported: the fast renderer (with and without the noise
// pass), and as baselines in the same run per-pixel BVH ray casting and brute force over every
// primitive for a few frames. Output: a summary on stdout and JSON (--out).
#include <CLI/CLI.hpp>

#include <time.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>

#include "kestrel/common/clock.hpp"
#include "kestrel/common/config.hpp"
#include "kestrel/common/json.hpp"
#include "kestrel/common/stats.hpp"
#include "kestrel/sim/depth_camera.hpp"
#include "kestrel/sim/world.hpp"

using namespace kestrel::sim;

namespace {

const char* kClutter = R"(
name: bench_clutter
description: "200 static primitives and 50 agents in 16 x 16 x 3 m"
seed: 7
duration_s: 60
bounds: {min: [0, 0, 0], max: [16, 16, 3]}
floor: true
start: [0.5, 8, 1.2]
goal: [15.5, 8, 1.2]
vehicle: {radius_m: 0.2, v_max_mps: 2.5, a_max_mps2: 4.0}
static_obstacles:
  random:
    - {shape: box, count: 100, size_min: [0.2, 0.2, 0.5], size_max: [0.8, 0.8, 3.0], random_yaw: true, min_gap_m: 0.3, keep_clear_m: 0.5}
    - {shape: cylinder, count: 100, radius_m: [0.08, 0.3], height_m: [1.0, 3.0], min_gap_m: 0.3, keep_clear_m: 0.5}
agents:
  random:
    - {count: 30, shape: ellipsoid, size: [0.6, 0.6, 1.8], motion: constant_velocity, speed_mps: [0.5, 2.0], keep_clear_m: 1.0}
    - {count: 20, shape: cylinder, size: [0.5, 0.5, 1.7], motion: constant_velocity, speed_mps: [0.5, 2.0], keep_clear_m: 1.0}
)";

using kestrel::SteadyClock;
using kestrel::ms_since;
// CPU time of this thread: unlike wall time it leaves out the time other processes on this
// shared machine hold the core, though not their effect on caches.
using kestrel::thread_cpu_ms;

// Camera pose at frame k: along the world's length at 1.2 m, weaving, 30 frames per second.
Eigen::Isometry3d pose_at(const World& w, int k, const DepthCamera& cam) {
  const Aabb& b = w.bounds();
  const double s = (k % 300) / 300.0;
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  const double cy = 0.5 * (b.min.y() + b.max.y()), span = b.max.y() - b.min.y();
  T.translation() = Eigen::Vector3d(b.min.x() + 0.5 + s * (b.max.x() - b.min.x() - 1.0),
                                    cy + 0.25 * span * std::sin(2 * M_PI * s), 1.2);
  T.linear() = Eigen::AngleAxisd(0.6 * std::sin(6 * M_PI * s), Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return T * cam.config().T_body_camera;
}

struct Result {
  std::string name;
  kestrel::Percentiles ms;      // wall
  kestrel::Percentiles cpu_ms;  // thread CPU
  double mean_static = 0, mean_agents = 0;
};

Result time_frames(const std::string& name, const World& w, const DepthCamera& cam, RenderMethod method, int frames,
                   int warmup) {
  DepthFrame f;
  std::vector<double> ms, cpu;
  Result r;
  r.name = name;
  for (int k = -warmup; k < frames; ++k) {
    const int i = k >= 0 ? k : -k;  // warm-up frames reuse the first poses
    const auto t0 = SteadyClock::now();
    const double c0 = thread_cpu_ms();
    cam.render(pose_at(w, i, cam), i / 30.0, &f, false, method);
    const double dc = thread_cpu_ms() - c0;
    const double dt = ms_since(t0);
    if (k < 0) continue;
    ms.push_back(dt);
    cpu.push_back(dc);
    r.mean_static += f.static_candidates;
    r.mean_agents += f.agent_candidates;
  }
  r.ms = kestrel::summarize(ms);
  r.cpu_ms = kestrel::summarize(cpu);
  r.mean_static /= frames;
  r.mean_agents /= frames;
  return r;
}

// One renderer on one scene: times to 3 decimals, objects in view to 1.
kestrel::json::Json json_of(const Result& r) {
  using kestrel::json::rounded;
  return {{"name", r.name},
          {"frames", r.ms.count},
          {"median_ms", rounded(r.ms.p50, 3)},
          {"p99_ms", rounded(r.ms.p99, 3)},
          {"max_ms", rounded(r.ms.max, 3)},
          {"mean_ms", rounded(r.ms.mean, 3)},
          {"cpu_median_ms", rounded(r.cpu_ms.p50, 3)},
          {"cpu_p99_ms", rounded(r.cpu_ms.p99, 3)},
          {"static_in_view", rounded(r.mean_static, 1)},
          {"agents_in_view", rounded(r.mean_agents, 1)}};
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Depth renderer benchmark (848x480, one core)"};
  int frames = 300, baseline_frames = 3;
  std::string out = "bench_sim_render.json";
  app.add_option("--frames", frames, "frames timed for the fast renderer")->check(CLI::PositiveNumber);
  app.add_option("--baseline-frames", baseline_frames, "frames timed for each slow baseline (0: skip them)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--out", out, "JSON file to write");
  CLI11_PARSE(app, argc, argv);

  const World clutter(parse_scenario(kestrel::Config::from_string(kClutter, "bench_clutter")));
  const World dense = load_world("dense_env1");
  DepthCameraConfig noisy;  // the D455 defaults, noise on
  noisy.noise.dropout_rate = 0.01;
  DepthCameraConfig quiet = noisy;
  quiet.noise.enabled = false;

  std::vector<Result> results;
  kestrel::json::Json scenes_json = kestrel::json::Json::array();
  for (const World* w : {&clutter, &dense}) {
    const std::string scene = w == &clutter ? "clutter" : "dense_env1";
    const DepthCamera cam(*w, noisy), cam_quiet(*w, quiet);
    const Result fast = time_frames(scene + "/rasterize", *w, cam, RenderMethod::kRasterize, frames, 10);
    const Result fast_quiet = time_frames(scene + "/rasterize_no_noise", *w, cam_quiet, RenderMethod::kRasterize, frames, 10);
    std::vector<Result> scene_results{fast, fast_quiet};
    if (baseline_frames > 0) {
      scene_results.push_back(time_frames(scene + "/raycast_bvh_per_pixel", *w, cam, RenderMethod::kRayCast, baseline_frames, 1));
      scene_results.push_back(time_frames(scene + "/brute_force", *w, cam, RenderMethod::kBruteForce, baseline_frames, 0));
    }
    for (const Result* r = scene_results.data(); r != scene_results.data() + scene_results.size(); ++r) {
      results.push_back(*r);
      std::printf("%-34s wall median %7.2f p99 %7.2f ms | cpu median %7.2f p99 %7.2f ms (%zu frames, %.0f static + %.0f "
                  "agents in view)\n",
                  r->name.c_str(), r->ms.p50, r->ms.p99, r->cpu_ms.p50, r->cpu_ms.p99, r->ms.count, r->mean_static,
                  r->mean_agents);
    }
    // Ratios of thread-CPU medians, the steadier measure on a shared machine.
    const double ray_ratio = baseline_frames > 0 ? scene_results[2].cpu_ms.p50 / fast.cpu_ms.p50 : 0.0;
    const double brute_ratio = baseline_frames > 0 ? scene_results[3].cpu_ms.p50 / fast.cpu_ms.p50 : 0.0;
    if (baseline_frames > 0)
      std::printf("%-34s raycast/rasterize %.1fx, brute/rasterize %.1fx (cpu medians)\n", scene.c_str(), ray_ratio,
                  brute_ratio);
    scenes_json.push_back({{"scene", scene},
                           {"static_primitives", w->static_obstacles().size()},
                           {"agents", w->agent_count()},
                           {"cpu_ratio_raycast_over_rasterize", kestrel::json::rounded(ray_ratio, 2)},
                           {"cpu_ratio_brute_force_over_rasterize", kestrel::json::rounded(brute_ratio, 2)}});
  }
  kestrel::json::Json j;
  j["benchmark"] = "sim_depth_render";
  j["resolution"] = {848, 480};
  j["threads"] = 1;
  j["target_median_ms"] = 10.0;
  j["scenes"] = std::move(scenes_json);
  j["results"] = kestrel::json::Json::array();
  for (const Result& r : results) j["results"].push_back(json_of(r));
  std::ofstream(out) << kestrel::json::to_text(j);
  std::printf("wrote %s\n", out.c_str());
  return 0;
}
