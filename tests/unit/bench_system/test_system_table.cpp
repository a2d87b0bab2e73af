// The system benchmark's table from report.json files written here by hand: success rate,
// collision and clearance folding, latency median-of-p50 / worst-p99, missing reports.
#include <gtest/gtest.h>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <limits>

#include "kestrel/evaluation/report.hpp"
#include "system_table.hpp"

namespace fs = std::filesystem;
using kestrel::bench::FlightResult;
using nlohmann::ordered_json;

namespace {

// A quote, a backslash, a newline, a tab and a control character.
const std::string kNasty = "say \"stop\" \\ now\nsecond line\tcol \x01 end";

std::string temp_file(const std::string& name, const std::string& text) {
  const fs::path dir = fs::temp_directory_path() / ("kestrel_system_table_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string path = (dir / name).string();
  std::ofstream(path) << text;
  return path;
}

std::string write_report(const std::string& name, bool success, int collisions, double clearance, double time_s,
                         double speed, double obst_p50, double obst_p99, double cpu_perception) {
  const fs::path dir = fs::temp_directory_path() / ("kestrel_system_table_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string path = (dir / (name + ".json")).string();
  std::ofstream(path) << "{\n  \"scenario\": \"crossing\",\n  \"seed\": 1,\n  \"outcome\": \""
                      << (success ? "goal reached" : "goal reached with collisions") << "\",\n  \"success\": "
                      << (success ? "true" : "false") << ",\n  \"flight\": {\"goal_reached\": true, \"collisions\": "
                      << collisions << ", \"min_clearance_m\": " << clearance << ", \"time_s\": " << time_s
                      << ", \"path_length_m\": 28.0, \"mean_speed_mps\": " << speed
                      << ", \"max_speed_mps\": 2.5},\n  \"timings_ms\": {\"latency depth -> obstacles\": {\"p50\": "
                      << obst_p50 << ", \"p99\": " << obst_p99
                      << ", \"max\": 99.0, \"mean\": 1.0, \"count\": 300}},\n  \"cpu_percent\": {\"perception\": "
                      << cpu_perception << "},\n  \"rss_mb\": {\"perception\": 50.0}"
                      << (collisions > 0 ? ",\n  \"first_collision\": {\"t_s\": 3.0, \"description\": \"3.0 s after the goal, "
                                           "with agent 4; planner EMERGENCY_STOP\"}"
                                         : "")
                      << "\n}\n";
  return path;
}

}  // namespace

TEST(SystemTable, FoldsFlightsOfOneScenarioAndVariant) {
  std::vector<FlightResult> flights;
  flights.push_back(kestrel::bench::read_flight(write_report("a", true, 0, 0.40, 14.0, 2.0, 20.0, 40.0, 30.0),
                                                "crossing", "perception", 1));
  flights.push_back(kestrel::bench::read_flight(write_report("b", true, 0, 0.20, 16.0, 1.8, 24.0, 45.0, 40.0),
                                                "crossing", "perception", 2));
  flights.push_back(kestrel::bench::read_flight(write_report("c", false, 2, -0.10, 15.0, 1.9, 22.0, 90.0, 50.0),
                                                "crossing", "perception", 3));
  flights.push_back(kestrel::bench::read_flight("/nonexistent/report.json", "crossing", "perception", 4));
  flights.push_back(kestrel::bench::read_flight(write_report("d", true, 0, 0.5, 12.0, 2.3, 5.0, 6.0, 10.0),
                                                "crossing", "truth_obstacles", 1));
  ASSERT_FALSE(flights[3].report_found);

  const auto rows = kestrel::bench::fold(flights);
  ASSERT_EQ(rows.size(), 2u);
  const auto& r = rows[0];
  EXPECT_EQ(r.variant, "perception");
  EXPECT_EQ(r.flights, 4);
  EXPECT_EQ(r.successes, 2);
  EXPECT_EQ(r.no_report, 1);
  EXPECT_DOUBLE_EQ(r.success_rate, 0.5);  // a flight without a report is a failure
  EXPECT_EQ(r.collisions, 2u);
  EXPECT_EQ(r.flights_with_collision, 1);
  EXPECT_DOUBLE_EQ(r.min_clearance_m, -0.10);
  EXPECT_DOUBLE_EQ(r.median_min_clearance_m, 0.20);  // of -0.10, 0.20, 0.40
  EXPECT_DOUBLE_EQ(r.mean_speed_mps, 1.9);           // successful flights only: (2.0 + 1.8) / 2
  EXPECT_DOUBLE_EQ(r.time_to_goal_s, 15.0);          // (14 + 16) / 2
  EXPECT_DOUBLE_EQ(r.depth_to_obstacles_p50_ms, 22.0);  // median of 20, 24, 22
  EXPECT_DOUBLE_EQ(r.depth_to_obstacles_p99_ms, 90.0);  // the worst flight's p99
  EXPECT_DOUBLE_EQ(r.cpu_percent.at("perception"), 40.0);
  EXPECT_DOUBLE_EQ(r.rss_mb.at("perception"), 50.0);
  EXPECT_EQ(rows[1].variant, "truth_obstacles");
  EXPECT_EQ(rows[1].successes, 1);

  EXPECT_EQ(flights[2].first_collision, "3.0 s after the goal, with agent 4; planner EMERGENCY_STOP");
  EXPECT_EQ(flights[0].first_collision, "");

  const std::string md = kestrel::bench::to_markdown(rows, flights, "test");
  EXPECT_NE(md.find("| crossing | perception | 2/4 (50 %), 1 no report | 2 (1) |"), std::string::npos) << md;
  // The failed flights, each on its own line; the successful ones are not listed.
  EXPECT_NE(md.find("| crossing | perception | 3 | goal reached with collisions | 2 | -0.10 | 3.0 s after the goal, with "
                    "agent 4; planner EMERGENCY_STOP |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("| crossing | perception | 4 | no report (/nonexistent/report.json) | 0 | - | - |"), std::string::npos)
      << md;
  EXPECT_EQ(md.find("| crossing | perception | 1 |"), std::string::npos) << md;
  const std::string json = kestrel::bench::to_json(rows, flights, {});
  EXPECT_NE(json.find("\"first_collision\": \"3.0 s after the goal, with agent 4; planner EMERGENCY_STOP\""),
            std::string::npos);
}

// The report kestrel-mission writes (components/mission's to_json) reads back whole, whatever
// its strings hold.
TEST(SystemTable, ReadsTheReportTheMissionWrites) {
  kestrel::evaluation::MissionReport m;
  m.scenario = "crossing";
  m.outcome = "aborted: " + kNasty;
  m.flight.goal_reached = true;
  m.flight.collisions = 3;
  m.flight.min_clearance_m = -0.125;
  m.flight.flight_time_s = 17.25;
  m.flight.mean_speed_mps = 1.875;
  m.timings_ms["latency depth -> obstacles"] = kestrel::summarize({8.0, 9.0, 30.0});
  m.timings_ms["replan (search + optimise + check)"] = kestrel::summarize({0.5});
  m.cpu_percent["planner " + kNasty] = 6.5;
  m.rss_mb["planner " + kNasty] = 64.0;
  kestrel::evaluation::CollisionContext c;
  c.with = "agent 7";
  c.planner_state = "EMERGENCY_STOP";
  c.planner_last_failure = kNasty;
  m.first_collision = c;
  const FlightResult f = kestrel::bench::read_flight(temp_file("mission.json", kestrel::evaluation::to_json(m)), "crossing",
                                                     "perception", 5);
  ASSERT_TRUE(f.report_found) << f.outcome;
  EXPECT_FALSE(f.success);
  EXPECT_TRUE(f.goal_reached);
  EXPECT_EQ(f.outcome, "aborted: " + kNasty);
  EXPECT_EQ(f.collisions, 3u);
  EXPECT_EQ(f.min_clearance_m, -0.125);
  EXPECT_EQ(f.time_s, 17.25);
  EXPECT_EQ(f.mean_speed_mps, 1.875);
  EXPECT_EQ(f.first_collision, kestrel::evaluation::describe(c));
  EXPECT_EQ(f.depth_to_obstacles_ms.p50, 9.0);  // nearest rank of 8, 9, 30
  EXPECT_EQ(f.depth_to_obstacles_ms.p99, 30.0);
  EXPECT_EQ(f.depth_to_obstacles_ms.count, 3u);
  EXPECT_EQ(f.depth_to_trajectory_ms.count, 0u);  // not in the report
  EXPECT_EQ(f.replan_ms.p50, 0.5);
  EXPECT_EQ(f.cpu_percent.at("planner " + kNasty), 6.5);
  EXPECT_EQ(f.rss_mb.at("planner " + kNasty), 64.0);
}

// No clearance measured: the mission writes infinity as null, and the table reads it back as
// infinity (no flight's minimum).
TEST(SystemTable, NullClearanceIsNoneMeasured) {
  kestrel::evaluation::MissionReport m;
  m.flight.min_clearance_m = std::numeric_limits<double>::infinity();
  const FlightResult f =
      kestrel::bench::read_flight(temp_file("null.json", kestrel::evaluation::to_json(m)), "crossing", "perception", 1);
  ASSERT_TRUE(f.report_found) << f.outcome;
  EXPECT_EQ(f.min_clearance_m, std::numeric_limits<double>::infinity());
}

// A report cut short or missing a key is no report, and the outcome says where it went wrong.
TEST(SystemTable, UnreadableReportNamesFileAndPlace) {
  const std::string cut = temp_file("cut.json", "{\"success\": true, \"outcome\": \"goal");
  const FlightResult a = kestrel::bench::read_flight(cut, "crossing", "perception", 1);
  EXPECT_FALSE(a.report_found);
  EXPECT_EQ(a.outcome.rfind("unreadable report (" + cut + ": invalid JSON at byte 35", 0), 0u) << a.outcome;
  const std::string keyless =
      temp_file("keyless.json", R"({"success": true, "outcome": "goal reached", "flight": {"goal_reached": true}})");
  const FlightResult b = kestrel::bench::read_flight(keyless, "crossing", "perception", 1);
  EXPECT_FALSE(b.report_found);
  EXPECT_EQ(b.outcome, "unreadable report (" + keyless + ": /flight/collisions: missing)");
  const auto rows = kestrel::bench::fold({a, b});
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0].no_report, 2);
}

// system.json is valid whatever the scenario, variant, outcome, collision and process names hold.
TEST(SystemTable, JsonEscapesEveryString) {
  FlightResult f;
  f.scenario = "scenario " + kNasty;
  f.variant = "variant " + kNasty;
  f.seed = 9;
  f.report_found = true;
  f.outcome = "outcome " + kNasty;
  f.first_collision = "collision " + kNasty;
  f.min_clearance_m = 0.5;
  f.cpu_percent["cpu " + kNasty] = 10.0;
  f.rss_mb["rss " + kNasty] = 50.0;
  const std::vector<FlightResult> flights{f};
  const auto rows = kestrel::bench::fold(flights);
  const kestrel::bench::RunInfo run{20, 1, 0.5, "1.00 " + kNasty, "2.00"};
  const std::string text = kestrel::bench::to_json(rows, flights, run);
  ordered_json j;
  ASSERT_NO_THROW(j = ordered_json::parse(text)) << text;
  EXPECT_EQ(j["seeds"], 20);
  EXPECT_EQ(j["load_before"], "1.00 " + kNasty);
  ASSERT_EQ(j["rows"].size(), 1u);
  EXPECT_EQ(j["rows"][0]["scenario"], "scenario " + kNasty);
  EXPECT_EQ(j["rows"][0]["variant"], "variant " + kNasty);
  EXPECT_EQ(j["rows"][0]["min_clearance_m"], 0.5);
  EXPECT_EQ(j["rows"][0]["cpu_percent"]["cpu " + kNasty], 10.0);
  EXPECT_EQ(j["rows"][0]["rss_mb"]["rss " + kNasty], 50.0);
  ASSERT_EQ(j["flights"].size(), 1u);
  EXPECT_EQ(j["flights"][0]["scenario"], "scenario " + kNasty);
  EXPECT_EQ(j["flights"][0]["variant"], "variant " + kNasty);
  EXPECT_EQ(j["flights"][0]["seed"], 9);
  EXPECT_EQ(j["flights"][0]["outcome"], "outcome " + kNasty);
  EXPECT_EQ(j["flights"][0]["first_collision"], "collision " + kNasty);
}
