#include "kestrel/perception/dbscan.hpp"

#include <gtest/gtest.h>

#include <functional>
#include <map>
#include <random>
#include <set>

using namespace kestrel::perception;

namespace {

// The textbook O(n^2) algorithm: the slow exact path.
std::vector<bool> core_points(const std::vector<Eigen::Vector3f>& pts, double eps, int min_points) {
  std::vector<bool> core(pts.size());
  for (std::size_t i = 0; i < pts.size(); ++i) {
    int n = 0;
    for (std::size_t j = 0; j < pts.size(); ++j) n += (pts[i] - pts[j]).squaredNorm() <= eps * eps;
    core[i] = n >= min_points;
  }
  return core;
}

}  // namespace

TEST(Dbscan, ThreeHandPlacedBlobsAndIsolatedNoise) {
  std::mt19937 rng(3);
  std::normal_distribution<float> n(0.0f, 0.05f);
  const std::vector<Eigen::Vector3f> centres = {{0, 0, 0}, {2, 0, 0}, {0, 2, 1}};
  std::vector<Eigen::Vector3f> points;
  for (int k = 0; k < 50; ++k)
    for (const auto& c : centres) points.push_back(c + Eigen::Vector3f(n(rng), n(rng), n(rng)));
  const std::vector<Eigen::Vector3f> noise = {{5, 5, 5}, {-5, 0, 0}, {1, 1, 0.5f}, {3, 3, 0}, {0, -3, 2}};
  points.insert(points.end(), noise.begin(), noise.end());

  Dbscan dbscan({0.25, 5});
  std::vector<int> labels;
  ASSERT_EQ(dbscan.cluster(points, &labels), 3);
  // Interleaved input: blob b owns points b, b + 3, b + 6, ...; cluster numbers follow first appearance.
  for (int k = 0; k < 150; ++k) EXPECT_EQ(labels[k], k % 3) << k;
  for (int k = 150; k < 155; ++k) EXPECT_EQ(labels[k], Dbscan::kNoise) << k;
}

TEST(Dbscan, ChainEndsAreBorderPointsAndAGapSplitsTheChain) {
  // Points 0.1 m apart on a line, eps 0.15, min_points 3 (self included): the ends have two
  // neighbours in reach (themselves and one), so they are border points of their chain.
  std::vector<Eigen::Vector3f> points;
  for (int k = 0; k < 5; ++k) points.emplace_back(0.1f * k, 0, 0);
  for (int k = 0; k < 4; ++k) points.emplace_back(1.0f + 0.1f * k, 0, 0);  // 0.6 m gap
  points.emplace_back(3.0f, 0, 0);                                         // alone
  points.emplace_back(3.1f, 0, 0);                                         // a pair: not enough
  Dbscan dbscan({0.15, 3});
  std::vector<int> labels;
  ASSERT_EQ(dbscan.cluster(points, &labels), 2);
  EXPECT_EQ(std::vector<int>(labels.begin(), labels.begin() + 9), (std::vector<int>{0, 0, 0, 0, 0, 1, 1, 1, 1}));
  EXPECT_EQ(labels[9], Dbscan::kNoise);
  EXPECT_EQ(labels[10], Dbscan::kNoise);
}

TEST(Dbscan, AgreesWithTheQuadraticDefinitionOnRandomClouds) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> u(0.0f, 4.0f);
  const double eps = 0.3;
  const int min_points = 4;
  Dbscan dbscan({eps, min_points});
  for (int trial = 0; trial < 5; ++trial) {
    std::vector<Eigen::Vector3f> points(600);
    for (auto& p : points) p = {u(rng), u(rng), 0.5f * u(rng)};
    std::vector<int> labels;
    dbscan.cluster(points, &labels);
    const auto core = core_points(points, eps, min_points);
    for (std::size_t i = 0; i < points.size(); ++i) {
      bool near_core = false;
      for (std::size_t j = 0; j < points.size(); ++j) {
        const bool linked = (points[i] - points[j]).squaredNorm() <= eps * eps;
        if (linked && core[i] && core[j]) {
          EXPECT_EQ(labels[i], labels[j]);  // density-connected cores share a cluster
        }
        if (linked && core[j]) near_core = true;
      }
      if (core[i]) {
        EXPECT_GE(labels[i], 0);
      }
      if (!near_core) {
        EXPECT_EQ(labels[i], Dbscan::kNoise);  // noise: no core point in reach
      }
      if (!core[i] && near_core) {
        // A border point belongs to the cluster of one of its core neighbours.
        bool owner = false;
        for (std::size_t j = 0; j < points.size(); ++j)
          owner |= core[j] && labels[j] == labels[i] && (points[i] - points[j]).squaredNorm() <= eps * eps;
        EXPECT_TRUE(owner) << i;
      }
    }
    // Different core components get different labels: count components by union-find.
    std::vector<int> parent(points.size());
    for (std::size_t i = 0; i < parent.size(); ++i) parent[i] = static_cast<int>(i);
    std::function<int(int)> find = [&](int a) { return parent[a] == a ? a : parent[a] = find(parent[a]); };
    for (std::size_t i = 0; i < points.size(); ++i)
      for (std::size_t j = 0; j < points.size(); ++j)
        if (core[i] && core[j] && (points[i] - points[j]).squaredNorm() <= eps * eps) parent[find(i)] = find(j);
    std::map<int, std::set<int>> labels_of_component;
    for (std::size_t i = 0; i < points.size(); ++i)
      if (core[i]) labels_of_component[find(i)].insert(labels[i]);
    std::set<int> seen;
    for (const auto& [component, ls] : labels_of_component) {
      ASSERT_EQ(ls.size(), 1u);
      EXPECT_TRUE(seen.insert(*ls.begin()).second) << "two components share a label";
    }
  }
}

TEST(Dbscan, EmptyInputHasNoClusters) {
  Dbscan dbscan({0.2, 3});
  std::vector<int> labels;
  EXPECT_EQ(dbscan.cluster({}, &labels), 0);
  EXPECT_TRUE(labels.empty());
}
