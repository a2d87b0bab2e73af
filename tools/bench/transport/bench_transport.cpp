// kestrel-bench-transport: cross-process latency of 848x480 16-bit depth images (814 KB) at
// 30 Hz, shared memory against UDP-only, in one run. For each profile it launches
// kestrel-test-image-sub and kestrel-test-image-pub as two processes (as `kestrel launch` does),
// collects every frame's latency (Fast DDS reception stamp minus the send stamp, one clock),
// and reports p50 / p99 / max, frames lost, and the UDP/SHM ratio. Writes JSON (--out).
//
//   build/bin/kestrel-bench-transport [--frames 600] [--out build/bench/transport.json]
#include <unistd.h>

#include <CLI/CLI.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "kestrel/cli/supervisor.hpp"
#include "kestrel/common/json.hpp"
#include "kestrel/common/stats.hpp"

namespace fs = std::filesystem;

struct Result {
  std::string profile;
  int expected = 0, received = 0, mismatched = 0;
  kestrel::Percentiles latency_ms;
  bool ok = false;
};

Result run_profile(const std::string& bin, const std::string& profile, int frames, int domain) {
  std::string json = (fs::temp_directory_path() / ("kestrel_bench_" + profile + "_" + std::to_string(getpid()) + ".json")).string();
  kestrel::cli::LaunchFile f;
  f.path = "bench";
  kestrel::cli::ProcessSpec sub, pub;
  sub.name = "sub-" + profile;
  sub.command = {bin + "/kestrel-test-image-sub", "--dds-profile", profile, "--frames", std::to_string(frames),
                 "--idle-timeout", "15", "--json", json, "--log-level", "warning"};
  sub.exit_with = true;
  pub.name = "pub-" + profile;
  pub.command = {bin + "/kestrel-test-image-pub", "--dds-profile", profile, "--frames", std::to_string(frames),
                 "--rate-hz", "30", "--wait-reader", "test-image-sub", "--log-level", "warning"};
  pub.required = false;
  pub.delay_s = 0.2;
  for (auto* p : {&sub, &pub}) p->env["ROS_DOMAIN_ID"] = std::to_string(domain);
  f.processes = {sub, pub};
  std::cerr << "[bench] " << profile << ": " << frames << " frames at 30 Hz...\n";
  kestrel::cli::supervise(f, {});
  Result r;
  r.profile = profile;
  r.expected = frames;
  try {
    const kestrel::json::Json j = kestrel::json::read_file(json);
    r.received = kestrel::json::at<int>(j, "/received");
    r.mismatched = kestrel::json::at<int>(j, "/mismatched");
    r.latency_ms = kestrel::summarize(kestrel::json::at<std::vector<double>>(j, "/samples_ms"));
    r.ok = true;
  } catch (const std::exception& e) {
    std::cerr << "[bench] " << profile << ": no result (" << e.what() << ")\n";
  }
  fs::remove(json);
  return r;
}

int main(int argc, char** argv) {
  CLI::App app{"Cross-process latency of depth images: shared memory vs UDP-only", "kestrel-bench-transport"};
  int frames = 600;
  std::string out = "build/bench/transport.json";
  app.add_option("--frames", frames, "frames per profile (30 Hz)")->capture_default_str();
  app.add_option("--out", out, "JSON result file")->capture_default_str();
  CLI11_PARSE(app, argc, argv);

  std::error_code ec;
  std::string bin = fs::read_symlink("/proc/self/exe", ec).parent_path().string();
  int domain = 150 + getpid() % 80;
  Result shm = run_profile(bin, "shm", frames, domain);
  Result udp = run_profile(bin, "udp", frames, domain);

  std::printf("\n| transport | frames received | mismatched | p50 ms | p99 ms | max ms |\n|---|---|---|---|---|---|\n");
  for (const auto* r : {&shm, &udp}) {
    std::printf("| %s | %d / %d | %d | %.3f | %.3f | %.3f |\n", r->profile.c_str(), r->received, r->expected,
                r->mismatched, r->latency_ms.p50, r->latency_ms.p99, r->latency_ms.max);
  }
  double ratio_p50 = shm.latency_ms.p50 > 0 ? udp.latency_ms.p50 / shm.latency_ms.p50 : 0;
  double ratio_p99 = shm.latency_ms.p99 > 0 ? udp.latency_ms.p99 / shm.latency_ms.p99 : 0;
  std::printf("\nUDP / SHM latency ratio: p50 %.2fx, p99 %.2fx\n", ratio_p50, ratio_p99);

  fs::create_directories(fs::path(out).parent_path(), ec);
  using kestrel::json::significant;
  kestrel::json::Json j;
  j["image"] = {{"width", 848}, {"height", 480}, {"encoding", "16UC1"}, {"bytes", 814080}, {"rate_hz", 30}};
  for (const auto* r : {&shm, &udp}) {
    j[r->profile] = {{"frames", r->expected},
                     {"received", r->received},
                     {"mismatched", r->mismatched},
                     {"p50_ms", significant(r->latency_ms.p50, 6)},
                     {"p99_ms", significant(r->latency_ms.p99, 6)},
                     {"max_ms", significant(r->latency_ms.max, 6)}};
  }
  j["udp_over_shm"] = {{"p50", significant(ratio_p50, 6)}, {"p99", significant(ratio_p99, 6)}};
  std::ofstream(out) << kestrel::json::to_text(j);
  std::cerr << "[bench] wrote " << out << "\n";
  return shm.ok && udp.ok ? 0 : 1;
}
