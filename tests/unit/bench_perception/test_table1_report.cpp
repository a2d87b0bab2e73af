// The perception benchmark's table1.json: keys and nesting as its readers expect, figures to 6
// significant digits, and every string (scenario, parameter file, counter names) read back as it went in.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <string>

#include "table1_report.hpp"

using namespace kestrel::perception::bench;
using nlohmann::ordered_json;

namespace {

// A quote, a backslash, a newline, a tab and a control character.
const std::string kNasty = "say \"stop\" \\ now\nsecond line\tcol \x01 end";

kestrel::evaluation::MotSummary summary(double position_error, std::uint64_t tp) {
  kestrel::evaluation::MotSummary s;
  s.position_error_mean_m = position_error;
  s.mota = 0.9123456789;
  s.tp = tp;
  s.visible = 2 * tp;
  s.frames = 100;
  return s;
}

}  // namespace

TEST(Table1Report, JsonCarriesSetupScoresAndCounters) {
  Table1Results r;
  r.setup.scenario = "paper_table1 " + kNasty;
  r.setup.config = "/work/" + kNasty + "/perception.yaml";
  r.setup.agents = 12;
  r.setup.frames = 300;
  r.setup.speed_mps = 2.0;
  r.ours = summary(0.0712345678, 40);
  r.baseline = summary(0.14, 30);
  r.per_seed.push_back({7, 31.25, summary(0.05, 10), summary(0.2, 5)});
  r.total_wall_ms.p50 = 4.5;
  r.counters["dropped " + kNasty] = 3;
  const std::string text = to_json(r);
  ordered_json j;
  ASSERT_NO_THROW(j = ordered_json::parse(text)) << text;

  EXPECT_EQ(j["benchmark"], "perception_table1");
  EXPECT_EQ(j["setup"]["scenario"], r.setup.scenario);
  EXPECT_EQ(j["setup"]["config"], r.setup.config);
  EXPECT_EQ(j["setup"]["agents"], 12);
  EXPECT_EQ(j["setup"]["frames"], 300);
  EXPECT_EQ(j["setup"]["speed_mps"], 2.0);
  EXPECT_EQ(j["ours"]["position_error_mean_m"], 0.0712346);  // 6 significant digits
  EXPECT_EQ(j["ours"]["mota"], 0.912346);
  EXPECT_EQ(j["ours"]["tp"], 40);
  EXPECT_EQ(j["ours"]["visible_agent_frames"], 80);
  EXPECT_EQ(j["baseline"]["position_error_mean_m"], 0.14);
  EXPECT_EQ(j["paper"]["baseline_velocity_error_mps"], 0.36);
  EXPECT_EQ(j["targets"]["mota"], 0.9);
  ASSERT_EQ(j["per_seed"].size(), 1u);
  EXPECT_EQ(j["per_seed"][0]["seed"], 7);
  EXPECT_EQ(j["per_seed"][0]["flight_length_m"], 31.25);
  EXPECT_EQ(j["per_seed"][0]["ours"]["tp"], 10);
  EXPECT_EQ(j["per_seed"][0]["baseline"]["position_error_mean_m"], 0.2);
  EXPECT_EQ(j["latency_in_this_run"]["total_wall_p50_ms"], 4.5);
  EXPECT_EQ(j["counters"]["dropped " + kNasty], 3);
  std::vector<std::string> keys;
  for (const auto& [key, value] : j.items()) keys.push_back(key);
  EXPECT_EQ(keys, (std::vector<std::string>{"benchmark", "setup", "ours", "baseline", "ours_with_lost_tracks",
                                            "ours_with_paper_vote_thresholds", "paper", "targets", "per_seed",
                                            "latency_in_this_run", "counters"}));
}
