#include "system_table.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>

namespace kestrel::bench {

namespace {

Percentiles read_percentiles(const YAML::Node& timings, const std::string& name) {
  Percentiles p;
  const YAML::Node n = timings[name];
  if (!n || !n.IsMap()) return p;
  auto get = [&](const char* key) {
    const YAML::Node v = n[key];
    return v && !v.IsNull() ? v.as<double>() : 0.0;
  };
  p.p50 = get("p50");
  p.p99 = get("p99");
  p.max = get("max");
  p.mean = get("mean");
  p.count = n["count"] ? n["count"].as<std::size_t>() : 0;
  return p;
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
  YAML::Node j;
  try {
    j = YAML::LoadFile(path);  // JSON is YAML
  } catch (const std::exception& e) {
    f.outcome = "no report (" + path + ")";
    return f;
  }
  f.report_found = true;
  f.success = j["success"].as<bool>();
  f.outcome = j["outcome"].as<std::string>();
  const YAML::Node fl = j["flight"];
  f.goal_reached = fl["goal_reached"].as<bool>();
  f.collisions = fl["collisions"].as<uint32_t>();
  f.min_clearance_m = fl["min_clearance_m"].IsNull() ? std::numeric_limits<double>::infinity()
                                                     : fl["min_clearance_m"].as<double>();
  f.time_s = fl["time_s"].IsNull() ? 0.0 : fl["time_s"].as<double>();
  f.mean_speed_mps = fl["mean_speed_mps"].IsNull() ? 0.0 : fl["mean_speed_mps"].as<double>();
  if (const YAML::Node c = j["first_collision"]; c && c["description"]) f.first_collision = c["description"].as<std::string>();
  const YAML::Node t = j["timings_ms"];
  f.depth_to_obstacles_ms = read_percentiles(t, "latency depth -> obstacles");
  f.depth_to_trajectory_ms = read_percentiles(t, "latency depth -> trajectory");
  f.replan_ms = read_percentiles(t, "replan (search + optimise + check)");
  for (const auto& kv : j["cpu_percent"]) f.cpu_percent[kv.first.as<std::string>()] = kv.second.as<double>();
  for (const auto& kv : j["rss_mb"]) f.rss_mb[kv.first.as<std::string>()] = kv.second.as<double>();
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

std::string to_json(const std::vector<TableRow>& rows, const std::vector<FlightResult>& flights,
                    const std::string& preamble_fields) {
  std::ostringstream o;
  o << "{\n" << preamble_fields << "  \"rows\": [\n";
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const TableRow& r = rows[i];
    o << "    {\"scenario\": \"" << r.scenario << "\", \"variant\": \"" << r.variant << "\", \"flights\": " << r.flights
      << ", \"successes\": " << r.successes << ", \"success_rate\": " << num(r.success_rate, 3)
      << ", \"no_report\": " << r.no_report << ", \"collisions\": " << r.collisions
      << ", \"flights_with_collision\": " << r.flights_with_collision
      << ", \"min_clearance_m\": " << num(r.min_clearance_m, 3)
      << ", \"median_min_clearance_m\": " << num(r.median_min_clearance_m, 3)
      << ", \"mean_speed_mps\": " << num(r.mean_speed_mps, 3) << ", \"time_to_goal_s\": " << num(r.time_to_goal_s, 2)
      << ", \"depth_to_obstacles_ms\": {\"p50\": " << num(r.depth_to_obstacles_p50_ms, 2)
      << ", \"p99\": " << num(r.depth_to_obstacles_p99_ms, 2) << "}"
      << ", \"depth_to_trajectory_ms\": {\"p50\": " << num(r.depth_to_trajectory_p50_ms, 2)
      << ", \"p99\": " << num(r.depth_to_trajectory_p99_ms, 2) << "}"
      << ", \"replan_ms\": {\"p50\": " << num(r.replan_p50_ms, 2) << ", \"p99\": " << num(r.replan_p99_ms, 2) << "}";
    o << ", \"cpu_percent\": {";
    bool first = true;
    for (const auto& [n, v] : r.cpu_percent) {
      o << (first ? "" : ", ") << "\"" << n << "\": " << num(v, 1);
      first = false;
    }
    o << "}, \"rss_mb\": {";
    first = true;
    for (const auto& [n, v] : r.rss_mb) {
      o << (first ? "" : ", ") << "\"" << n << "\": " << num(v, 1);
      first = false;
    }
    o << "}}" << (i + 1 < rows.size() ? "," : "") << "\n";
  }
  o << "  ],\n  \"flights\": [\n";
  for (std::size_t i = 0; i < flights.size(); ++i) {
    const FlightResult& f = flights[i];
    const auto escaped = [](const std::string& in) {
      std::string e;
      for (char c : in) {
        if (c == '"' || c == '\\') e += '\\';
        e += c;
      }
      return e;
    };
    o << "    {\"scenario\": \"" << f.scenario << "\", \"variant\": \"" << f.variant << "\", \"seed\": " << f.seed
      << ", \"success\": " << (f.success ? "true" : "false") << ", \"collisions\": " << f.collisions
      << ", \"min_clearance_m\": " << num(f.min_clearance_m, 3) << ", \"time_s\": " << num(f.time_s, 2)
      << ", \"outcome\": \"" << escaped(f.outcome) << "\""
      << (f.first_collision.empty() ? "" : ", \"first_collision\": \"" + escaped(f.first_collision) + "\"") << "}"
      << (i + 1 < flights.size() ? "," : "") << "\n";
  }
  o << "  ]\n}\n";
  return o.str();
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
