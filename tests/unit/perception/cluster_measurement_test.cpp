// The centre and size a cluster gives the tracker, on rendered scenes with known answers.
#include "kestrel/perception/cluster_measurement.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "kestrel/perception/dbscan.hpp"
#include "kestrel/perception/depth_projection.hpp"
#include "kestrel/perception/voxel_filter.hpp"
#include "synthetic_scene.hpp"

using namespace kestrel::perception;
using kestrel::PinholeCamera;

namespace {

const PinholeCamera kCam = PinholeCamera::d455_848x480();

struct Seen {
  std::vector<std::uint16_t> pixels;
  std::vector<Eigen::Vector3f> voxels;
  std::vector<std::uint32_t> counts;
  std::vector<Eigen::Vector2f> z;
  Eigen::Isometry3d T;
};

Seen look(const test::Scene& scene, const Eigen::Isometry3d& T) {
  Seen s;
  s.T = T;
  s.pixels = scene.render(kCam, T);
  std::vector<Eigen::Vector3f> raw;
  project_depth(test::view_of(s.pixels, kCam, 0.0), kCam, T, ProjectionConfig{}, &raw);
  VoxelFilter({0.1, 2}).filter(raw, &s.voxels, &s.counts, &s.z);
  return s;
}

// The measurement of the voxels within `radius` (horizontally) of xy.
ClusterMeasurement measure_near(const Seen& s, const Eigen::Vector2d& xy, double radius, const MeasurementConfig& config) {
  std::vector<std::uint32_t> members;
  for (std::uint32_t i = 0; i < s.voxels.size(); ++i)
    if ((s.voxels[i].head<2>().cast<double>() - xy).norm() < radius) members.push_back(i);
  const DepthImageView view = test::view_of(s.pixels, kCam, 0.0);
  ViewContext context{&view, &kCam, s.T.inverse()};
  return measure_cluster(s.voxels, s.counts, s.z, members, s.T.translation(), 0.0, config, &context);
}

}  // namespace

TEST(ClusterMeasurement, AWholeCylinderIsCentredOnItsAxisNotOnItsVisibleFront) {
  // A 0.3 m radius, 1.7 m tall walker 4 m ahead. The centroid of its visible front lies
  // (pi / 4) 0.3 = 0.24 m in front of the axis; the measured centre is on the axis.
  test::Scene scene;
  scene.cylinders.push_back({{4.0, 0.5}, 0.3, 0.0, 1.7});
  const Seen s = look(scene, test::level_camera({0, 0, 1.2}, 0.0));
  MeasurementConfig config;
  const ClusterMeasurement m = measure_near(s, {4.0, 0.5}, 0.6, config);
  EXPECT_FALSE(m.blocked_left || m.blocked_right || m.blocked_top || m.blocked_bottom);
  EXPECT_TRUE(m.grounded);
  EXPECT_LT((m.center.head<2>() - Eigen::Vector2d(4.0, 0.5)).norm(), 0.03);
  EXPECT_NEAR(m.center.z(), 0.85, 0.03);  // half its height: the cut-off feet are restored
  EXPECT_NEAR(m.size.x(), 0.3, 0.03);
  EXPECT_NEAR(m.size.y(), 0.85, 0.03);
  // The baseline's plain centroid, for contrast.
  config.method = MeasurementConfig::Method::kCentroid;
  const ClusterMeasurement c = measure_near(s, {4.0, 0.5}, 0.6, config);
  const double along_ray = (Eigen::Vector2d(4.0, 0.5) - c.center.head<2>()).dot(Eigen::Vector2d(4.0, 0.5).normalized());
  EXPECT_NEAR(along_ray, M_PI / 4 * 0.3, 0.04);
}

TEST(ClusterMeasurement, ASideHiddenByANearerBoxIsBlockedAndThePriorPlacesTheCentre) {
  // A box 1.5 m in front hides the walker's left half (+y is left of a camera looking along +x).
  test::Scene scene;
  scene.cylinders.push_back({{4.0, 0.0}, 0.3, 0.0, 1.7});
  scene.boxes.push_back({{2.4, 0.03, 0.0}, {2.6, 1.0, 2.5}});
  const Seen s = look(scene, test::level_camera({0, 0, 1.2}, 0.0));
  MeasurementConfig config;
  ClusterMeasurement m = measure_near(s, {4.0, 0.0}, 0.6, config);
  EXPECT_TRUE(m.blocked_left);
  EXPECT_FALSE(m.blocked_right);
  EXPECT_FALSE(m.radius_valid);
  // Without a prior the lateral position is not trusted.
  const Eigen::Vector3d lateral(0, 1, 0);
  EXPECT_GE(lateral.dot(m.covariance * lateral), config.unobserved_noise_m * config.unobserved_noise_m - 1e-9);
  // With the track's size, the free right edge puts the centre back on the axis.
  const Eigen::Vector2d prior(0.3, 0.85);
  estimate_center(config, &prior, &m);
  EXPECT_LT((m.center.head<2>() - Eigen::Vector2d(4.0, 0.0)).norm(), 0.06);
  EXPECT_NEAR(lateral.dot(m.covariance * lateral), config.reconstructed_noise_m * config.reconstructed_noise_m, 1e-9);
}

TEST(ClusterMeasurement, TheImageBorderBlocksTheSideItCuts) {
  // A walker at the right edge of the view (bearing about -43 degrees), partly outside it.
  test::Scene scene;
  scene.cylinders.push_back({{3.0, -2.9}, 0.3, 0.0, 1.7});
  const Seen s = look(scene, test::level_camera({0, 0, 1.2}, 0.0));
  const ClusterMeasurement m = measure_near(s, {3.0, -2.9}, 0.7, MeasurementConfig{});
  EXPECT_TRUE(m.blocked_right);  // right of the ray = the image's right border
  EXPECT_FALSE(m.blocked_left);
}

TEST(ClusterMeasurement, ATopAboveTheImageIsBlockedAndTheFloorStillAnchorsTheHeight) {
  // A camera 0.6 m up, 1.5 m from the walker's front: the head (1.2 m above the camera,
  // 39 degrees up) is above the image (half-angle 29 degrees), the feet are in it.
  test::Scene scene;
  scene.cylinders.push_back({{1.75, 0.0}, 0.25, 0.0, 1.8});
  const Seen s = look(scene, test::level_camera({0, 0, 0.6}, 0.0));
  ClusterMeasurement m = measure_near(s, {1.75, 0.0}, 0.5, MeasurementConfig{});
  EXPECT_TRUE(m.grounded);
  EXPECT_TRUE(m.blocked_top);
  EXPECT_FALSE(m.height_valid);
  const Eigen::Vector2d prior(0.25, 0.9);
  estimate_center(MeasurementConfig{}, &prior, &m);
  EXPECT_NEAR(m.center.z(), 0.9, 0.02);  // floor + the prior half height
}
