#include "system_table.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <limits>
#include <sstream>

#include "kestrel/common/json.hpp"

namespace kestrel::bench {

namespace {

using json::Json;

// A figure of report.json; null (not finite when written) reads as 0.
double figure(const Json& v, const std::string& where) {
  if (v.is_null()) return 0.0;
  if (!v.is_number()) throw std::runtime_error(where + ": not a number");
  return v.get<double>();
}

// A timing's distribution in report.json (components/mission); absent gives zeros (count 0:
// the flight did not measure it).
Percentiles read_percentiles(const Json& timings, const std::string& name) {
  Percentiles p;
  const auto it = timings.find(name);
  if (it == timings.end()) return p;
  const std::string where = "/timings_ms/" + name;
  if (!it->is_object()) throw std::runtime_error(where + ": not an object");
  auto get = [&](const char* key) { return it->contains(key) ? figure(it->at(key), where + "/" + key) : 0.0; };
  p.p50 = get("p50");
  p.p99 = get("p99");
  p.max = get("max");
  p.mean = get("mean");
  p.count = static_cast<std::size_t>(get("count"));
  return p;
}

// "name": figure pairs (cpu_percent, rss_mb); absent gives none.
std::map<std::string, double> read_figures(const Json& report, const std::string& key) {
  std::map<std::string, double> out;
  const auto it = report.find(key);
  if (it == report.end()) return out;
  if (!it->is_object()) throw std::runtime_error("/" + key + ": not an object");
  for (const auto& [name, v] : it->items()) out[name] = figure(v, "/" + key + "/" + name);
  return out;
}

double median(std::vector<double> v) { return v.empty() ? 0.0 : percentile(std::move(v), 0.5); }
double mean(const std::vector<double>& v) {
  double s = 0.0;
  for (double x : v) s += x;
  return v.empty() ? 0.0 : s / static_cast<double>(v.size());
}

std::string num(double v, int precision) {
  if (!std::isfinite(v)) return "null";
  std::ostringstream os;
  os << std::fixed << std::setprecision(precision) << v;
  return os.str();
}

}  // namespace

FlightResult read_flight(const std::string& path, const std::string& scenario, const std::string& variant,
                         uint32_t seed) {
  FlightResult f;
  f.scenario = scenario;
  f.variant = variant;
  f.seed = seed;
  if (!std::filesystem::exists(path)) {
    f.outcome = "no report (" + path + ")";
    return f;
  }
  // A report that cannot be read counts as no report, and the table says why.
  const FlightResult none = f;
  auto unreadable = [&](const std::string& why) {
    FlightResult r = none;
    r.outcome = "unreadable report (" + why + ")";
    return r;
  };
  Json j;
  try {
    j = json::read_file(path);  // its errors name the file and the byte
  } catch (const std::exception& e) {
    return unreadable(e.what());
  }
  try {
    f.success = json::at<bool>(j, "/success");
    f.outcome = json::at<std::string>(j, "/outcome");
    f.goal_reached = json::at<bool>(j, "/flight/goal_reached");
    f.collisions = json::at<uint32_t>(j, "/flight/collisions");
    // null: no clearance was measured (written as infinity).
    f.min_clearance_m = json::number_at(j, "/flight/min_clearance_m", std::numeric_limits<double>::infinity());
    f.time_s = json::number_at(j, "/flight/time_s", 0.0);
    f.mean_speed_mps = json::number_at(j, "/flight/mean_speed_mps", 0.0);
    if (j.contains("first_collision")) f.first_collision = json::at<std::string>(j, "/first_collision/description");
    const Json& t = j.contains("timings_ms") ? j["timings_ms"] : Json::object();
    f.depth_to_obstacles_ms = read_percentiles(t, "latency depth -> obstacles");
    f.depth_to_trajectory_ms = read_percentiles(t, "latency depth -> trajectory");
    f.replan_ms = read_percentiles(t, "replan (search + optimise + check)");
    f.cpu_percent = read_figures(j, "cpu_percent");
    f.rss_mb = read_figures(j, "rss_mb");
  } catch (const std::exception& e) {
    return unreadable(path + ": " + e.what());
  }
  f.report_found = true;
  return f;
}

std::vector<TableRow> fold(const std::vector<FlightResult>& flights) {
  std::vector<std::pair<std::string, std::string>> order;
  std::map<std::pair<std::string, std::string>, std::vector<const FlightResult*>> groups;
  for (const auto& f : flights) {
    auto key = std::make_pair(f.scenario, f.variant);
    if (!groups.count(key)) order.push_back(key);
    groups[key].push_back(&f);
  }
  std::vector<TableRow> rows;
  for (const auto& key : order) {
    TableRow r;
    r.scenario = key.first;
    r.variant = key.second;
    std::vector<double> clearances, speeds, times, o50, o99, t50, t99, p50, p99;
    std::map<std::string, std::vector<double>> cpu;
    r.min_clearance_m = std::numeric_limits<double>::infinity();
    for (const FlightResult* f : groups[key]) {
      ++r.flights;
      if (!f->report_found) {
        ++r.no_report;
        continue;
      }
      if (f->success) {
        ++r.successes;
        speeds.push_back(f->mean_speed_mps);
        times.push_back(f->time_s);
      }
      r.collisions += f->collisions;
      if (f->collisions > 0) ++r.flights_with_collision;
      r.min_clearance_m = std::min(r.min_clearance_m, f->min_clearance_m);
      clearances.push_back(f->min_clearance_m);
      if (f->depth_to_obstacles_ms.count > 0) {
        o50.push_back(f->depth_to_obstacles_ms.p50);
        o99.push_back(f->depth_to_obstacles_ms.p99);
      }
      if (f->depth_to_trajectory_ms.count > 0) {
        t50.push_back(f->depth_to_trajectory_ms.p50);
        t99.push_back(f->depth_to_trajectory_ms.p99);
      }
      if (f->replan_ms.count > 0) {
        p50.push_back(f->replan_ms.p50);
        p99.push_back(f->replan_ms.p99);
      }
      for (const auto& [name, v] : f->cpu_percent) cpu[name].push_back(v);
      for (const auto& [name, v] : f->rss_mb) r.rss_mb[name] = std::max(r.rss_mb[name], v);
    }
    r.success_rate = r.flights > 0 ? static_cast<double>(r.successes) / r.flights : 0.0;
    if (clearances.empty()) r.min_clearance_m = 0.0;
    r.median_min_clearance_m = median(clearances);
    r.mean_speed_mps = mean(speeds);
    r.time_to_goal_s = mean(times);
    auto worst = [](const std::vector<double>& v) { return v.empty() ? 0.0 : *std::max_element(v.begin(), v.end()); };
    r.depth_to_obstacles_p50_ms = median(o50);
    r.depth_to_obstacles_p99_ms = worst(o99);
    r.depth_to_trajectory_p50_ms = median(t50);
    r.depth_to_trajectory_p99_ms = worst(t99);
    r.replan_p50_ms = median(p50);
    r.replan_p99_ms = worst(p99);
    for (const auto& [name, v] : cpu) r.cpu_percent[name] = mean(v);
    rows.push_back(r);
  }
  return rows;
}

// system.json: clearances and speeds to 3 decimals, times and latencies to 2, CPU % and MB to 1.
std::string to_json(const std::vector<TableRow>& rows, const std::vector<FlightResult>& flights, const RunInfo& run) {
  using json::rounded;
  Json j;
  j["seeds"] = run.seeds;
  j["first_seed"] = run.first_seed;
  j["hours"] = json::significant(run.hours, 6);  // as it always was (an ostream's 6 digits)
  j["load_before"] = run.load_before;
  j["load_after"] = run.load_after;
  Json& rows_json = j["rows"] = Json::array();
  for (const TableRow& r : rows) {
    Json row = {{"scenario", r.scenario},
                {"variant", r.variant},
                {"flights", r.flights},
                {"successes", r.successes},
                {"success_rate", rounded(r.success_rate, 3)},
                {"no_report", r.no_report},
                {"collisions", r.collisions},
                {"flights_with_collision", r.flights_with_collision},
                {"min_clearance_m", rounded(r.min_clearance_m, 3)},
                {"median_min_clearance_m", rounded(r.median_min_clearance_m, 3)},
                {"mean_speed_mps", rounded(r.mean_speed_mps, 3)},
                {"time_to_goal_s", rounded(r.time_to_goal_s, 2)},
                {"depth_to_obstacles_ms",
                 {{"p50", rounded(r.depth_to_obstacles_p50_ms, 2)}, {"p99", rounded(r.depth_to_obstacles_p99_ms, 2)}}},
                {"depth_to_trajectory_ms",
                 {{"p50", rounded(r.depth_to_trajectory_p50_ms, 2)}, {"p99", rounded(r.depth_to_trajectory_p99_ms, 2)}}},
                {"replan_ms", {{"p50", rounded(r.replan_p50_ms, 2)}, {"p99", rounded(r.replan_p99_ms, 2)}}}};
    Json& cpu = row["cpu_percent"] = Json::object();
    for (const auto& [n, v] : r.cpu_percent) cpu[n] = rounded(v, 1);
    Json& rss = row["rss_mb"] = Json::object();
    for (const auto& [n, v] : r.rss_mb) rss[n] = rounded(v, 1);
    rows_json.push_back(std::move(row));
  }
  Json& flights_json = j["flights"] = Json::array();
  for (const FlightResult& f : flights) {
    Json flight = {{"scenario", f.scenario},
                   {"variant", f.variant},
                   {"seed", f.seed},
                   {"success", f.success},
                   {"collisions", f.collisions},
                   {"min_clearance_m", rounded(f.min_clearance_m, 3)},
                   {"time_s", rounded(f.time_s, 2)},
                   {"outcome", f.outcome}};
    if (!f.first_collision.empty()) flight["first_collision"] = f.first_collision;
    flights_json.push_back(std::move(flight));
  }
  return json::to_text(j);
}

std::string to_markdown(const std::vector<TableRow>& rows, const std::vector<FlightResult>& flights,
                        const std::string& preamble) {
  std::ostringstream o;
  o << "# System benchmark\n\n" << preamble << "\n\n";
  o << "| scenario | variant | success | collisions (flights) | min clearance min / median (m) | v_mean (m/s) | "
       "time to goal (s) | depth→obstacles p50 / p99 (ms) | depth→trajectory p50 / p99 (ms) | replan p50 / p99 (ms) |\n";
  o << "|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& r : rows) {
    o << "| " << r.scenario << " | " << r.variant << " | " << r.successes << "/" << r.flights << " ("
      << num(100.0 * r.success_rate, 0) << " %)" << (r.no_report ? ", " + std::to_string(r.no_report) + " no report" : "")
      << " | " << r.collisions << " (" << r.flights_with_collision << ") | " << num(r.min_clearance_m, 2) << " / "
      << num(r.median_min_clearance_m, 2) << " | " << num(r.mean_speed_mps, 2) << " | " << num(r.time_to_goal_s, 1)
      << " | " << num(r.depth_to_obstacles_p50_ms, 1) << " / " << num(r.depth_to_obstacles_p99_ms, 1) << " | "
      << num(r.depth_to_trajectory_p50_ms, 1) << " / " << num(r.depth_to_trajectory_p99_ms, 1) << " | "
      << num(r.replan_p50_ms, 2) << " / " << num(r.replan_p99_ms, 2) << " |\n";
  }
  o << "\nCPU (% of one core, mean) and peak RSS (MB) per process:\n\n| scenario | variant | per process |\n|---|---|---|\n";
  for (const auto& r : rows) {
    o << "| " << r.scenario << " | " << r.variant << " | ";
    bool first = true;
    for (const auto& [n, v] : r.cpu_percent) {
      o << (first ? "" : ", ") << n << " " << num(v, 0) << " % / "
        << num(r.rss_mb.count(n) ? r.rss_mb.at(n) : 0.0, 0) << " MB";
      first = false;
    }
    o << " |\n";
  }
  bool any_failed = false;
  for (const auto& f : flights) any_failed = any_failed || !f.success;
  if (any_failed) {
    o << "\nFailed flights (first collision: from the flight's report; the planner's state and last failure as "
         "planner/status gave them):\n\n| scenario | variant | seed | outcome | collisions | min clearance (m) | "
         "first collision |\n|---|---|---|---|---|---|---|\n";
    for (const auto& f : flights) {
      if (f.success) continue;
      std::string first = f.first_collision.empty() ? "-" : f.first_collision;
      for (char& c : first)
        if (c == '|') c = '/';  // a table cell
      o << "| " << f.scenario << " | " << f.variant << " | " << f.seed << " | " << f.outcome << " | " << f.collisions
        << " | " << (f.report_found ? num(f.min_clearance_m, 2) : "-") << " | " << first << " |\n";
    }
  }
  return o.str();
}

}  // namespace kestrel::bench
