#include "kestrel/perception/depth_projection.hpp"

#include <gtest/gtest.h>

#include <random>

#include "synthetic_scene.hpp"

using namespace kestrel::perception;
using kestrel::PinholeCamera;

namespace {

std::vector<std::uint16_t> constant_image(const PinholeCamera& cam, std::uint16_t mm) {
  return std::vector<std::uint16_t>(static_cast<std::size_t>(cam.width) * cam.height, mm);
}

}  // namespace

TEST(DepthProjection, FrontoParallelWallLandsOnItsPlaneWithHandCountedPoints) {
  // A level camera 1 m above the floor at the origin, looking along +x at a wall 3 m away.
  const PinholeCamera cam = PinholeCamera::d455_848x480();
  const auto pixels = constant_image(cam, 3000);
  const Eigen::Isometry3d T = test::level_camera({0, 0, 1.0}, 0.0);
  ProjectionConfig config;
  config.pixel_stride = 2;
  config.ground_cut_m = 0.15;
  std::vector<Eigen::Vector3f> points;
  const ProjectionStats stats = project_depth(test::view_of(pixels, cam, 0.0), cam, T, config, &points);

  // Rows v = 0, 2, ..., 478; the wall point of row v is at z = 1 - 3 (v - 240) / 426, ground
  // below 0.15 m: v - 240 > 0.85 * 426 / 3 = 120.7, so rows 362 .. 478 (59 rows) are ground.
  EXPECT_EQ(stats.sampled, 424u * 240u);
  EXPECT_EQ(stats.ground, 424u * 59u);
  EXPECT_EQ(stats.kept, 424u * (240u - 59u));
  EXPECT_EQ(stats.rough_pairs, 0u);
  for (const auto& p : points) {
    EXPECT_NEAR(p.x(), 3.0f, 1e-5f);  // optical z became world x
    EXPECT_GE(p.z(), 0.15f);
  }
  // The sample at pixel (0, 0) is at the image's top left: world y = +3 * 424 / 426 (left).
  EXPECT_NEAR(points.front().y(), 3.0 * 424.0 / 426.0, 1e-5);
  EXPECT_NEAR(points.front().z(), 1.0 + 3.0 * 240.0 / 426.0, 1e-5);
}

TEST(DepthProjection, TiltedFloorPlaneBackProjectsOntoZEqualsZero) {
  // A camera 1.2 m up pitched 30 degrees down sees only floor (and sky); keep the ground.
  const PinholeCamera cam = PinholeCamera::d455_848x480();
  Eigen::Isometry3d T_world_body = Eigen::Isometry3d::Identity();
  T_world_body.translation() = Eigen::Vector3d(1, 2, 1.2);
  const Eigen::Isometry3d T = T_world_body * kestrel::camera_extrinsic(Eigen::Vector3d::Zero(), 0, M_PI / 6, 0);
  test::Scene scene;
  scene.max_range_m = 100.0;
  const auto pixels = scene.render(cam, T);
  ProjectionConfig config;
  config.pixel_stride = 3;
  config.max_depth_m = 60.0;
  config.ground_cut_m = -10.0;  // nothing is ground
  std::vector<Eigen::Vector3f> points;
  const ProjectionStats stats = project_depth(test::view_of(pixels, cam, 0.0), cam, T, config, &points);
  ASSERT_GT(points.size(), 10000u);
  for (const auto& p : points) {
    // Depth is quantised to 1 mm; along a ray hitting the floor that moves z by < 1 mm.
    EXPECT_NEAR(p.z(), 0.0f, 1.5e-3f);
  }
  EXPECT_EQ(stats.kept + stats.no_return + stats.out_of_range, stats.sampled);
}

TEST(DepthProjection, RangeLimitsAndStrideCountExactly) {
  // Depth grows along each row: pixel u has u * 10 mm. Kept: 300 <= 10 u <= 5000, u even.
  PinholeCamera cam = PinholeCamera::d455_848x480();
  std::vector<std::uint16_t> pixels(static_cast<std::size_t>(cam.width) * cam.height);
  for (int v = 0; v < cam.height; ++v)
    for (int u = 0; u < cam.width; ++u) pixels[v * cam.width + u] = static_cast<std::uint16_t>(10 * u);
  ProjectionConfig config;
  config.pixel_stride = 2;
  config.ground_cut_m = -100.0;
  std::vector<Eigen::Vector3f> points;
  const auto stats = project_depth(test::view_of(pixels, cam, 0.0), cam, test::level_camera({0, 0, 50}, 0), config,
                                   &points);
  // Even u in [30, 500]: 236 per row; u = 0 gives 0 mm (no return); the rest out of range.
  EXPECT_EQ(stats.kept, 236u * 240u);
  EXPECT_EQ(stats.no_return, 240u);
  EXPECT_EQ(stats.out_of_range, (424u - 236u - 1u) * 240u);
}

TEST(DepthProjection, RandomDepthIsRoughAndASceneIsSmooth) {
  const PinholeCamera cam = PinholeCamera::d455_848x480();
  std::vector<std::uint16_t> noise(static_cast<std::size_t>(cam.width) * cam.height);
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> any(1, 65535);
  for (auto& d : noise) d = static_cast<std::uint16_t>(any(rng));
  ProjectionConfig config;
  std::vector<Eigen::Vector3f> points;
  const auto rough = project_depth(test::view_of(noise, cam, 0.0), cam, test::level_camera({0, 0, 1}, 0), config, &points);
  EXPECT_GT(rough.rough_fraction(), 0.8);

  test::Scene scene;
  scene.boxes.push_back({{3, -1, 0}, {4, 1, 1.5}});
  scene.cylinders.push_back({{2.5, 1.2}, 0.25, 0.0, 1.8});
  const Eigen::Isometry3d T = test::level_camera({0, 0, 1.2}, 0.1);
  const auto pixels = scene.render(cam, T);
  const auto smooth = project_depth(test::view_of(pixels, cam, 0.0), cam, T, config, &points);
  EXPECT_LT(smooth.rough_fraction(), 0.05);
}
