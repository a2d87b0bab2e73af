// The planner benchmark's results.json: the summary folded from runs worked out here by hand,
// the figures rounded as documented, and every string (scenario, variant, why a run ended, the
// context) read back as it went in.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

#include "report.hpp"

using kestrel::bench::ConfigurationResult;
using kestrel::bench::LoopResult;
using nlohmann::ordered_json;

namespace {

// A quote, a backslash, a newline, a tab and a control character.
const std::string kNasty = "say \"stop\" \\ now\nsecond line\tcol \x01 end";

LoopResult run(uint32_t seed, bool reached, int collisions, double t_arrive, double l_traj, double clearance,
               const std::string& end_reason) {
  LoopResult r;
  r.seed = seed;
  r.reached = reached;
  r.collision_episodes = collisions;
  r.t_arrive_s = t_arrive;
  r.l_traj_m = l_traj;
  r.v_mean_mps = reached ? l_traj / t_arrive : 0.0;
  r.min_clearance_agents_m = clearance;
  r.replans = 10;
  r.failures = 1;
  r.optimize_ms = {0.25, 0.5, 1.0};
  r.end_reason = end_reason;
  return r;
}

}  // namespace

TEST(PlanningReport, JsonCarriesTheRunsAndTheirSummary) {
  ConfigurationResult cr;
  cr.scenario = "paper_table2_n20_v1";
  cr.variant = "full";
  cr.runs = {run(1, true, 0, 12.0, 27.0, 0.3, "goal reached"), run(2, true, 1, 14.0, 29.0, -0.05, "goal reached"),
             run(3, false, 0, 0.0, 0.0, 0.41234, "timeout")};
  kestrel::bench::ReportContext ctx;
  ctx.config_path = "/work/main/config/planner.yaml";
  ctx.min_altitude_m = 0.5;
  ctx.max_altitude_m = 2.0;
  ctx.inflation_m = 0.35;
  const std::string text = kestrel::bench::to_json({cr}, ctx);
  ordered_json j;
  ASSERT_NO_THROW(j = ordered_json::parse(text)) << text;

  EXPECT_EQ(j["config"], ctx.config_path);
  EXPECT_EQ(j["altitude_band_m"], ordered_json({0.5, 2.0}));
  EXPECT_EQ(j["obstacle_inflation_m"], 0.35);
  ASSERT_EQ(j["configurations"].size(), 1u);
  const ordered_json& c = j["configurations"][0];
  EXPECT_EQ(c["scenario"], "paper_table2_n20_v1");
  EXPECT_EQ(c["variant"], "full");

  const ordered_json& s = c["summary"];
  EXPECT_EQ(s["runs"], 3);
  EXPECT_EQ(s["successes"], 1);  // reached with no collision: seed 1 only
  EXPECT_EQ(s["reached"], 2);
  EXPECT_EQ(s["collision_episodes"], 1);
  EXPECT_EQ(s["runs_with_collision"], 1);
  EXPECT_EQ(s["replans"], 30);
  EXPECT_EQ(s["failed_replans"], 3);
  EXPECT_EQ(s["t_arrive_s"], 13.0);   // mean over the reached runs: (12 + 14) / 2
  EXPECT_EQ(s["l_traj_m"], 28.0);     // (27 + 29) / 2
  EXPECT_EQ(s["v_mean_mps"], 2.161);  // (27 / 12 + 29 / 14) / 2 = 2.16071...
  EXPECT_EQ(s["min_clearance_agents_m"], -0.05);
  EXPECT_EQ(s["min_clearance_static_m"], 1e9);  // no static obstacle came near
  // t_opt: the nine samples 0.25, 0.5, 1.0 three times; nearest rank p50 0.5, p99 1.0, mean 0.5833...
  EXPECT_EQ(s["t_opt_ms"], ordered_json::parse(R"({"p50": 0.5, "p99": 1.0, "max": 1.0, "mean": 0.5833, "samples": 9})"));
  EXPECT_EQ(s["search_ms"]["samples"], 0);

  ASSERT_EQ(c["runs"].size(), 3u);
  const ordered_json& third = c["runs"][2];
  EXPECT_EQ(third["seed"], 3);
  EXPECT_EQ(third["success"], false);
  EXPECT_EQ(third["reached"], false);
  EXPECT_EQ(third["min_clearance_agents_m"], 0.412);
  EXPECT_EQ(third["end"], "timeout");
  EXPECT_EQ(c["runs"][1]["success"], false);  // reached, but collided
}

// Strings from outside (a path, why a run ended, notes) may hold any character.
TEST(PlanningReport, EveryStringIsEscaped) {
  ConfigurationResult cr;
  cr.scenario = "scenario " + kNasty;
  cr.variant = "variant " + kNasty;
  cr.runs = {run(1, false, 0, 0.0, 0.0, 1.0, "aborted: " + kNasty)};
  kestrel::bench::ReportContext ctx;
  ctx.config_path = "/work/" + kNasty + "/planner.yaml";
  ctx.tracker = "tracker " + kNasty;
  ctx.notes = "notes " + kNasty;
  ctx.load_average = "1.0 " + kNasty;
  const std::string text = kestrel::bench::to_json({cr}, ctx);
  ordered_json j;
  ASSERT_NO_THROW(j = ordered_json::parse(text)) << text;
  EXPECT_EQ(j["config"], ctx.config_path);
  EXPECT_EQ(j["tracker"], ctx.tracker);
  EXPECT_EQ(j["notes"], ctx.notes);
  EXPECT_EQ(j["load_average"], ctx.load_average);
  EXPECT_EQ(j["configurations"][0]["scenario"], cr.scenario);
  EXPECT_EQ(j["configurations"][0]["variant"], cr.variant);
  EXPECT_EQ(j["configurations"][0]["runs"][0]["end"], "aborted: " + kNasty);
}
