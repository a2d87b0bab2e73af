// The system benchmark's table from report.json files written here by hand: success rate,
// collision and clearance folding, latency median-of-p50 / worst-p99, missing reports.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "system_table.hpp"

namespace fs = std::filesystem;
using kestrel::bench::FlightResult;

namespace {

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
  const std::string json = kestrel::bench::to_json(rows, flights, "");
  EXPECT_NE(json.find("\"first_collision\": \"3.0 s after the goal, with agent 4; planner EMERGENCY_STOP\""),
            std::string::npos);
}
