#include "kestrel/mission/report.hpp"

#include <cmath>
#include <iomanip>
#include <sstream>

namespace kestrel::mission {

namespace {

std::string num(double v, int precision = 3) {
  if (!std::isfinite(v)) return "null";
  std::ostringstream os;
  os << std::fixed << std::setprecision(precision) << v;
  return os.str();
}

std::string json_percentiles(const Percentiles& p) {
  return "{\"p50\": " + num(p.p50) + ", \"p99\": " + num(p.p99) + ", \"max\": " + num(p.max) +
         ", \"mean\": " + num(p.mean) + ", \"count\": " + std::to_string(p.count) + "}";
}

std::string quote(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

}  // namespace

std::string to_json(const MissionReport& r) {
  std::ostringstream o;
  o << "{\n  \"scenario\": " << quote(r.scenario) << ",\n  \"seed\": " << r.seed << ",\n  \"outcome\": " << quote(r.outcome)
    << ",\n  \"success\": " << (r.success ? "true" : "false") << ",\n";
  const auto& f = r.flight;
  o << "  \"flight\": {\"goal_reached\": " << (f.goal_reached ? "true" : "false") << ", \"collisions\": " << f.collisions
    << ", \"min_clearance_m\": " << num(f.min_clearance_m) << ", \"time_s\": " << num(f.flight_time_s)
    << ", \"path_length_m\": " << num(f.path_length_m) << ", \"mean_speed_mps\": " << num(f.mean_speed_mps)
    << ", \"max_speed_mps\": " << num(f.max_speed_mps) << "},\n";
  const auto& p = r.perception;
  o << "  \"perception\": {\"frames\": " << p.frames << ", \"dynamic_reports\": " << p.dynamic_reports
    << ", \"matched\": " << p.matched << ", \"false_dynamic\": " << p.false_dynamic
    << ", \"position_error_m\": " << json_percentiles(p.position_error_m)
    << ", \"velocity_error_mps\": " << json_percentiles(p.velocity_error_mps) << "},\n";
  o << "  \"planner\": {\"replans\": " << r.replans << ", \"failures\": " << r.planner_failures << "},\n";
  o << "  \"timings_ms\": {";
  bool first = true;
  for (const auto& [name, t] : r.timings_ms) {
    o << (first ? "" : ", ") << quote(name) << ": " << json_percentiles(t);
    first = false;
  }
  o << "},\n  \"cpu_percent\": {";
  first = true;
  for (const auto& [name, v] : r.cpu_percent) {
    o << (first ? "" : ", ") << quote(name) << ": " << num(v, 1);
    first = false;
  }
  o << "},\n  \"rss_mb\": {";
  first = true;
  for (const auto& [name, v] : r.rss_mb) {
    o << (first ? "" : ", ") << quote(name) << ": " << num(v, 1);
    first = false;
  }
  o << "}";
  if (const auto& c = r.first_collision) {
    o << ",\n  \"first_collision\": {\"t_s\": " << num(c->t_s) << ", \"position_m\": [" << num(c->position_m.x()) << ", "
      << num(c->position_m.y()) << ", " << num(c->position_m.z()) << "], \"speed_mps\": " << num(c->speed_mps)
      << ", \"with\": " << quote(c->with) << ", \"planner_state\": " << quote(c->planner_state)
      << ", \"planner_last_failure\": " << quote(c->planner_last_failure)
      << ", \"since_emergency_stop_s\": " << num(c->since_emergency_stop_s) << ", \"description\": " << quote(describe(*c))
      << "}";
  }
  o << "\n}\n";
  return o.str();
}

std::string describe(const CollisionContext& c) {
  std::ostringstream o;
  o << num(c.t_s, 1) << " s after the goal, at (" << num(c.position_m.x(), 2) << ", " << num(c.position_m.y(), 2) << ", "
    << num(c.position_m.z(), 2) << ") at " << num(c.speed_mps, 2) << " m/s, with " << c.with << "; planner "
    << c.planner_state;
  if (c.since_emergency_stop_s >= 0.0) o << " (last EMERGENCY_STOP " << num(c.since_emergency_stop_s, 2) << " s before)";
  if (!c.planner_last_failure.empty()) o << ", last failure: " << c.planner_last_failure;
  return o.str();
}

std::string to_markdown(const MissionReport& r, const std::string& picture_file) {
  std::ostringstream o;
  const auto& f = r.flight;
  o << "# Flight report: " << r.scenario << ", seed " << r.seed << "\n\n";
  o << "**" << (r.success ? "Success" : "Failure") << "**: " << r.outcome << ". Judged by the simulator's ground truth.\n\n";
  o << "| figure | value |\n| --- | --- |\n";
  o << "| collisions | " << f.collisions << " |\n";
  o << "| minimum clearance (vehicle sphere to nearest surface) | " << num(f.min_clearance_m, 2) << " m |\n";
  o << "| time (goal sent to goal reached) | " << num(f.flight_time_s, 1) << " s |\n";
  o << "| path length | " << num(f.path_length_m, 1) << " m |\n";
  o << "| mean speed / max speed | " << num(f.mean_speed_mps, 2) << " / " << num(f.max_speed_mps, 2) << " m/s |\n";
  o << "| replans (failures) | " << r.replans << " (" << r.planner_failures << ") |\n\n";
  if (r.first_collision) o << "First collision: " << describe(*r.first_collision) << ".\n\n";
  const auto& p = r.perception;
  o << "## Perception against truth\n\n";
  o << "Dynamic obstacles reported: " << p.dynamic_reports << " over " << p.frames << " frames; matched to an agent: "
    << p.matched << "; false dynamic: " << p.false_dynamic << ".\n\n";
  o << "| error | p50 | p99 | mean |\n| --- | --- | --- | --- |\n";
  o << "| position (m) | " << num(p.position_error_m.p50) << " | " << num(p.position_error_m.p99) << " | "
    << num(p.position_error_m.mean) << " |\n";
  o << "| velocity (m/s) | " << num(p.velocity_error_mps.p50) << " | " << num(p.velocity_error_mps.p99) << " | "
    << num(p.velocity_error_mps.mean) << " |\n\n";
  o << "## Timings\n\n| what | p50 ms | p99 ms | samples |\n| --- | --- | --- | --- |\n";
  for (const auto& [name, t] : r.timings_ms) {
    o << "| " << name << " | " << num(t.p50, 2) << " | " << num(t.p99, 2) << " | " << t.count << " |\n";
  }
  o << "\n## Processes\n\n| component | mean CPU % | max RSS MB |\n| --- | --- | --- |\n";
  for (const auto& [name, v] : r.cpu_percent) {
    auto it = r.rss_mb.find(name);
    o << "| " << name << " | " << num(v, 1) << " | " << (it == r.rss_mb.end() ? "-" : num(it->second, 1)) << " |\n";
  }
  if (!picture_file.empty()) o << "\n![top-down view of the flight](" << picture_file << ")\n";
  return o.str();
}

std::string one_line(const MissionReport& r) {
  const auto& f = r.flight;
  std::ostringstream o;
  o << (r.success ? "SUCCESS" : "FAILURE") << " (" << r.outcome << "): " << f.collisions << " collisions, min clearance "
    << num(f.min_clearance_m, 2) << " m, " << num(f.flight_time_s, 1) << " s, " << num(f.path_length_m, 1) << " m at "
    << num(f.mean_speed_mps, 2) << " m/s";
  return o.str();
}

}  // namespace kestrel::mission
