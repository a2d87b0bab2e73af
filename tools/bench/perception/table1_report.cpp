#include "table1_report.hpp"

#include "kestrel/common/json.hpp"

namespace kestrel::perception::bench {

namespace {

using json::Json;

// Six significant digits, as table1.json has always had them.
double fig(double v) { return json::significant(v, 6); }

Json summary_json(const evaluation::MotSummary& s) {
  return {{"position_error_mean_m", fig(s.position_error_mean_m)},
          {"position_error_median_m", fig(s.position_error_median_m)},
          {"position_error_p90_m", fig(s.position_error_p90_m)},
          {"velocity_error_mean_mps", fig(s.velocity_error_mean_mps)},
          {"velocity_error_median_mps", fig(s.velocity_error_median_mps)},
          {"velocity_error_p90_mps", fig(s.velocity_error_p90_mps)},
          {"mota", fig(s.mota)},
          {"recall", fig(s.recall)},
          {"precision", fig(s.precision)},
          {"recall_all_visible", fig(s.recall_all_visible)},
          {"false_dynamic_share", fig(s.false_dynamic_share)},
          {"id_switches", s.id_switches},
          {"gt", s.gt},
          {"tp", s.tp},
          {"fn", s.fn},
          {"fp", s.fp},
          {"visible_agent_frames", s.visible},
          {"static_cluster_frames", s.static_cluster_frames},
          {"static_called_dynamic", s.static_called_dynamic},
          {"frames", s.frames}};
}

Json setup_json(const Table1Setup& s) {
  return {{"scenario", s.scenario},
          {"agents", s.agents},
          {"frames", s.frames},
          {"flight_length_m", fig(s.flight_length_m)},
          {"flight_time_s", fig(s.flight_time_s)},
          {"speed_mps", fig(s.speed_mps)},
          {"gate_m", fig(s.gate_m)},
          {"visible_min_points", s.visible_min_points},
          {"visible_min_fraction", fig(s.visible_min_fraction)},
          {"grace_s", fig(s.grace_s)},
          {"config", s.config}};
}

}  // namespace

std::string to_json(const Table1Results& r) {
  Json j;
  j["benchmark"] = "perception_table1";
  j["setup"] = setup_json(r.setup);
  j["ours"] = summary_json(r.ours);
  j["baseline"] = summary_json(r.baseline);
  j["ours_with_lost_tracks"] = summary_json(r.ours_with_lost_tracks);
  j["ours_with_paper_vote_thresholds"] = summary_json(r.ours_with_paper_vote_thresholds);
  // The paper's Table I (simulation) and the targets Kestrel holds itself to.
  j["paper"] = {{"ours_position_error_m", 0.11},
                {"ours_velocity_error_mps", 0.19},
                {"baseline_position_error_m", 0.14},
                {"baseline_velocity_error_mps", 0.36}};
  j["targets"] = {{"position_error_m", 0.08},
                  {"velocity_error_mps", 0.15},
                  {"mota", 0.90},
                  {"recall", 0.95},
                  {"false_dynamic_share", 0.01}};
  Json& per_seed = j["per_seed"] = Json::array();
  for (const Table1Seed& s : r.per_seed) {
    per_seed.push_back({{"seed", s.seed},
                        {"flight_length_m", fig(s.flight_length_m)},
                        {"ours", summary_json(s.ours)},
                        {"baseline", summary_json(s.baseline)}});
  }
  j["latency_in_this_run"] = {{"total_wall_p50_ms", fig(r.total_wall_ms.p50)},
                              {"total_wall_p99_ms", fig(r.total_wall_ms.p99)},
                              {"total_cpu_p50_ms", fig(r.total_cpu_ms.p50)},
                              {"total_cpu_p99_ms", fig(r.total_cpu_ms.p99)}};
  Json& counters = j["counters"] = Json::object();
  for (const auto& [name, value] : r.counters) counters[name] = value;
  return json::to_text(j);
}

}  // namespace kestrel::perception::bench
