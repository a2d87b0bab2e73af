// The Table I scorer (tools/bench/perception/mot_eval) on hand-made frames.
#include "kestrel/evaluation/mot_eval.hpp"

#include <gtest/gtest.h>

using namespace kestrel::evaluation;

namespace {

TruthAgent agent(std::uint32_t id, double x, bool eligible = true, bool visible = true) {
  TruthAgent a;
  a.id = id;
  a.position = {x, 0, 0.9};
  a.velocity = {1, 0, 0};
  a.visible = visible;
  a.eligible = eligible;
  return a;
}

Hypothesis hyp(std::uint32_t track, double x, double vx = 1.0) {
  Hypothesis h;
  h.track_id = track;
  h.position = {x, 0, 0.9};
  h.velocity = {vx, 0, 0};
  return h;
}

}  // namespace

TEST(MotEval, APerfectTrackerScoresOne) {
  MotEvaluator e(0.5);
  for (int k = 0; k < 10; ++k) e.add_frame({agent(1, 0.1 * k), agent(2, 5 + 0.1 * k)}, {hyp(7, 0.1 * k), hyp(9, 5 + 0.1 * k)});
  const MotSummary s = e.summary();
  EXPECT_EQ(s.gt, 20u);
  EXPECT_EQ(s.tp, 20u);
  EXPECT_EQ(s.fp + s.fn + s.id_switches, 0u);
  EXPECT_DOUBLE_EQ(s.mota, 1.0);
  EXPECT_DOUBLE_EQ(s.recall, 1.0);
  EXPECT_DOUBLE_EQ(s.position_error_mean_m, 0.0);
}

TEST(MotEval, ErrorsAreMeanDistancesOfMatchedPairs) {
  MotEvaluator e(0.5);
  e.add_frame({agent(1, 0.0)}, {hyp(3, 0.1, 1.2)});
  e.add_frame({agent(1, 0.0)}, {hyp(3, 0.3, 0.6)});
  const MotSummary s = e.summary();
  EXPECT_NEAR(s.position_error_mean_m, 0.2, 1e-12);
  EXPECT_NEAR(s.velocity_error_mean_mps, 0.3, 1e-12);
}

TEST(MotEval, CountsMissesFalsePositivesAndSwitchesIntoMota) {
  MotEvaluator e(0.5);
  // Frame 1: both matched (tracks 1, 2). Frame 2: agent 1 missed, a stray hypothesis far away.
  // Frame 3: agent 1 found again by a new track 5 (a switch), agent 2 still track 2.
  e.add_frame({agent(1, 0.0), agent(2, 3.0)}, {hyp(1, 0.0), hyp(2, 3.0)});
  e.add_frame({agent(1, 0.0), agent(2, 3.0)}, {hyp(2, 3.0), hyp(4, 10.0)});
  e.add_frame({agent(1, 0.0), agent(2, 3.0)}, {hyp(5, 0.1), hyp(2, 3.0)});
  const MotSummary s = e.summary();
  EXPECT_EQ(s.gt, 6u);
  EXPECT_EQ(s.tp, 5u);
  EXPECT_EQ(s.fn, 1u);
  EXPECT_EQ(s.fp, 1u);
  EXPECT_EQ(s.id_switches, 1u);
  EXPECT_NEAR(s.mota, 1.0 - 3.0 / 6.0, 1e-12);
  EXPECT_NEAR(s.precision, 5.0 / 6.0, 1e-12);
}

TEST(MotEval, TwoAgentsExchangingTracksAreTwoSwitches) {
  MotEvaluator e(0.5);
  e.add_frame({agent(1, 0.0), agent(2, 0.6)}, {hyp(1, 0.0), hyp(2, 0.6)});
  // The tracks jump to the other agent, beyond the gate of their old one.
  e.add_frame({agent(1, 0.0), agent(2, 0.6)}, {hyp(1, 0.6), hyp(2, 0.0)});
  EXPECT_EQ(e.summary().id_switches, 2u);
}

TEST(MotEval, ContinuityKeepsLastFramesMatchWithinTheGate) {
  MotEvaluator e(0.5);
  e.add_frame({agent(1, 0.0)}, {hyp(1, 0.0)});
  // A new track sits closer, but track 1 is still within the gate: no switch, the new one is
  // a false positive (a duplicate).
  const auto matched = e.add_frame({agent(1, 0.0)}, {hyp(8, 0.05), hyp(1, 0.4)});
  EXPECT_EQ(matched[0], 1u);
  const MotSummary s = e.summary();
  EXPECT_EQ(s.id_switches, 0u);
  EXPECT_EQ(s.fp, 1u);
}

TEST(MotEval, HypothesesNearNonEligibleAgentsAreNeitherCountedNorFalse) {
  MotEvaluator e(0.5);
  // Agent 1 occluded (invisible), agent 2 visible but not yet eligible: their hypotheses are
  // don't-cares; agent 3 eligible and missed.
  e.add_frame({agent(1, 0.0, false, false), agent(2, 3.0, false, true), agent(3, 6.0)},
              {hyp(1, 0.1), hyp(2, 3.1)});
  const MotSummary s = e.summary();
  EXPECT_EQ(s.gt, 1u);
  EXPECT_EQ(s.fn, 1u);
  EXPECT_EQ(s.fp, 0u);
  EXPECT_EQ(s.visible, 2u);
  EXPECT_EQ(s.visible_matched, 1u);
}

TEST(MotEval, StaticClusterShare) {
  MotEvaluator e(0.5);
  e.add_static_clusters(150, 3);
  e.add_static_clusters(50, 1);
  EXPECT_NEAR(e.summary().false_dynamic_share, 0.02, 1e-12);
}
