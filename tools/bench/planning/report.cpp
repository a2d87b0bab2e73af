#include "report.hpp"

#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>

#include "kestrel/common/stats.hpp"

namespace kestrel::bench {
namespace {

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

std::string escape(const std::string& s) {
  std::string o;
  for (char c : s) {
    if (c == '"' || c == '\\') o += '\\';
    if (c == '\n') {
      o += "\\n";
      continue;
    }
    o += c;
  }
  return o;
}

std::string pct_json(const Percentiles& p) {
  return "{\"p50\": " + num(p.p50, 4) + ", \"p99\": " + num(p.p99, 4) + ", \"max\": " + num(p.max, 4) +
         ", \"mean\": " + num(p.mean, 4) + ", \"samples\": " + std::to_string(p.count) + "}";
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

std::string to_json(const std::vector<ConfigurationResult>& results, const ReportContext& ctx) {
  std::ostringstream o;
  o << "{\n  \"benchmark\": \"kestrel planning closed loop (paper Table II + mixed scenarios)\",\n";
  o << "  \"config\": \"" << escape(ctx.config_path) << "\",\n";
  o << "  \"tracker\": \"" << escape(ctx.tracker) << "\",\n";
  o << "  \"altitude_band_m\": [" << num(ctx.min_altitude_m, 2) << ", " << num(ctx.max_altitude_m, 2) << "],\n";
  o << "  \"obstacle_inflation_m\": " << num(ctx.inflation_m, 3) << ",\n";
  o << "  \"notes\": \"" << escape(ctx.notes) << "\",\n";
  o << "  \"load_average\": \"" << escape(ctx.load_average) << "\",\n";
  o << "  \"configurations\": [\n";
  for (std::size_t c = 0; c < results.size(); ++c) {
    const ConfigurationResult& cr = results[c];
    const Summary s = summarize_runs(cr.runs);
    o << "    {\"scenario\": \"" << cr.scenario << "\", \"variant\": \"" << cr.variant << "\",\n";
    o << "     \"summary\": {\"runs\": " << s.runs << ", \"successes\": " << s.successes << ", \"reached\": " << s.reached
      << ", \"collision_episodes\": " << s.collisions << ", \"runs_with_collision\": " << s.runs_with_collision
      << ", \"emergency_stops\": " << s.emergency_stops << ", \"replans\": " << s.replans
      << ", \"failed_replans\": " << s.failures << ",\n       \"t_arrive_s\": " << num(s.t_arrive)
      << ", \"l_traj_m\": " << num(s.l_traj) << ", \"v_mean_mps\": " << num(s.v_mean)
      << ", \"v_max_flown_mps\": " << num(s.v_max) << ", \"max_tracking_error_m\": " << num(s.tracking)
      << ", \"min_clearance_agents_m\": " << num(s.min_clear_agents)
      << ", \"min_clearance_static_m\": " << num(s.min_clear_static) << ",\n       \"search_ms\": " << pct_json(s.search)
      << ",\n       \"t_opt_ms\": " << pct_json(s.optimize) << ",\n       \"check_ms\": " << pct_json(s.check)
      << ",\n       \"replan_total_ms\": " << pct_json(s.total) << ",\n       \"replan_step_cpu_ms\": " << pct_json(s.cpu)
      << "},\n";
    o << "     \"runs\": [\n";
    for (std::size_t i = 0; i < cr.runs.size(); ++i) {
      const LoopResult& r = cr.runs[i];
      o << "       {\"seed\": " << r.seed << ", \"success\": " << (r.success() ? "true" : "false")
        << ", \"reached\": " << (r.reached ? "true" : "false") << ", \"collision_episodes\": " << r.collision_episodes
        << ", \"t_arrive_s\": " << num(r.t_arrive_s) << ", \"l_traj_m\": " << num(r.l_traj_m)
        << ", \"v_mean_mps\": " << num(r.v_mean_mps) << ", \"v_max_flown_mps\": " << num(r.v_max_flown_mps)
        << ", \"max_tracking_error_m\": " << num(r.max_tracking_error_m)
        << ", \"min_clearance_agents_m\": " << num(r.min_clearance_agents_m)
        << ", \"min_clearance_static_m\": " << num(r.min_clearance_static_m) << ", \"replans\": " << r.replans
        << ", \"failed_replans\": " << r.failures << ", \"emergency_stops\": " << r.emergency_stops
        << ", \"end\": \"" << escape(r.end_reason) << "\"}" << (i + 1 < cr.runs.size() ? "," : "") << "\n";
    }
    o << "     ]}" << (c + 1 < results.size() ? "," : "") << "\n";
  }
  o << "  ]\n}\n";
  return o.str();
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
