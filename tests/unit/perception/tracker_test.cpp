#include "kestrel/perception/tracker.hpp"

#include <gtest/gtest.h>

#include <map>

using namespace kestrel::perception;

namespace {

ClusterMeasurement at(const Eigen::Vector3d& p, double stamp) {
  ClusterMeasurement m;
  m.center = p;
  m.mean = p;
  m.size = {0.25, 0.9};
  m.radius_seen = 0.25;
  m.z_bottom = p.z() - 0.9;
  m.z_top = p.z() + 0.9;
  m.footprint = {stamp, p, {0.25, 0.25, 0.9}};
  m.point_count = 100;
  return m;
}

// Runs two agents that pass each other (paper Fig. 4 right) at dt = 0.1 s and 1.5 m/s each,
// 0.1 m apart sideways, and returns the track id that the cluster of agent A got each frame.
std::vector<std::uint32_t> crossing_ids_of_a(TrackerConfig::Association association) {
  TrackerConfig config;
  config.association = association;
  config.gate_m = 0.5;
  Tracker tracker(config);
  std::vector<std::uint32_t> ids;
  std::vector<int> track_of_cluster;
  for (int k = 0; k <= 26; ++k) {
    const double t = 0.1 * k;
    const Eigen::Vector3d a(-2.0 + 0.15 * k, 0.0, 0.9), b(2.0 - 0.15 * k, 0.1, 0.9);
    tracker.update(t, {at(a, t), at(b, t)}, &track_of_cluster);
    ids.push_back(tracker.tracks()[track_of_cluster[0]].id);
  }
  return ids;
}

}  // namespace

TEST(Tracker, CrossingAgentsKeepTheirIdentitiesWithPropagatedAssociation) {
  const auto ids = crossing_ids_of_a(TrackerConfig::Association::kPropagated);
  for (std::uint32_t id : ids) EXPECT_EQ(id, ids.front());
}

TEST(Tracker, CrossingAgentsSwapWithoutPropagation) {
  // At k = 14 agent A is at x = 0.1 and B at -0.1: A is 0.112 m from where B was and 0.15 m
  // from where it was itself, so previous-frame association hands A B's track.
  const auto ids = crossing_ids_of_a(TrackerConfig::Association::kPreviousFrame);
  for (int k = 0; k <= 13; ++k) EXPECT_EQ(ids[k], ids.front()) << k;
  for (int k = 14; k <= 26; ++k) EXPECT_NE(ids[k], ids.front()) << k;
}

TEST(Tracker, SurvivesAHalfSecondOcclusionAndReassociates) {
  TrackerConfig config;  // t_d = 1 s by default
  Tracker tracker(config);
  std::vector<int> toc;
  const Eigen::Vector3d p0(0, 0, 0.9), v(1.0, 0.3, 0.0);
  std::uint32_t id = 0;
  for (int k = 0; k <= 90; ++k) {
    const double t = k / 30.0;
    const bool occluded = t >= 1.0 && t < 1.5;
    std::vector<ClusterMeasurement> clusters;
    if (!occluded) clusters.push_back(at(p0 + t * v, t));
    tracker.update(t, clusters, &toc);
    ASSERT_EQ(tracker.tracks().size(), 1u) << "t = " << t;
    const Track& track = tracker.tracks()[0];
    if (k == 0) id = track.id;
    EXPECT_EQ(track.id, id) << "t = " << t;
    EXPECT_EQ(track.lost, occluded);
    // While lost, the filter keeps moving the track along (within 5 cm of the truth).
    if (occluded) {
      EXPECT_LT((track.filter.position() - (p0 + t * v)).norm(), 0.05) << t;
    }
  }
  EXPECT_EQ(tracker.tracks_created(), 1u);
}

TEST(Tracker, DropsATrackLostLongerThanTd) {
  TrackerConfig config;
  config.lost_timeout_s = 0.5;
  Tracker tracker(config);
  std::vector<int> toc;
  tracker.update(0.0, {at({0, 0, 1}, 0.0)}, &toc);
  tracker.update(0.4, {}, &toc);
  EXPECT_EQ(tracker.tracks().size(), 1u);
  tracker.update(0.51, {}, &toc);
  EXPECT_TRUE(tracker.tracks().empty());
  tracker.update(0.6, {at({0, 0, 1}, 0.6)}, &toc);
  ASSERT_EQ(tracker.tracks().size(), 1u);
  EXPECT_EQ(tracker.tracks()[0].id, 2u);  // a new track, not the old one
}

TEST(Tracker, GateSeparatesNewObjectsAndEachTrackTakesOneCluster) {
  TrackerConfig config;
  config.gate_m = 0.5;
  Tracker tracker(config);
  std::vector<int> toc;
  tracker.update(0.0, {at({0, 0, 1}, 0.0)}, &toc);
  // Two clusters near the one track: the nearer continues it, the other starts a track;
  // a third beyond the gate also starts one.
  tracker.update(0.1, {at({0.3, 0, 1}, 0.1), at({0.1, 0, 1}, 0.1), at({2, 0, 1}, 0.1)}, &toc);
  ASSERT_EQ(tracker.tracks().size(), 3u);
  EXPECT_EQ(tracker.tracks()[toc[1]].id, 1u);
  EXPECT_NE(tracker.tracks()[toc[0]].id, 1u);
  EXPECT_NE(tracker.tracks()[toc[2]].id, 1u);
  EXPECT_NE(toc[0], toc[2]);
}

TEST(Tracker, HistoryKeepsTheFootprintsOfTheLastHistorySeconds) {
  TrackerConfig config;
  config.history_s = 0.5;
  Tracker tracker(config);
  std::vector<int> toc;
  for (int k = 0; k <= 30; ++k) tracker.update(k / 30.0, {at({0.01 * k, 0, 1}, k / 30.0)}, &toc);
  const Track& t = tracker.tracks()[0];
  // Stamps within [1.0 - 0.5, 1.0]: frames 15 .. 30.
  ASSERT_EQ(t.history.size(), 16u);
  EXPECT_NEAR(t.history.front().stamp_s, 0.5, 1e-9);
  EXPECT_NEAR(t.history.back().center_m.x(), 0.30, 1e-12);
  EXPECT_NE(t.footprint_at(20 / 30.0), nullptr);
  EXPECT_EQ(t.footprint_at(0.1), nullptr);
}

TEST(Tracker, AMatureTrackTakesNoClusterOfAnotherSize) {
  TrackerConfig config;
  Tracker tracker(config);
  std::vector<int> toc;
  for (int k = 0; k <= 10; ++k) tracker.update(k / 30.0, {at({0, 0, 0.9}, k / 30.0)}, &toc);
  ASSERT_EQ(tracker.tracks().size(), 1u);
  // A walker-sized track meets a 1.2 m wide, 3 m tall cluster right where it is predicted.
  ClusterMeasurement pillar = at({0.05, 0, 1.5}, 11 / 30.0);
  pillar.radius_seen = 0.6;
  pillar.z_bottom = 0.0;
  pillar.z_top = 3.0;
  EXPECT_FALSE(tracker.size_consistent(tracker.tracks()[0], pillar));
  tracker.update(11 / 30.0, {pillar}, &toc);
  EXPECT_TRUE(tracker.tracks()[0].lost);
  EXPECT_EQ(tracker.tracks().size(), 2u);
  // Cut off at a side it may look smaller, not bigger.
  ClusterMeasurement cut = at({0.0, 0, 0.9}, 12 / 30.0);
  cut.radius_seen = 0.1;
  cut.radius_valid = false;
  EXPECT_TRUE(tracker.size_consistent(tracker.tracks()[0], cut));
  cut.radius_seen = 0.7;
  EXPECT_FALSE(tracker.size_consistent(tracker.tracks()[0], cut));
}

TEST(Tracker, ALostTrackThatTurnedIsFoundWithinMaxSpeedOfWhereItWasLastSeen) {
  TrackerConfig config;
  config.gate_growth_mps = 0.0;  // only the re-acquisition gate can find it
  config.max_speed_mps = 2.0;
  Tracker tracker(config);
  std::vector<int> toc;
  // Walks +x at 1 m/s for 1 s, is hidden 0.4 s during which it turned back.
  for (int k = 0; k <= 30; ++k) tracker.update(k / 30.0, {at({k / 30.0, 0, 0.9}, k / 30.0)}, &toc);
  const std::uint32_t id = tracker.tracks()[0].id;
  for (int k = 31; k <= 42; ++k) tracker.update(k / 30.0, {}, &toc);
  // Reappears at x = 0.8: 1.6 m behind its prediction (beyond the 0.6 m gate), 0.2 m from
  // where it was last seen (within 0.6 + 2.0 x 0.4 s).
  tracker.update(43 / 30.0, {at({0.8, 0, 0.9}, 43 / 30.0)}, &toc);
  ASSERT_EQ(tracker.tracks().size(), 1u);
  EXPECT_EQ(tracker.tracks()[0].id, id);
  EXPECT_FALSE(tracker.tracks()[0].lost);
}
