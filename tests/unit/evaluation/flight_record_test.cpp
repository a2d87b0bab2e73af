#include "kestrel/evaluation/flight_record.hpp"

#include <gtest/gtest.h>

using namespace kestrel::evaluation;

namespace {
TruthPoint at(double t, double x, double y, double clearance, uint32_t collisions, bool goal = false) {
  TruthPoint p;
  p.t_s = t;
  p.position_m = {x, y, 1.0};
  p.velocity_mps = {1.0, 0.0, 0.0};
  p.clearance_m = clearance;
  p.collisions = collisions;
  p.goal_reached = goal;
  return p;
}
}  // namespace

TEST(FlightRecord, JudgesOnlyTheFlightPhase) {
  FlightRecord r;
  r.add(at(0.0, 0, 0, -0.5, 1));  // before the flight: a collision while taking off does not count
  r.start_flight(1.0);
  r.add(at(1.0, 0, 0, 2.0, 1));
  r.add(at(2.0, 3, 4, 0.7, 1));  // 5 m in 1 s
  r.add(at(3.0, 3, 7, 0.3, 2));  // 3 m more; one new collision
  r.add(at(4.0, 6, 7, 1.0, 2, true));  // 3 m more; goal
  r.add(at(5.0, 6, 9, -1.0, 3));  // after the goal: path stops counting
  auto s = r.summary();
  EXPECT_TRUE(s.goal_reached);
  EXPECT_DOUBLE_EQ(s.path_length_m, 11.0);
  EXPECT_DOUBLE_EQ(s.flight_time_s, 3.0);
  EXPECT_NEAR(s.mean_speed_mps, 11.0 / 3.0, 1e-12);
  EXPECT_EQ(s.collisions, 2u);          // 1 before the flight, 3 at the end -> 2 during it
  EXPECT_DOUBLE_EQ(s.min_clearance_m, -1.0);  // the flight phase has not ended: still judged
  r.end_flight(4.5);
  s = r.summary();
  EXPECT_EQ(s.collisions, 1u);
  EXPECT_DOUBLE_EQ(s.min_clearance_m, 0.3);
}

TEST(FlightRecord, NoGoalMeansTheWholeFlightCounts) {
  FlightRecord r;
  r.start_flight(0.0);
  r.add(at(0.0, 0, 0, 1, 0));
  r.add(at(10.0, 10, 0, 1, 0));
  r.end_flight(10.0);
  auto s = r.summary();
  EXPECT_FALSE(s.goal_reached);
  EXPECT_DOUBLE_EQ(s.flight_time_s, 10.0);
  EXPECT_DOUBLE_EQ(s.mean_speed_mps, 1.0);
}
