// kestrel_bench_capture: the per-frame cost of kestrel-capture's replay and recording on an
// 848x480 depth frame rendered by the simulator (scenario "crossing", noise on: realistic for
// PNG compression), in one run on this machine:
//   replay_tum:      read_depth_png of a TUM PNG (5000 per metre) + DepthUnitConverter -> mm
//   replay_kestrel:  read_depth_png of a Kestrel recording's PNG (mm: a copy)
//   convert_lut:     the 65536-entry table alone; baseline: convert_divide, round(raw * 0.2) per pixel
//   record_pngN:     write_depth_png at compression N (0, 1, 9), with the file size
// Prints one JSON object with median and p99 in ms (and the LUT's speed-up over the division).
//   kestrel_bench_capture [--reps 60] [--out FILE]
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

#include "kestrel/common/clock.hpp"
#include "kestrel/capture/depth_png.hpp"
#include "kestrel/capture/depth_units.hpp"
#include "kestrel/common/json.hpp"
#include "kestrel/common/stats.hpp"
#include "kestrel/sim/depth_camera.hpp"
#include "kestrel/sim/world.hpp"

using namespace kestrel;
using namespace kestrel::capture;

namespace {

Percentiles time_ms(int reps, const std::function<void()>& fn) {
  std::vector<double> ms;
  fn();  // warm-up: page cache, allocations
  for (int i = 0; i < reps; ++i) {
    const auto t0 = SteadyClock::now();
    fn();
    ms.push_back(ms_since(t0));
  }
  return summarize(ms);
}

// {"median_ms", "p99_ms", "max_ms"}, to 4 decimals.
json::Json timing(const Percentiles& p) {
  return {{"median_ms", json::rounded(p.p50, 4)}, {"p99_ms", json::rounded(p.p99, 4)}, {"max_ms", json::rounded(p.max, 4)}};
}

}  // namespace

int main(int argc, char** argv) {
  int reps = 60;
  std::string out_path;
  for (int i = 1; i + 1 < argc; i += 2) {
    if (std::strcmp(argv[i], "--reps") == 0) reps = std::max(5, std::atoi(argv[i + 1]));
    if (std::strcmp(argv[i], "--out") == 0) out_path = argv[i + 1];
  }
  const sim::World world = sim::load_world("crossing");
  sim::DepthCameraConfig cc;
  const sim::DepthCamera camera(world, cc);
  Eigen::Isometry3d T_world_body = Eigen::Isometry3d::Identity();
  T_world_body.translation() = world.start();  // the scenario start: obstacles and floor in view
  const std::vector<uint16_t> mm = camera.render(T_world_body * cc.T_body_camera, 1.0);
  std::size_t valid = 0;
  for (uint16_t v : mm) valid += v != 0;
  std::vector<uint16_t> tum(mm.size());
  for (std::size_t i = 0; i < mm.size(); ++i) tum[i] = static_cast<uint16_t>(mm[i] * 5);
  const int w = cc.intrinsics.width, h = cc.intrinsics.height;

  char tmpl[] = "/tmp/kestrel_bench_capture_XXXXXX";
  const std::string dir = mkdtemp(tmpl);
  write_depth_png(dir + "/tum.png", w, h, tum.data(), 1);
  write_depth_png(dir + "/mm.png", w, h, mm.data(), 1);

  const DepthUnitConverter tum_units(5000.0);
  std::vector<uint16_t> converted(mm.size());
  const Percentiles replay_tum = time_ms(reps, [&] {
    DepthPng png = read_depth_png(dir + "/tum.png");
    tum_units.convert(png.pixels.data(), png.pixels.size(), converted.data());
  });
  if (converted != mm) std::fprintf(stderr, "conversion does not give back the rendered millimetres\n");
  const Percentiles replay_kestrel = time_ms(reps, [&] {
    DepthPng png = read_depth_png(dir + "/mm.png");
    std::memcpy(converted.data(), png.pixels.data(), png.pixels.size() * 2);
  });
  const Percentiles lut = time_ms(reps * 5, [&] { tum_units.convert(tum.data(), tum.size(), converted.data()); });
  const Percentiles divide = time_ms(reps * 5, [&] {
    for (std::size_t i = 0; i < tum.size(); ++i) converted[i] = static_cast<uint16_t>(std::lround(tum[i] * 0.2));
  });
  std::vector<std::pair<std::string, json::Json>> records;
  for (int level : {0, 1, 9}) {
    const std::string path = dir + "/rec" + std::to_string(level) + ".png";
    const Percentiles p = time_ms(reps, [&] { write_depth_png(path, w, h, mm.data(), level); });
    json::Json record = timing(p);
    record["file_kb"] = std::filesystem::file_size(path) / 1024;
    records.emplace_back("record_png" + std::to_string(level), std::move(record));
  }
  std::filesystem::remove_all(dir);

  json::Json j;
  j["frame"] = "848x480 16UC1, sim-rendered (crossing), " + std::to_string(100 * valid / mm.size()) + " % valid pixels, " +
               std::to_string(reps) + " reps";
  j["replay_tum"] = timing(replay_tum);
  j["replay_kestrel"] = timing(replay_kestrel);
  j["convert_lut"] = timing(lut);
  j["convert_divide_baseline"] = timing(divide);
  j["lut_speedup_over_divide"] = json::rounded(divide.p50 / std::max(1e-9, lut.p50), 2);
  for (auto& [name, record] : records) j[name] = std::move(record);
  const std::string s = json::to_text(j);
  std::fputs(s.c_str(), stdout);
  if (!out_path.empty()) std::ofstream(out_path) << s;
  return 0;
}
