#include "kestrel/evaluation/perception_score.hpp"

#include <gtest/gtest.h>

using namespace kestrel::evaluation;

TEST(PerceptionScore, GreedyNearestMatchWithinTheGate) {
  PerceptionScore score(1.0);
  std::vector<TrueAgent> agents = {{{0, 0, 1}, {1, 0, 0}}, {{5, 0, 1}, {0, 1, 0}}};
  std::vector<ObservedObstacle> obs = {
      {{0.3, 0.4, 1}, {1, 0, 0}, true},  // 0.5 m from agent 0, velocity exact
      {{5, 0, 1}, {0, 1.3, 0}, true},    // on agent 1, velocity 0.3 off
      {{9, 9, 1}, {0, 0, 0}, true},      // nobody there: false dynamic
      {{0, 0, 1}, {0, 0, 0}, false},     // static: not scored
  };
  score.add_frame(obs, agents);
  auto s = score.summary();
  EXPECT_EQ(s.frames, 1u);
  EXPECT_EQ(s.dynamic_reports, 3u);
  EXPECT_EQ(s.matched, 2u);
  EXPECT_EQ(s.false_dynamic, 1u);
  EXPECT_DOUBLE_EQ(s.position_error_m.mean, 0.25);
  EXPECT_NEAR(s.velocity_error_mps.mean, 0.15, 1e-12);
}

TEST(PerceptionScore, OneAgentMatchesOneObstacle) {
  PerceptionScore score(1.0);
  std::vector<TrueAgent> agents = {{{0, 0, 1}, {0, 0, 0}}};
  std::vector<ObservedObstacle> obs = {{{0.1, 0, 1}, {0, 0, 0}, true}, {{0.2, 0, 1}, {0, 0, 0}, true}};
  score.add_frame(obs, agents);
  auto s = score.summary();
  EXPECT_EQ(s.matched, 1u);
  EXPECT_EQ(s.false_dynamic, 1u);
  EXPECT_NEAR(s.position_error_m.max, 0.1, 1e-12);  // the nearer one took the agent
}
