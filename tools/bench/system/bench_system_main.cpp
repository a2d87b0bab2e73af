// kestrel-bench-system: the system benchmark (closed-loop issue, item 3). Flies every scenario x
// seed x variant in real time through the whole stack, one `kestrel launch
// config/launch/sim_flight.yaml` per flight (sim, fc_bridge, perception, map, planner, mission
// as separate processes over DDS), reads each flight's report.json and writes one table:
// success rate, collisions, minimum clearance, mean speed, time to goal, latency depth stamp ->
// obstacles -> trajectory (p50/p99), replan time, CPU and memory per process.
//
// Variants, in the same run:
//   perception       the stack as it flies (perception in the loop)
//   truth_obstacles  the planner fed the simulator's true agents instead of perception (upper bound)
//   no_dynamic       no dynamic handling: the planner ignores moving obstacles and the map keeps
//                    everything it sees (no Re-Free) - the ablation
//
//   build/bin/kestrel-bench-system [--scenarios all|a,b] [--seeds 20] [--variants ...] [--out report/system]
//   ... --fold-only: fly nothing, fold the reports a stopped run left under --out into the table.
//   ... --end-at-first-collision: a collision ends the flight (and lands) instead of flying on; for
//       the dense worlds, whose failed flights otherwise fly out the mission's 120 s goal timeout.
// Every flight keeps its recording, flight.mcap beside its report.md, without depth (with it a demo
// flight takes ~7 MB/s even in zstd: 177 MB for 25 s; --record-depth keeps it too).
// Every flight is launched from a copy of config/ taken at start (<out>/config, through
// KESTREL_CONFIG_DIR and KESTREL_SCENARIO_DIR): editing the working tree's YAML during an
// hour-long run changes none of its flights, and the folder records what was flown.
// Not part of CI: 10 scenarios x 20 seeds x 3 variants is ~7 hours of real-time flight.
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <iomanip>

#include <CLI/CLI.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "system_table.hpp"

namespace fs = std::filesystem;

namespace {

// Launch arguments that make each variant (config/launch/sim_flight.yaml).
const std::map<std::string, std::vector<std::string>> kVariants = {
    {"perception", {"obstacles=perception", "obstacles_required=true", "refree=true"}},
    {"truth_obstacles", {"obstacles=sim", "obstacles_required=true", "refree=true"}},
    {"no_dynamic", {"obstacles=none", "obstacles_required=false", "refree=false"}},
};

std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  for (std::string item; std::getline(ss, item, ',');)
    if (!item.empty()) out.push_back(item);
  return out;
}

std::string load_average() {
  std::ifstream f("/proc/loadavg");
  std::string a, b, c;
  f >> a >> b >> c;
  return a + " " + b + " " + c;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Every scenario x seed x variant, flown in real time through the whole stack", "kestrel-bench-system"};
  std::string scenarios_arg = "all", variants_arg = "perception,truth_obstacles,no_dynamic", out = "report/system";
  int seeds = 20, first_seed = 1, domain = 160;
  double flight_timeout_s = 300.0;
  app.add_option("--scenarios", scenarios_arg, "all, or names in config/scenarios, comma separated")->capture_default_str();
  app.add_option("--seeds", seeds, "seeds per scenario and variant")->capture_default_str()->check(CLI::PositiveNumber);
  app.add_option("--first-seed", first_seed, "seeds are first-seed, first-seed + 1, ...")->capture_default_str();
  app.add_option("--variants", variants_arg, "perception, truth_obstacles, no_dynamic")->capture_default_str();
  app.add_option("--out", out, "output folder (system.json, system.md, one folder per flight)")->capture_default_str();
  app.add_option("--flight-timeout", flight_timeout_s, "a flight still running after this is stopped, s")->capture_default_str();
  app.add_option("--domain", domain, "ROS_DOMAIN_ID of the flights")->capture_default_str();
  bool fold_only = false, end_at_first_collision = false, record_depth = false;
  app.add_flag("--record-depth", record_depth,
               "flight.mcap keeps the depth images too (by default every topic but camera/depth/image_rect_raw)");
  app.add_flag("--end-at-first-collision", end_at_first_collision,
               "each flight ends at its first collision (success is judged the same; collisions then count one "
               "contact per failed flight): the dense worlds' failed flights do not fly on for 120 s");
  app.add_flag("--fold-only", fold_only,
               "fly nothing: fold the report.json files already under --out (a run stopped early) into the table");
  CLI11_PARSE(app, argc, argv);

  const std::string source = KESTREL_SOURCE_DIR;
  std::error_code ec;
  const std::string bin = fs::read_symlink("/proc/self/exe", ec).parent_path().string();
  // The configuration snapshot every flight of this run reads.
  out = fs::absolute(out).lexically_normal().string();
  const std::string config = out + "/config";
  fs::create_directories(out, ec);
  if (!fold_only) {
    fs::remove_all(config, ec);
    fs::copy(source + "/config", config, fs::copy_options::recursive, ec);
  }
  if (ec || !fs::is_directory(config + "/scenarios")) {
    if (fold_only) {
      std::cerr << "kestrel-bench-system: --fold-only: " << out << " holds no run (no config/scenarios in it)\n";
    } else {
      std::cerr << "kestrel-bench-system: cannot copy " << source << "/config to " << config << ": " << ec.message() << "\n";
    }
    return 2;
  }
  std::vector<std::string> scenarios;
  if (scenarios_arg == "all") {
    for (const auto& e : fs::directory_iterator(config + "/scenarios"))
      if (e.path().extension() == ".yaml") scenarios.push_back(e.path().stem().string());
    std::sort(scenarios.begin(), scenarios.end());
  } else {
    scenarios = split(scenarios_arg);
  }
  for (const auto& s : scenarios) {
    if (!fs::exists(config + "/scenarios/" + s + ".yaml")) {
      std::cerr << "kestrel-bench-system: no scenario '" << s << "' in config/scenarios\n";
      return 2;
    }
  }
  const std::vector<std::string> variants = split(variants_arg);
  for (const auto& v : variants) {
    if (!kVariants.count(v)) {
      std::cerr << "kestrel-bench-system: unknown variant '" << v << "' (perception, truth_obstacles, no_dynamic)\n";
      return 2;
    }
  }

  const std::string load_before = load_average();
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<kestrel::bench::FlightResult> flights;
  const int total = static_cast<int>(scenarios.size() * variants.size()) * seeds;
  int n = 0;
  for (const auto& scenario : scenarios) {
    for (int seed = first_seed; seed < first_seed + seeds; ++seed) {
      for (const auto& variant : variants) {
        const std::string dir = out + "/" + variant;
        const std::string report = dir + "/" + scenario + "_seed" + std::to_string(seed) + "/report.json";
        if (fold_only) {
          flights.push_back(kestrel::bench::read_flight(report, scenario, variant, static_cast<uint32_t>(seed)));
          continue;
        }
        fs::create_directories(dir);
        const std::string log = dir + "/" + scenario + "_seed" + std::to_string(seed) + ".log";
        std::string cmd = "KESTREL_CONFIG_DIR=" + config + " KESTREL_SCENARIO_DIR=" + config + "/scenarios ROS_DOMAIN_ID=" +
                          std::to_string(domain) + " timeout -s INT -k 20 " +
                          std::to_string(static_cast<int>(flight_timeout_s)) + " " + bin + "/kestrel launch " + config +
                          "/launch/sim_flight.yaml --arg scenario=" + scenario +
                          " --arg seed=" + std::to_string(seed) + " --arg report_dir=" + dir;
        for (const auto& a : kVariants.at(variant)) cmd += " --arg " + a;
        if (end_at_first_collision) cmd += " --arg end_at_first_collision=true";
        if (!record_depth) cmd += " --arg record_exclude=camera/depth/image_rect_raw";
        cmd += " > " + log + " 2>&1";
        ++n;
        std::fprintf(stderr, "[bench] %d/%d %s seed %d %s ... ", n, total, scenario.c_str(), seed, variant.c_str());
        const int rc = std::system(cmd.c_str());
        if (WIFSIGNALED(rc) && (WTERMSIG(rc) == SIGINT || WTERMSIG(rc) == SIGQUIT)) return 130;
        auto f = kestrel::bench::read_flight(report, scenario, variant, static_cast<uint32_t>(seed));
        std::fprintf(stderr, "%s: %s\n", f.success ? "success" : "FAILURE", f.outcome.c_str());
        flights.push_back(f);
      }
    }
  }
  const double hours = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() / 3600.0;
  const auto rows = kestrel::bench::fold(flights);
  std::ostringstream pre;
  char when[64];
  const std::time_t now = std::time(nullptr);
  std::strftime(when, sizeof(when), "%Y-%m-%d %H:%M UTC", std::gmtime(&now));
  if (fold_only) {
    pre << "Folded " << when << " from the report.json files a stopped run left in this folder (this invocation flew "
        << "nothing), " << seeds << " seeds (" << first_seed << ".." << first_seed + seeds - 1 << ") per scenario and "
        << "variant, " << flights.size() << " flights, flown in real time through `kestrel launch "
        << "config/launch/sim_flight.yaml` with the copy of config/ in `config/` beside this file.";
  } else {
    pre << "Run " << when << ", " << seeds << " seeds (" << first_seed << ".." << first_seed + seeds - 1 << ") per scenario "
        << "and variant, flown in real time through `kestrel launch config/launch/sim_flight.yaml`; " << flights.size()
        << " flights (configuration: the copy of config/ in `" << fs::path(config).filename().string()
        << "/` beside this file) in " << std::fixed << std::setprecision(2) << hours << " h on "
        << sysconf(_SC_NPROCESSORS_ONLN) << " cores; load average before / after " << load_before << " / " << load_average()
        << ".";
  }
  pre << " Success = goal reached with zero collisions, judged by sim/truth. Latencies: median of the flights' p50, "
         "worst flight's p99.";
  // Read from the reports, so a folded run says it too.
  if (std::any_of(flights.begin(), flights.end(), [](const auto& f) { return f.outcome.rfind("collided", 0) == 0; }))
    pre << " Flights flown with `--end-at-first-collision`: each ended at its first collision, so the collisions "
           "column counts the contacts of that first one and the minimum clearance is the first contact's.";
  const kestrel::bench::RunInfo run{seeds, first_seed, hours, load_before, load_average()};
  std::ofstream(out + "/system.json") << kestrel::bench::to_json(rows, flights, run);
  std::ofstream(out + "/system.md") << kestrel::bench::to_markdown(rows, flights, pre.str());
  std::cout << kestrel::bench::to_markdown(rows, flights, pre.str());
  std::cerr << "[bench] wrote " << out << "/system.json and " << out << "/system.md\n";
  return 0;
}
