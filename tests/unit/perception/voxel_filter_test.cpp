#include "kestrel/perception/voxel_filter.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <random>
#include <tuple>

using namespace kestrel::perception;

TEST(VoxelFilter, HandPlacedPointsGiveTheirMeansAndDropSparseVoxels) {
  VoxelFilter filter({0.1, 2});
  const std::vector<Eigen::Vector3f> points = {
      {0.01f, 0.01f, 0.01f}, {0.05f, 0.07f, 0.03f},  // voxel (0, 0, 0): mean (0.03, 0.04, 0.02)
      {0.15f, 0.01f, 0.01f},                         // voxel (1, 0, 0): alone, dropped
      {-0.01f, 0.02f, 0.09f}, {-0.09f, 0.08f, 0.01f}, {-0.05f, 0.05f, 0.05f},  // voxel (-1, 0, 0)
      {0.02f, 0.02f, 0.08f},                         // back in voxel (0, 0, 0)
  };
  std::vector<Eigen::Vector3f> out;
  std::vector<std::uint32_t> counts;
  std::vector<Eigen::Vector2f> z;
  filter.filter(points, &out, &counts, &z);
  ASSERT_EQ(out.size(), 2u);  // first-hit order: (0,0,0) then (-1,0,0)
  EXPECT_EQ(counts[0], 3u);
  EXPECT_NEAR((out[0] - Eigen::Vector3f(0.08f / 3, 0.10f / 3, 0.12f / 3)).norm(), 0.0f, 1e-6f);
  EXPECT_NEAR(z[0].x(), 0.01f, 1e-7f);
  EXPECT_NEAR(z[0].y(), 0.08f, 1e-7f);
  EXPECT_EQ(counts[1], 3u);
  EXPECT_NEAR((out[1] - Eigen::Vector3f(-0.05f, 0.05f, 0.05f)).norm(), 0.0f, 1e-6f);
}

TEST(VoxelFilter, AgreesWithAnOrderedMapOnRandomClouds) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> u(-3.0f, 3.0f);
  VoxelFilter filter({0.25, 3});
  for (int trial = 0; trial < 3; ++trial) {
    std::vector<Eigen::Vector3f> points(20000);
    for (auto& p : points) p = {u(rng), u(rng), 0.3f * u(rng)};
    std::map<std::tuple<int, int, int>, std::pair<Eigen::Vector3d, int>> slow;
    for (const auto& p : points) {
      auto key = std::make_tuple(int(std::floor(p.x() / 0.25)), int(std::floor(p.y() / 0.25)), int(std::floor(p.z() / 0.25)));
      auto& cell = slow[key];
      if (cell.second == 0) cell.first.setZero();
      cell.first += p.cast<double>();
      ++cell.second;
    }
    std::vector<Eigen::Vector3f> out;
    std::vector<std::uint32_t> counts;
    filter.filter(points, &out, &counts);
    std::size_t expected = 0;
    for (const auto& [key, cell] : slow) expected += cell.second >= 3;
    ASSERT_EQ(out.size(), expected);
    for (std::size_t i = 0; i < out.size(); ++i) {
      const Eigen::Vector3f& c = out[i];
      // Look the voxel up from its centroid: the mean lies inside the voxel.
      auto key = std::make_tuple(int(std::floor(c.x() / 0.25)), int(std::floor(c.y() / 0.25)), int(std::floor(c.z() / 0.25)));
      const auto& cell = slow.at(key);
      EXPECT_EQ(counts[i], static_cast<std::uint32_t>(cell.second));
      EXPECT_LT((c.cast<double>() - cell.first / cell.second).norm(), 1e-5);
    }
  }
}

TEST(VoxelFilter, RejectsNonsenseConfiguration) {
  EXPECT_THROW(VoxelFilter({0.0, 1}), std::invalid_argument);
  EXPECT_THROW(VoxelFilter({0.1, 0}), std::invalid_argument);
}
