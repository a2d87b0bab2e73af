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
  EXPECT_NE(j.find("\"first_collision\": {\"t_s\": 12.340, \"position_m\": [4.100, -2.250, 1.200], \"speed_mps\": 2.046, "
                   "\"with\": \"agent 7\""),
            std::string::npos)
      << j;
  EXPECT_NE(j.find("\"since_emergency_stop_s\": -1.000"), std::string::npos) << j;
  EXPECT_NE(to_markdown(r, "").find("First collision: 12.3 s after the goal"), std::string::npos);
  // No collision: no key at all.
  r.first_collision.reset();
  EXPECT_EQ(to_json(r).find("first_collision"), std::string::npos);
}
