#include "kestrel/evaluation/report.hpp"

#include <cmath>
#include <iomanip>
#include <sstream>

#include "kestrel/common/json.hpp"

namespace kestrel::evaluation {

namespace {

using json::Json;

std::string num(double v, int precision = 3) {
  if (!std::isfinite(v)) return "null";
  std::ostringstream os;
  os << std::fixed << std::setprecision(precision) << v;
  return os.str();
}

}  // namespace

// report.json: 3 decimals for the figures, 1 for CPU % and MB, as report.md shows them.
std::string to_json(const MissionReport& r) {
  using json::rounded;
  Json j;
  j["scenario"] = r.scenario;
  j["seed"] = r.seed;
  j["outcome"] = r.outcome;
  j["success"] = r.success;
  const auto& f = r.flight;
  j["flight"] = {{"goal_reached", f.goal_reached},
                 {"collisions", f.collisions},
                 {"min_clearance_m", rounded(f.min_clearance_m, 3)},
                 {"time_s", rounded(f.flight_time_s, 3)},
                 {"path_length_m", rounded(f.path_length_m, 3)},
                 {"mean_speed_mps", rounded(f.mean_speed_mps, 3)},
                 {"max_speed_mps", rounded(f.max_speed_mps, 3)}};
  const auto& p = r.perception;
  j["perception"] = {{"frames", p.frames},
                     {"dynamic_reports", p.dynamic_reports},
                     {"matched", p.matched},
                     {"false_dynamic", p.false_dynamic},
                     {"position_error_m", json::percentiles(p.position_error_m, 3)},
                     {"velocity_error_mps", json::percentiles(p.velocity_error_mps, 3)}};
  j["planner"] = {{"replans", r.replans}, {"failures", r.planner_failures}};
  Json& timings = j["timings_ms"] = Json::object();
  for (const auto& [name, t] : r.timings_ms) timings[name] = json::percentiles(t, 3);
  Json& cpu = j["cpu_percent"] = Json::object();
  for (const auto& [name, v] : r.cpu_percent) cpu[name] = rounded(v, 1);
  Json& rss = j["rss_mb"] = Json::object();
  for (const auto& [name, v] : r.rss_mb) rss[name] = rounded(v, 1);
  if (const auto& c = r.first_collision) {
    j["first_collision"] = {
        {"t_s", rounded(c->t_s, 3)},
        {"position_m", {rounded(c->position_m.x(), 3), rounded(c->position_m.y(), 3), rounded(c->position_m.z(), 3)}},
        {"speed_mps", rounded(c->speed_mps, 3)},
        {"with", c->with},
        {"planner_state", c->planner_state},
        {"planner_last_failure", c->planner_last_failure},
        {"since_emergency_stop_s", rounded(c->since_emergency_stop_s, 3)},
        {"description", describe(*c)}};
  }
  if (!r.recording.empty()) j["recording"] = r.recording;
  return json::to_text(j);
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
  if (!r.recording.empty()) {
    o << "Recording: [" << r.recording << "](" << r.recording
      << ") - every topic of the flight (MCAP: Foxglove opens it; `kestrel bag info " << r.recording
      << "`, `kestrel play " << r.recording << "`).\n\n";
  }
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

}  // namespace kestrel::evaluation
