#include "kestrel/perception/cluster_split.hpp"

#include <gtest/gtest.h>

#include <algorithm>

using namespace kestrel::perception;

namespace {

// A walker (points on a vertical 0.3 m cylinder at x = 0) touching a box face at x = 0.3..1.3.
struct Merged {
  std::vector<Eigen::Vector3f> points;
  std::vector<PointVote> votes;
  std::size_t walker = 0;  // the first `walker` points are the walker's
};

Merged merged(PointVote walker_vote) {
  Merged m;
  for (int k = 0; k < 12; ++k)
    for (int j = 0; j < 17; ++j) {
      const double a = M_PI / 2 + M_PI * k / 11.0;  // the half facing -x
      m.points.emplace_back(0.3 * std::cos(a), 0.3 * std::sin(a), 0.2 + 0.1 * j);
      m.votes.push_back(walker_vote);
    }
  m.walker = m.points.size();
  for (int i = 0; i < 10; ++i)
    for (int j = 0; j < 15; ++j) {
      m.points.emplace_back(0.35 + 0.1 * i, 0.3f, 0.2 + 0.1 * j);
      m.votes.push_back(PointVote::kStatic);
    }
  return m;
}

std::vector<std::vector<std::uint32_t>> one_cluster(std::size_t n) {
  std::vector<std::uint32_t> all(n);
  for (std::uint32_t i = 0; i < n; ++i) all[i] = i;
  return {all};
}

}  // namespace

TEST(ClusterSplit, AMovingBodySplitsOutOfTheBoxItTouches) {
  Merged m = merged(PointVote::kDynamic);
  auto clusters = one_cluster(m.points.size());
  const BodyPrior body{{0.0, 0.0, 0.9}, 0.3, 0.9};
  ASSERT_EQ(split_merged_clusters(m.points, m.votes, {body}, SplitConfig{}, &clusters), 1);
  ASSERT_EQ(clusters.size(), 2u);
  // The body's part holds every walker point and only box points within radius + margin.
  const auto& part = clusters[0];
  for (std::uint32_t i = 0; i < m.walker; ++i) EXPECT_NE(std::find(part.begin(), part.end(), i), part.end()) << i;
  for (std::uint32_t i : part) EXPECT_LE((m.points[i].head<2>()).norm(), 0.3 + 0.15 + 1e-6);
  EXPECT_EQ(clusters[0].size() + clusters[1].size(), m.points.size());
}

TEST(ClusterSplit, AStillBodyOrAnAbsentOneSplitsNothing) {
  // A prediction resting on static points (a standing walker, or a track coasting onto a
  // pillar) must not carve a piece out of them.
  Merged still = merged(PointVote::kStatic);
  auto clusters = one_cluster(still.points.size());
  const BodyPrior body{{0.0, 0.0, 0.9}, 0.3, 0.9};
  EXPECT_EQ(split_merged_clusters(still.points, still.votes, {body}, SplitConfig{}, &clusters), 0);
  EXPECT_EQ(clusters.size(), 1u);
  // A body far from every point.
  Merged moving = merged(PointVote::kDynamic);
  clusters = one_cluster(moving.points.size());
  EXPECT_EQ(split_merged_clusters(moving.points, moving.votes, {{{5.0, 5.0, 0.9}, 0.3, 0.9}}, SplitConfig{}, &clusters), 0);
  // A body owning the whole cluster (nothing else in it).
  std::vector<Eigen::Vector3f> walker(moving.points.begin(), moving.points.begin() + moving.walker);
  std::vector<PointVote> votes(walker.size(), PointVote::kDynamic);
  clusters = one_cluster(walker.size());
  EXPECT_EQ(split_merged_clusters(walker, votes, {body}, SplitConfig{}, &clusters), 0);
}

TEST(ClusterSplit, TwoBodiesInOneClusterEachTakeTheirNearestPoints) {
  std::vector<Eigen::Vector3f> points;
  for (int j = 0; j < 10; ++j) {
    for (int k = 0; k < 6; ++k) {
      points.emplace_back(0.05f * k, 0.0f, 0.2f + 0.15f * j);         // walker A around x = 0.1
      points.emplace_back(0.45f + 0.05f * k, 0.0f, 0.2f + 0.15f * j);  // walker B around x = 0.6
    }
  }
  std::vector<PointVote> votes(points.size(), PointVote::kDynamic);
  auto clusters = one_cluster(points.size());
  const std::vector<BodyPrior> bodies = {{{0.1, 0.0, 0.9}, 0.2, 0.8}, {{0.6, 0.0, 0.9}, 0.2, 0.8}};
  ASSERT_EQ(split_merged_clusters(points, votes, bodies, SplitConfig{}, &clusters), 1);
  ASSERT_EQ(clusters.size(), 2u);
  for (const auto& c : clusters) {
    const bool is_a = points[c.front()].x() < 0.35f;
    for (std::uint32_t i : c) EXPECT_EQ(points[i].x() < 0.35f, is_a);
  }
}
