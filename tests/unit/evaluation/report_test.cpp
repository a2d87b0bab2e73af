#include "kestrel/evaluation/report.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <limits>
#include <string>
#include <vector>

using namespace kestrel::evaluation;
using nlohmann::ordered_json;

namespace {

// The keys of a JSON object, in the order they were written.
std::vector<std::string> keys(const ordered_json& o) {
  std::vector<std::string> k;
  for (const auto& [key, value] : o.items()) k.push_back(key);
  return k;
}

}  // namespace

TEST(Report, JsonAndMarkdownCarryTheFigures) {
  MissionReport r;
  r.scenario = "crossing";
  r.seed = 3;
  r.outcome = "goal reached";
  r.success = true;
  r.flight.collisions = 0;
  r.flight.min_clearance_m = 0.42;
  r.flight.path_length_m = 29.5;
  r.flight.flight_time_s = 13.1;
  r.timings_ms["replan"] = kestrel::summarize({1.0, 2.0, 3.0});
  std::string j = to_json(r);
  EXPECT_NE(j.find("\"scenario\": \"crossing\""), std::string::npos);
  const ordered_json parsed = ordered_json::parse(j);
  EXPECT_EQ(parsed["flight"]["min_clearance_m"], 0.42);
  EXPECT_EQ(keys(parsed["timings_ms"]["replan"]), (std::vector<std::string>{"p50", "p99", "max", "mean", "count"}));
  EXPECT_EQ(parsed["timings_ms"]["replan"]["p50"], 2.0);
  EXPECT_EQ(parsed["timings_ms"]["replan"]["count"], 3);
  EXPECT_EQ(keys(parsed), (std::vector<std::string>{"scenario", "seed", "outcome", "success", "flight", "perception",
                                                    "planner", "timings_ms", "cpu_percent", "rss_mb"}));
  std::string md = to_markdown(r, "flight.png");
  EXPECT_NE(md.find("**Success**: goal reached"), std::string::npos);
  EXPECT_NE(md.find("| path length | 29.5 m |"), std::string::npos);
  EXPECT_NE(md.find("![top-down view of the flight](flight.png)"), std::string::npos);
  EXPECT_EQ(one_line(r), "SUCCESS (goal reached): 0 collisions, min clearance 0.42 m, 13.1 s, 29.5 m at 0.00 m/s");
  EXPECT_EQ(md.find("Recording:"), std::string::npos);  // no recording: not named
}

TEST(Report, NamesTheFlightsRecording) {
  MissionReport r;
  r.scenario = "crossing";
  r.recording = "flight.mcap";
  const ordered_json parsed = ordered_json::parse(to_json(r));
  EXPECT_EQ(parsed["recording"], "flight.mcap");
  EXPECT_NE(to_markdown(r, "").find("Recording: [flight.mcap](flight.mcap) - every topic of the flight (MCAP: Foxglove "
                                    "opens it; `kestrel bag info flight.mcap`, `kestrel play flight.mcap`)."),
            std::string::npos);
}

// A failed flight's first collision: written as a sentence in report.md and report.json, with
// every figure the mission measured (rounded as written here by hand).
TEST(Report, FirstCollisionIsDescribed) {
  MissionReport r;
  r.scenario = "dense_env1";
  r.outcome = "goal reached with collisions";
  CollisionContext c;
  c.t_s = 12.34;
  c.position_m = Eigen::Vector3d(4.1, -2.25, 1.2);
  c.speed_mps = 2.046;
  c.with = "agent 7";
  c.planner_state = "EMERGENCY_STOP";
  c.planner_last_failure = "no safe plan in time";
  c.since_emergency_stop_s = 0.354;
  const std::string line = describe(c);
  EXPECT_EQ(line,
            "12.3 s after the goal, at (4.10, -2.25, 1.20) at 2.05 m/s, with agent 7; planner EMERGENCY_STOP (last "
            "EMERGENCY_STOP 0.35 s before), last failure: no safe plan in time");
  c.since_emergency_stop_s = -1.0;
  c.planner_last_failure.clear();
  EXPECT_EQ(describe(c), "12.3 s after the goal, at (4.10, -2.25, 1.20) at 2.05 m/s, with agent 7; planner EMERGENCY_STOP");
  r.first_collision = c;
  const std::string j = to_json(r);
  const ordered_json collision = ordered_json::parse(j).at("first_collision");
  EXPECT_EQ(keys(collision), (std::vector<std::string>{"t_s", "position_m", "speed_mps", "with", "planner_state",
                                                       "planner_last_failure", "since_emergency_stop_s", "description"}))
      << j;
  EXPECT_EQ(collision["t_s"], 12.34) << j;
  EXPECT_EQ(collision["position_m"], ordered_json({4.1, -2.25, 1.2})) << j;
  EXPECT_EQ(collision["speed_mps"], 2.046) << j;
  EXPECT_EQ(collision["with"], "agent 7") << j;
  EXPECT_EQ(collision["since_emergency_stop_s"], -1.0) << j;
  EXPECT_NE(to_markdown(r, "").find("First collision: 12.3 s after the goal"), std::string::npos);
  // No collision: no key at all.
  r.first_collision.reset();
  EXPECT_EQ(to_json(r).find("first_collision"), std::string::npos);
}

// Figures are written with the decimals report.md shows (3; CPU % and MB 1), and a figure that
// is not finite (no clearance measured) as null.
TEST(Report, FiguresAreRoundedAndNotFiniteIsNull) {
  MissionReport r;
  r.flight.min_clearance_m = std::numeric_limits<double>::infinity();
  r.flight.path_length_m = 28.123456;
  r.cpu_percent["planner"] = 6.04999;
  r.rss_mb["planner"] = 63.86;
  const ordered_json j = ordered_json::parse(to_json(r));
  EXPECT_TRUE(j["flight"]["min_clearance_m"].is_null());
  EXPECT_EQ(j["flight"]["path_length_m"], 28.123);
  EXPECT_EQ(j["cpu_percent"]["planner"], 6.0);
  EXPECT_EQ(j["rss_mb"]["planner"], 63.9);
}

// Text from outside (an abort reason, the planner's last failure, a component's name) may hold
// any character: report.json stays valid JSON and every string reads back as it went in.
TEST(Report, EveryStringIsEscaped) {
  const std::string nasty = "say \"stop\" \\ now\nsecond line\tcol \x01 end";
  MissionReport r;
  r.scenario = "scenario " + nasty;
  r.outcome = "aborted: " + nasty;
  r.timings_ms["timing " + nasty] = kestrel::summarize({1.0});
  r.cpu_percent["cpu " + nasty] = 12.5;
  r.rss_mb["rss " + nasty] = 80.0;
  CollisionContext c;
  c.with = "with " + nasty;
  c.planner_state = "state " + nasty;
  c.planner_last_failure = "failure " + nasty;
  r.first_collision = c;
  const std::string text = to_json(r);
  ordered_json j;
  ASSERT_NO_THROW(j = ordered_json::parse(text)) << text;
  EXPECT_EQ(j["scenario"], "scenario " + nasty);
  EXPECT_EQ(j["outcome"], "aborted: " + nasty);
  EXPECT_EQ(j["timings_ms"]["timing " + nasty]["p50"], 1.0);
  EXPECT_EQ(j["cpu_percent"]["cpu " + nasty], 12.5);
  EXPECT_EQ(j["rss_mb"]["rss " + nasty], 80.0);
  EXPECT_EQ(j["first_collision"]["with"], "with " + nasty);
  EXPECT_EQ(j["first_collision"]["planner_state"], "state " + nasty);
  EXPECT_EQ(j["first_collision"]["planner_last_failure"], "failure " + nasty);
  EXPECT_EQ(j["first_collision"]["description"], describe(c));
}
