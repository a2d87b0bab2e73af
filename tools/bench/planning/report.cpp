#include "report.hpp"

#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>

#include "kestrel/common/json.hpp"
#include "kestrel/common/stats.hpp"

namespace kestrel::bench {
namespace {

using json::Json;

struct Summary {
  int runs = 0, successes = 0, reached = 0, collisions = 0, runs_with_collision = 0, emergency_stops = 0;
  int replans = 0, failures = 0;
  double t_arrive = 0, l_traj = 0, v_mean = 0, v_max = 0;  // means over reached runs; v_max: max
  double tracking = 0;  // max over runs
  double min_clear_agents = 1e9, min_clear_static = 1e9;
  Percentiles search, optimize, check, total, cpu;
};

Summary summarize_runs(const std::vector<LoopResult>& runs) {
  Summary s;
  std::vector<double> search, optimize, check, total, cpu;
  for (const LoopResult& r : runs) {
    ++s.runs;
    s.successes += r.success();
    s.collisions += r.collision_episodes;
    s.runs_with_collision += r.collision_episodes > 0;
    s.emergency_stops += r.emergency_stops;
    s.replans += r.replans;
    s.failures += r.failures;
    s.min_clear_agents = std::min(s.min_clear_agents, r.min_clearance_agents_m);
    s.min_clear_static = std::min(s.min_clear_static, r.min_clearance_static_m);
    s.v_max = std::max(s.v_max, r.v_max_flown_mps);
    s.tracking = std::max(s.tracking, r.max_tracking_error_m);
    if (r.reached) {
      ++s.reached;
      s.t_arrive += r.t_arrive_s;
      s.l_traj += r.l_traj_m;
      s.v_mean += r.v_mean_mps;
    }
    search.insert(search.end(), r.search_ms.begin(), r.search_ms.end());
    optimize.insert(optimize.end(), r.optimize_ms.begin(), r.optimize_ms.end());
    check.insert(check.end(), r.check_ms.begin(), r.check_ms.end());
    total.insert(total.end(), r.total_ms.begin(), r.total_ms.end());
    cpu.insert(cpu.end(), r.step_cpu_ms.begin(), r.step_cpu_ms.end());
  }
  if (s.reached) {
    s.t_arrive /= s.reached;
    s.l_traj /= s.reached;
    s.v_mean /= s.reached;
  }
  s.search = summarize(search);
  s.optimize = summarize(optimize);
  s.check = summarize(check);
  s.total = summarize(total);
  s.cpu = summarize(cpu);
  return s;
}

std::string num(double v, int digits = 3) {
  if (!std::isfinite(v)) return "null";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

// Paper Table II ("Ours") for the matching scenarios.
struct PaperRow {
  double t_arrive, l_traj, v_mean, t_opt;
};
const std::map<std::string, PaperRow>& paper() {
  static const std::map<std::string, PaperRow> rows = {
      {"paper_table2_n20_v1", {15.75, 31.1, 2.07, 5.76}},
      {"paper_table2_n20_v2", {16.2, 32.1, 2.02, 6.34}},
      {"paper_table2_n50_v1", {16.7, 36.1, 2.31, 6.27}},
  };
  return rows;
}

}  // namespace

// results.json: distances, times and speeds to 3 decimals, timing distributions (ms) to 4.
std::string to_json(const std::vector<ConfigurationResult>& results, const ReportContext& ctx) {
  using json::rounded;
  auto timing = [](const Percentiles& p) { return json::percentiles(p, 4, "samples"); };
  Json j;
  j["benchmark"] = "kestrel planning closed loop (paper Table II + mixed scenarios)";
  j["config"] = ctx.config_path;
  j["tracker"] = ctx.tracker;
  j["altitude_band_m"] = {rounded(ctx.min_altitude_m, 2), rounded(ctx.max_altitude_m, 2)};
  j["obstacle_inflation_m"] = rounded(ctx.inflation_m, 3);
  j["notes"] = ctx.notes;
  j["load_average"] = ctx.load_average;
  Json& configurations = j["configurations"] = Json::array();
  for (const ConfigurationResult& cr : results) {
    const Summary s = summarize_runs(cr.runs);
    Json c = {{"scenario", cr.scenario}, {"variant", cr.variant}};
    c["summary"] = {{"runs", s.runs},
                    {"successes", s.successes},
                    {"reached", s.reached},
                    {"collision_episodes", s.collisions},
                    {"runs_with_collision", s.runs_with_collision},
                    {"emergency_stops", s.emergency_stops},
                    {"replans", s.replans},
                    {"failed_replans", s.failures},
                    {"t_arrive_s", rounded(s.t_arrive, 3)},
                    {"l_traj_m", rounded(s.l_traj, 3)},
                    {"v_mean_mps", rounded(s.v_mean, 3)},
                    {"v_max_flown_mps", rounded(s.v_max, 3)},
                    {"max_tracking_error_m", rounded(s.tracking, 3)},
                    {"min_clearance_agents_m", rounded(s.min_clear_agents, 3)},
                    {"min_clearance_static_m", rounded(s.min_clear_static, 3)},
                    {"search_ms", timing(s.search)},
                    {"t_opt_ms", timing(s.optimize)},
                    {"check_ms", timing(s.check)},
                    {"replan_total_ms", timing(s.total)},
                    {"replan_step_cpu_ms", timing(s.cpu)}};
    Json& runs = c["runs"] = Json::array();
    for (const LoopResult& r : cr.runs) {
      runs.push_back({{"seed", r.seed},
                      {"success", r.success()},
                      {"reached", r.reached},
                      {"collision_episodes", r.collision_episodes},
                      {"t_arrive_s", rounded(r.t_arrive_s, 3)},
                      {"l_traj_m", rounded(r.l_traj_m, 3)},
                      {"v_mean_mps", rounded(r.v_mean_mps, 3)},
                      {"v_max_flown_mps", rounded(r.v_max_flown_mps, 3)},
                      {"max_tracking_error_m", rounded(r.max_tracking_error_m, 3)},
                      {"min_clearance_agents_m", rounded(r.min_clearance_agents_m, 3)},
                      {"min_clearance_static_m", rounded(r.min_clearance_static_m, 3)},
                      {"replans", r.replans},
                      {"failed_replans", r.failures},
                      {"emergency_stops", r.emergency_stops},
                      {"end", r.end_reason}});
    }
    configurations.push_back(std::move(c));
  }
  return json::to_text(j);
}

std::string to_markdown(const std::vector<ConfigurationResult>& results, const ReportContext& ctx) {
  std::ostringstream o;
  o << "# Planner closed-loop benchmark\n\n";
  o << "Tracker: " << ctx.tracker << ". Altitude band " << num(ctx.min_altitude_m, 1) << "–"
    << num(ctx.max_altitude_m, 1) << " m; obstacles inflated by " << num(ctx.inflation_m, 2)
    << " m; collisions judged against the true agents and static world with the vehicle sphere. "
    << ctx.notes << " Load average (1/5/15 min) before / after: " << ctx.load_average << ".\n\n";
  o << "| scenario | variant | success | collisions | min clearance agents / static (m) | t_arrive (s) | l_traj (m) | "
       "v_mean (m/s) | v_max flown | t_opt p50 / p99 (ms) | replan p50 / p99 (ms) | replan CPU p50 / p99 (ms) | "
       "search p50 / p99 | check p50 / p99 | emergency stops | failed replans |\n";
  o << "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const ConfigurationResult& cr : results) {
    const Summary s = summarize_runs(cr.runs);
    o << "| " << cr.scenario << " | " << cr.variant << " | " << s.successes << "/" << s.runs << " | " << s.collisions
      << " | " << num(s.min_clear_agents, 2) << " / " << (s.min_clear_static > 1e8 ? "–" : num(s.min_clear_static, 2))
      << " | " << num(s.t_arrive, 2) << " | " << num(s.l_traj, 1) << " | " << num(s.v_mean, 2) << " | "
      << num(s.v_max, 2) << " | " << num(s.optimize.p50, 3) << " / " << num(s.optimize.p99, 2) << " | "
      << num(s.total.p50, 3) << " / " << num(s.total.p99, 2) << " | " << num(s.cpu.p50, 3) << " / "
      << num(s.cpu.p99, 2) << " | " << num(s.search.p50, 3) << " / "
      << num(s.search.p99, 2) << " | " << num(s.check.p50, 3) << " / " << num(s.check.p99, 2) << " | "
      << s.emergency_stops << " | " << s.failures << "/" << s.replans << " |\n";
  }
  o << "\nPaper Table II (\"Ours\"; no success, collision or clearance figures given):\n\n";
  o << "| scenario | t_arrive (s) | l_traj (m) | v_mean (m/s) | t_opt (ms) |\n|---|---|---|---|---|\n";
  for (const auto& [name, row] : paper())
    o << "| " << name << " | " << num(row.t_arrive, 2) << " | " << num(row.l_traj, 1) << " | " << num(row.v_mean, 2)
      << " | " << num(row.t_opt, 2) << " |\n";
  return o.str();
}

}  // namespace kestrel::bench
