// The truth track against samples whose in-between values are worked out by hand.
#include "kestrel/evaluation/truth_track.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace kestrel::evaluation {
namespace {

using Eigen::Vector3d;

TruthSample sample(double t, const Vector3d& p, double yaw_rad, const Vector3d& agent_p, const Vector3d& agent_v) {
  TruthSample s;
  s.stamp_s = t;
  s.sim_time_s = t - 100.0;
  s.agents_time_s = t - 102.0;
  s.position_m = p;
  s.attitude = Eigen::Quaterniond(Eigen::AngleAxisd(yaw_rad, Vector3d::UnitZ()));
  s.agents.push_back({7, agent_p, agent_v, Vector3d(0.3, 0.3, 0.9)});
  return s;
}

TEST(TruthTrack, InterpolatesPoseAndAgentsBetweenTheBracketingSamples) {
  TruthTrack track;
  ASSERT_TRUE(track.add(sample(10.00, Vector3d(0, 0, 1), 0.0, Vector3d(5, 0, 0.9), Vector3d(1, 0, 0))));
  // The walker turns between the samples: his velocity is the nearer sample's, not a blend.
  ASSERT_TRUE(track.add(sample(10.04, Vector3d(0.4, 0, 1), M_PI / 2, Vector3d(5.04, 0, 0.9), Vector3d(-1, 0, 0))));

  const auto at = track.at(10.01);  // a quarter of the way
  ASSERT_TRUE(at);
  EXPECT_NEAR((at->position_m - Vector3d(0.1, 0, 1)).norm(), 0.0, 1e-12);
  EXPECT_NEAR(Eigen::AngleAxisd(at->attitude).angle(), M_PI / 8, 1e-12);  // slerp a quarter of 90 deg
  EXPECT_NEAR(at->agents_time_s, 10.01 - 102.0, 1e-9);
  EXPECT_NEAR((at->agents[0].position_m - Vector3d(5.01, 0, 0.9)).norm(), 0.0, 1e-12);
  EXPECT_EQ(at->agents[0].velocity_mps, Vector3d(1, 0, 0));
  EXPECT_EQ(track.at(10.03)->agents[0].velocity_mps, Vector3d(-1, 0, 0));
  // A sample's own stamp gives the sample; outside the track nothing.
  EXPECT_EQ(track.at(10.04)->position_m, Vector3d(0.4, 0, 1));
  EXPECT_EQ(track.at(10.00)->position_m, Vector3d(0, 0, 1));
  EXPECT_FALSE(track.at(9.99));
  EXPECT_FALSE(track.at(10.05));
}

TEST(TruthTrack, RefusesGapsAndChangedAgentsButGivesTheNearest) {
  TruthTrack track(0.1);
  track.add(sample(10.0, Vector3d(0, 0, 1), 0.0, Vector3d(5, 0, 0.9), Vector3d(1, 0, 0)));
  track.add(sample(10.3, Vector3d(3, 0, 1), 0.0, Vector3d(5.3, 0, 0.9), Vector3d(1, 0, 0)));  // a 0.3 s gap
  EXPECT_FALSE(track.at(10.1));
  EXPECT_EQ(track.nearest(10.1)->stamp_s, 10.0);
  EXPECT_EQ(track.nearest(10.2)->stamp_s, 10.3);
  EXPECT_EQ(track.nearest(50.0)->stamp_s, 10.3);
  EXPECT_EQ(track.nearest(1.0)->stamp_s, 10.0);

  TruthSample other = sample(10.35, Vector3d(3.5, 0, 1), 0.0, Vector3d(5.35, 0, 0.9), Vector3d(1, 0, 0));
  other.agents[0].id = 8;  // someone else
  track.add(other);
  EXPECT_FALSE(track.at(10.32));
  EXPECT_FALSE(TruthTrack().nearest(1.0));
}

TEST(TruthTrack, TakesSamplesInTimeOrderAndForgetsOldOnes) {
  TruthTrack track;
  EXPECT_TRUE(track.add(sample(1.0, Vector3d::Zero(), 0, Vector3d::Zero(), Vector3d::Zero())));
  EXPECT_FALSE(track.add(sample(1.0, Vector3d::Zero(), 0, Vector3d::Zero(), Vector3d::Zero())));
  EXPECT_FALSE(track.add(sample(0.5, Vector3d::Zero(), 0, Vector3d::Zero(), Vector3d::Zero())));
  for (double t : {1.05, 1.10, 1.15}) track.add(sample(t, Vector3d::Zero(), 0, Vector3d::Zero(), Vector3d::Zero()));
  track.drop_before(1.12);
  ASSERT_EQ(track.samples().size(), 2u);  // 1.10 still brackets 1.12
  EXPECT_EQ(track.samples().front().stamp_s, 1.10);
  EXPECT_TRUE(track.at(1.12));
}

}  // namespace
}  // namespace kestrel::evaluation
