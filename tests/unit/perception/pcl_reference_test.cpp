// Kestrel's hashed voxel grid and DBSCAN against PCL's VoxelGrid and EuclideanClusterExtraction
// on synthetic frames with a known answer (the simulated D455 frames: pcl_reference_sim_test.cpp).
#include <gtest/gtest.h>

#include <random>
#include <stdexcept>

#include "kestrel/perception/depth_projection.hpp"
#include "kestrel/perception_pcl/agreement.hpp"
#include "kestrel/perception_pcl/reference.hpp"
#include "pcl_agreement_checks.hpp"
#include "synthetic_scene.hpp"

using namespace kestrel::perception;
using namespace kestrel::perception::pcl_bridge;
using kestrel::perception::test::ClusterComparison;
using kestrel::perception::test::expect_voxels_agree;

namespace {

std::vector<Eigen::Vector3f> blob(const Eigen::Vector3f& centre, int n, float sigma, std::mt19937* rng) {
  std::normal_distribution<float> d(0.0f, sigma);
  std::vector<Eigen::Vector3f> out;
  for (int k = 0; k < n; ++k) out.push_back(centre + Eigen::Vector3f(d(*rng), d(*rng), d(*rng)));
  return out;
}

}  // namespace

TEST(PclReference, VoxelGridGivesTheHandWorkedMeans) {
  // The points of VoxelFilter.HandPlacedPointsGiveTheirMeansAndDropSparseVoxels.
  const std::vector<Eigen::Vector3f> points = {
      {0.01f, 0.01f, 0.01f},  {0.05f, 0.07f, 0.03f},  {0.15f, 0.01f, 0.01f}, {-0.01f, 0.02f, 0.09f},
      {-0.09f, 0.08f, 0.01f}, {-0.05f, 0.05f, 0.05f}, {0.02f, 0.02f, 0.08f},
  };
  PclVoxelGrid grid({0.1, 2});
  std::vector<Eigen::Vector3f> out;
  grid.filter(points, &out);
  ASSERT_EQ(out.size(), 2u);  // PCL's order: by voxel index, x fastest: (-1, 0, 0) before (0, 0, 0)
  EXPECT_NEAR((out[0] - Eigen::Vector3f(-0.05f, 0.05f, 0.05f)).norm(), 0.0f, 1e-6f);
  EXPECT_NEAR((out[1] - Eigen::Vector3f(0.08f / 3, 0.10f / 3, 0.12f / 3)).norm(), 0.0f, 1e-6f);
  EXPECT_LE(expect_voxels_agree(points, {0.1, 2}), 1e-6);
}

TEST(PclReference, VoxelGridsAgreeOnRandomCloudsAtEveryLeafSize) {
  std::mt19937 rng(21);
  std::uniform_real_distribution<float> u(-4.0f, 4.0f);
  std::vector<Eigen::Vector3f> points(30000);
  for (auto& p : points) p = {u(rng), u(rng), 0.4f * u(rng) + 1.0f};
  for (double size : {0.05, 0.1, 0.2, 0.25}) {
    for (int min_points : {1, 2, 3}) {
      SCOPED_TRACE(::testing::Message() << "size " << size << " min " << min_points);
      EXPECT_LE(expect_voxels_agree(points, {size, min_points}), 1e-5);
    }
  }
}

TEST(PclReference, VoxelGridRefusesTheExtentWherePclsIndexWouldOverflow) {
  // 1 cm voxels over 300 x 300 x 30 m: 2.7e12 voxels > 2^31 - 1. PCL would warn and hand the
  // input back unfiltered; the reference says so, while Kestrel's grid (21 bits a side) filters.
  std::vector<Eigen::Vector3f> points;
  for (float x : {-150.0f, 0.0f, 150.0f}) {
    points.push_back({x + 0.001f, 150.0f, 30.0f});
    points.push_back({x + 0.002f, -150.0f, 0.0f});
  }
  PclVoxelGrid grid({0.01, 1});
  std::vector<Eigen::Vector3f> out;
  try {
    grid.filter(points, &out);
    FAIL() << "no overflow reported";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("int32"), std::string::npos) << e.what();
  }
  VoxelFilter ours({0.01, 1});
  std::vector<std::uint32_t> counts;
  ours.filter(points, &out, &counts);
  EXPECT_EQ(out.size(), 6u);  // every point in a voxel of its own
}

TEST(PclReference, SeparatedBlobsAreTheSameClustersForBoth) {
  std::mt19937 rng(3);
  std::vector<Eigen::Vector3f> points;
  for (const Eigen::Vector3f& c : {Eigen::Vector3f(0, 0, 1), Eigen::Vector3f(2, 0, 1), Eigen::Vector3f(0, 2, 1.5f)}) {
    const auto b = blob(c, 60, 0.05f, &rng);
    points.insert(points.end(), b.begin(), b.end());
  }
  for (const Eigen::Vector3f& p : {Eigen::Vector3f(5, 5, 5), Eigen::Vector3f(-5, 0, 0), Eigen::Vector3f(3, 3, 0)}) {
    points.push_back(p);  // lone points: noise for DBSCAN, below min_size for PCL
  }
  const ClusterComparison r = test::expect_clusters_agree(points, 0.25, 5);
  EXPECT_EQ(r.dbscan_clusters, 3);
  EXPECT_EQ(r.euclidean_clusters, 3);
  EXPECT_EQ(r.identical, 3);
  EXPECT_DOUBLE_EQ(r.ari, 1.0);
}

TEST(PclReference, ASparseChainJoinsBlobsForEuclideanClusteringButNotForDbscan) {
  // Two dense blobs 2 m apart joined by a straight chain of points 0.2 m apart: each chain
  // point has 3 points within 0.25 m (itself and two neighbours), below min_points 5, so DBSCAN
  // keeps two clusters (the chain's ends are border points, its middle noise) while Euclidean
  // clustering, which has no density test, sees one.
  std::mt19937 rng(8);
  auto points = blob({0, 0, 1}, 80, 0.04f, &rng);
  const auto right = blob({2, 0, 1}, 80, 0.04f, &rng);
  points.insert(points.end(), right.begin(), right.end());
  for (int k = 1; k < 10; ++k) points.push_back({0.2f * k + 0.013f, 0.0f, 1.0f});
  const ClusterComparison r = test::expect_clusters_agree(points, 0.25, 5);
  EXPECT_EQ(r.dbscan_clusters, 2);
  EXPECT_EQ(r.euclidean_clusters, 1);
  EXPECT_EQ(r.identical, 0);
  EXPECT_LT(r.ari, 1.0);
  // With min_points 1 every point is core: DBSCAN is Euclidean clustering.
  const ClusterComparison all_core = test::expect_clusters_agree(points, 0.25, 1);
  EXPECT_EQ(all_core.dbscan_clusters, 1);
  EXPECT_DOUBLE_EQ(all_core.ari, 1.0);
}

TEST(PclReference, WithMinPointsOneThePartitionsAreIdenticalOnRandomClouds) {
  std::mt19937 rng(4);
  std::uniform_real_distribution<float> u(0.0f, 3.0f);
  std::vector<Eigen::Vector3f> points(1500);
  for (auto& p : points) p = {u(rng), u(rng), u(rng)};
  Dbscan dbscan({0.2, 1});
  PclEuclideanClusters euclid(0.2, 1);
  std::vector<int> a, b;
  const int n = dbscan.cluster(points, &a);
  EXPECT_EQ(euclid.cluster(points, &b), n);
  EXPECT_GT(n, 10);  // a cloud this sparse breaks into many components
  EXPECT_EQ(canonical_labels(a), canonical_labels(b));
  EXPECT_EQ(identical_clusters(a, b), n);
}

TEST(PclReference, ARenderedSceneOfThreeObjectsIsThreeClustersForBoth) {
  // A box and two people-sized cylinders 3-4 m ahead, more than eps apart, from a level camera.
  test::Scene scene;
  scene.boxes.push_back({{3.0, -1.6, 0.0}, {3.6, -0.8, 1.0}});
  scene.cylinders.push_back({{3.5, 0.3}, 0.25, 0.0, 1.8});
  scene.cylinders.push_back({{4.2, 1.4}, 0.3, 0.0, 1.7});
  const kestrel::PinholeCamera cam = kestrel::PinholeCamera::d455_848x480();
  const Eigen::Isometry3d T_world_camera = test::level_camera({0, 0, 1.2}, 0.0);
  const auto pixels = scene.render(cam, T_world_camera);
  std::vector<Eigen::Vector3f> raw, voxels;
  project_depth(test::view_of(pixels, cam, 0.0), cam, T_world_camera, ProjectionConfig{}, &raw);
  ASSERT_GT(raw.size(), 5000u);
  EXPECT_LE(expect_voxels_agree(raw, {0.1, 2}), 1e-5);
  VoxelFilter filter({0.1, 2});
  std::vector<std::uint32_t> counts;
  filter.filter(raw, &voxels, &counts);
  const ClusterComparison r = test::expect_clusters_agree(voxels, 0.25, 5);
  EXPECT_EQ(r.dbscan_clusters, 3);
  EXPECT_EQ(r.euclidean_clusters, 3);
  EXPECT_EQ(r.identical, 3);
}

TEST(PclAgreement, AdjustedRandIndexOfAHandWorkedExample) {
  // a = {0,0,0,1,1,1}, b = {0,0,1,1,2,2}: contingency [[2,1,0],[0,1,2]]; sum C(n_ij,2) = 2,
  // rows 3+3 = 6, columns 1+1+1 = 3, C(6,2) = 15: expected 6*3/15 = 1.2, max 4.5:
  // ARI = (2 - 1.2) / (4.5 - 1.2) = 0.2424...
  EXPECT_NEAR(adjusted_rand_index({0, 0, 0, 1, 1, 1}, {0, 0, 1, 1, 2, 2}), 0.8 / 3.3, 1e-12);
  EXPECT_DOUBLE_EQ(adjusted_rand_index({0, 0, 1, 1}, {5, 5, 2, 2}), 1.0);
  // Noise points are singletons: two noise points are not one cluster.
  EXPECT_LT(adjusted_rand_index({-1, -1, 0, 0}, {1, 1, 0, 0}), 1.0);
  EXPECT_EQ(identical_clusters({0, 0, 1, -1}, {3, 3, 1, 1}), 1);
  EXPECT_EQ(canonical_labels({4, -1, 4, 2, -7}), (std::vector<int>{0, -1, 0, 1, -1}));
}
