#include "kestrel/mission/report.hpp"

#include <gtest/gtest.h>

using namespace kestrel::mission;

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
  EXPECT_NE(j.find("\"min_clearance_m\": 0.420"), std::string::npos);
  EXPECT_NE(j.find("\"replan\": {\"p50\": 2.000"), std::string::npos);
  std::string md = to_markdown(r, "flight.png");
  EXPECT_NE(md.find("**Success**: goal reached"), std::string::npos);
  EXPECT_NE(md.find("| path length | 29.5 m |"), std::string::npos);
  EXPECT_NE(md.find("![top-down view of the flight](flight.png)"), std::string::npos);
  EXPECT_EQ(one_line(r), "SUCCESS (goal reached): 0 collisions, min clearance 0.42 m, 13.1 s, 29.5 m at 0.00 m/s");
}
