// kestrel-bench-stream-rate: the rates and periods of topics that running processes publish
// (what the integration tests once asserted: kestrel-sim's depth at 30 +/- 1 Hz, kestrel-map's
// map/local at 20 +/- 2 Hz; the tests now check what arrives, not how often). It starts a launch
// file, and beside it kestrel-test-image-pub sending 848x480 16UC1 frames at the first topic's
// nominal rate under the vehicle namespace bench_baseline: the baseline, in the same run, of a
// publisher that does nothing but publish. For each topic, over --duration seconds after
// --warmup: samples, rate, arrival period p50 / p99 / max and the writer's own period (its
// source stamps), as ratios to the nominal period and, for p99, to the baseline's.
//
//   build/bin/kestrel-bench-stream-rate [--launch tools/bench/transport/sim_map_streams.yaml]
//       [--topic camera/depth/image_rect_raw=30 --topic map/local=20] [--duration 20] [--out FILE]
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <CLI/CLI.hpp>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

#include "kestrel/common/stats.hpp"
#include "kestrel/runtime/endpoint.hpp"
#include "kestrel/runtime/node.hpp"
#include "kestrel/runtime/topics.hpp"

namespace fs = std::filesystem;
using namespace kestrel::runtime;

namespace {

struct Stream {
  std::string name, vehicle;
  double nominal_hz = 0;
  std::mutex mutex;
  std::vector<int64_t> received_ns, written_ns;  // inside the window
  bool recording = false;
  int64_t seen = 0;
};

struct Summary {
  std::size_t samples = 0;
  double rate_hz = 0;
  kestrel::Percentiles arrival_ms, writer_ms;
};

pid_t spawn(const std::vector<std::string>& argv, int domain) {
  const pid_t pid = fork();
  if (pid == 0) {
    setpgid(0, 0);
    setenv("ROS_DOMAIN_ID", std::to_string(domain).c_str(), 1);
    std::vector<char*> args;
    for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    execv(args[0], args.data());
    std::perror(args[0]);
    _exit(127);
  }
  return pid;
}

void stop(pid_t pid) {
  if (pid <= 0) return;
  kill(-pid, SIGINT);
  int status = 0;
  for (int i = 0; i < 200 && waitpid(pid, &status, WNOHANG) == 0; ++i) std::this_thread::sleep_for(std::chrono::milliseconds(50));
  if (waitpid(pid, &status, WNOHANG) == 0) {
    kill(-pid, SIGKILL);
    waitpid(pid, &status, 0);
  }
}

std::vector<double> periods_ms(const std::vector<int64_t>& t) {
  std::vector<double> p;
  for (std::size_t i = 1; i < t.size(); ++i) p.push_back(1e-6 * static_cast<double>(t[i] - t[i - 1]));
  return p;
}

Summary summarize(Stream& s) {
  std::lock_guard<std::mutex> l(s.mutex);
  Summary r;
  r.samples = s.received_ns.size();
  if (r.samples > 1)
    r.rate_hz = static_cast<double>(r.samples - 1) / (1e-9 * static_cast<double>(s.received_ns.back() - s.received_ns.front()));
  r.arrival_ms = kestrel::summarize(periods_ms(s.received_ns));
  r.writer_ms = kestrel::summarize(periods_ms(s.written_ns));
  return r;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Rates and periods of the topics running processes publish, against a bare publisher", "kestrel-bench-stream-rate"};
  std::string launch = "tools/bench/transport/sim_map_streams.yaml", out = "build/bench/stream_rate.json";
  std::vector<std::string> topics = {"camera/depth/image_rect_raw=30", "map/local=20"};
  double duration_s = 20.0, warmup_s = 3.0;
  int domain = 150 + getpid() % 80;
  app.add_option("--launch", launch, "launch file whose processes publish the topics")->capture_default_str();
  app.add_option("--topic", topics, "NAME=NOMINAL_HZ (repeatable)")->capture_default_str();
  app.add_option("--duration", duration_s, "seconds measured")->capture_default_str();
  app.add_option("--warmup", warmup_s, "seconds after every topic's first sample before measuring")->capture_default_str();
  app.add_option("--domain", domain, "ROS_DOMAIN_ID of the run")->capture_default_str();
  app.add_option("--out", out, "JSON result file")->capture_default_str();
  CLI11_PARSE(app, argc, argv);

  std::error_code ec;
  const std::string bin = fs::read_symlink("/proc/self/exe", ec).parent_path().string();
  std::vector<std::unique_ptr<Stream>> streams;
  for (const auto& t : topics) {
    const auto eq = t.find('=');
    auto s = std::make_unique<Stream>();
    s->name = t.substr(0, eq);
    s->vehicle = "uav1";
    s->nominal_hz = eq == std::string::npos ? 0.0 : std::atof(t.c_str() + eq + 1);
    if (!find_topic(s->name) || !(s->nominal_hz > 0)) {
      std::cerr << "kestrel-bench-stream-rate: --topic " << t << ": expected a registry topic=nominal Hz\n";
      return 2;
    }
    streams.push_back(std::move(s));
  }
  auto baseline = std::make_unique<Stream>();
  baseline->name = "camera/depth/image_rect_raw";
  baseline->vehicle = "bench_baseline";
  baseline->nominal_hz = streams.front()->nominal_hz;
  std::vector<Stream*> all;
  for (auto& x : streams) all.push_back(x.get());
  all.push_back(baseline.get());

  // One node per vehicle namespace; a reader per stream recording arrivals and writer stamps.
  std::map<std::string, std::unique_ptr<Node>> nodes;
  std::vector<std::shared_ptr<detail::Reader>> readers;
  for (Stream* s : all) {
    auto& node = nodes[s->vehicle];
    if (!node) {
      NodeOptions o;
      o.component = "bench-stream-rate";
      o.instance = "bench-stream-rate-" + s->vehicle;
      o.vehicle = s->vehicle;
      o.domain_id = domain;
      o.config_dir = KESTREL_SOURCE_DIR "/config";
      o.publish_health = false;
      o.exclusive = false;
      node = std::make_unique<Node>(o);
    }
    readers.push_back(detail::make_reader(*node, *find_topic(s->name), [s](std::shared_ptr<void>, const SampleMeta& m) {
      std::lock_guard<std::mutex> l(s->mutex);
      ++s->seen;
      if (!s->recording) return;
      s->received_ns.push_back(m.reception_stamp_ns);
      s->written_ns.push_back(m.source_stamp_ns);
    }));
  }

  const int frames = static_cast<int>((warmup_s + duration_s + 60.0) * baseline->nominal_hz);
  const pid_t stack = spawn({bin + "/kestrel", "launch", launch}, domain);
  const pid_t bare = spawn({bin + "/kestrel-test-image-pub", "--vehicle", "bench_baseline", "--frames", std::to_string(frames),
                            "--rate-hz", std::to_string(baseline->nominal_hz), "--match-timeout", "60", "--log-level", "warning"},
                           domain);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  bool flowing = false;
  while (!flowing && std::chrono::steady_clock::now() < deadline) {
    flowing = true;
    for (Stream* s : all) {
      std::lock_guard<std::mutex> l(s->mutex);
      flowing = flowing && s->seen > 0;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  int code = 0;
  if (!flowing) {
    for (Stream* s : all)
      if (s->seen == 0) std::cerr << "[bench] no sample on " << s->vehicle << "/" << s->name << " within 60 s\n";
    code = 1;
  } else {
    std::cerr << "[bench] all streams flowing; " << warmup_s << " s warm-up, then " << duration_s << " s measured\n";
    std::this_thread::sleep_for(std::chrono::duration<double>(warmup_s));
    for (Stream* s : all) {
      std::lock_guard<std::mutex> l(s->mutex);
      s->recording = true;
    }
    std::this_thread::sleep_for(std::chrono::duration<double>(duration_s));  // the measurement itself
    for (Stream* s : all) {
      std::lock_guard<std::mutex> l(s->mutex);
      s->recording = false;
    }
  }
  stop(bare);
  stop(stack);
  if (code != 0) return code;

  const Summary base = summarize(*baseline);
  std::printf("\n| stream | nominal Hz | samples | rate Hz | period p50 / p99 / max ms | writer p50 / p99 ms | p50 / nominal | p99 / nominal | p99 / baseline p99 |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|\n");
  fs::create_directories(fs::path(out).parent_path(), ec);
  std::ofstream o(out);
  o << "{\n  \"launch\": \"" << launch << "\", \"duration_s\": " << duration_s << ",\n  \"streams\": [\n";
  for (std::size_t i = 0; i < all.size(); ++i) {
    const Stream& s = *all[i];
    const Summary r = summarize(*all[i]);
    const double nominal_ms = 1e3 / s.nominal_hz;
    const double vs_base = base.arrival_ms.p99 > 0 ? r.arrival_ms.p99 / base.arrival_ms.p99 : 0.0;
    const std::string label = s.vehicle == "bench_baseline" ? "baseline: kestrel-test-image-pub " + s.name : s.name;
    std::printf("| %s | %.0f | %zu | %.2f | %.1f / %.1f / %.1f | %.1f / %.1f | %.3f | %.2f | %.2f |\n", label.c_str(), s.nominal_hz,
                r.samples, r.rate_hz, r.arrival_ms.p50, r.arrival_ms.p99, r.arrival_ms.max, r.writer_ms.p50, r.writer_ms.p99,
                r.arrival_ms.p50 / nominal_ms, r.arrival_ms.p99 / nominal_ms, vs_base);
    o << "    {\"topic\": \"" << s.name << "\", \"vehicle\": \"" << s.vehicle << "\", \"nominal_hz\": " << s.nominal_hz
      << ", \"samples\": " << r.samples << ", \"rate_hz\": " << r.rate_hz << ", \"period_p50_ms\": " << r.arrival_ms.p50
      << ", \"period_p99_ms\": " << r.arrival_ms.p99 << ", \"period_max_ms\": " << r.arrival_ms.max
      << ", \"writer_period_p50_ms\": " << r.writer_ms.p50 << ", \"writer_period_p99_ms\": " << r.writer_ms.p99
      << ", \"p50_over_nominal\": " << r.arrival_ms.p50 / nominal_ms << ", \"p99_over_nominal\": " << r.arrival_ms.p99 / nominal_ms
      << ", \"p99_over_baseline_p99\": " << vs_base << "}" << (i + 1 < all.size() ? "," : "") << "\n";
  }
  o << "  ]\n}\n";
  std::cerr << "[bench] wrote " << out << "\n";
  return 0;
}
