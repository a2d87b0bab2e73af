// Kestrel's hashed voxel grid and DBSCAN against PCL's VoxelGrid and EuclideanClusterExtraction
// on simulated D455 frames (kestrel_sim_world, stereo noise on) of the paper_table1 world, with
// the shipped projection, filter and cluster settings (config/perception.yaml).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "kestrel/common/config.hpp"
#include "kestrel/perception/depth_projection.hpp"
#include "kestrel/perception/perception_config.hpp"
#include "kestrel/sim/depth_camera.hpp"
#include "kestrel/sim/world.hpp"
#include "pcl_agreement_checks.hpp"

using namespace kestrel;
using namespace kestrel::perception;

namespace {

PerceptionConfig shipped_config() {
  Config file = Config::from_file(std::string(KESTREL_SOURCE_DIR) + "/config/perception.yaml");
  PerceptionConfig c = load_perception_config(file);
  file.finish();
  return c;
}

Eigen::Isometry3d body_at(const Eigen::Vector3d& position, double yaw) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  T.translation() = position;
  return T;
}

}  // namespace

// A full turn on the spot (8 headings), 1.2 m up, at the scenario's start, its goal and every
// free point 4 m apart on the line between them; the walkers move 0.5 s between frames.
TEST(PclReferenceSim, VoxelGridAndClustersAgreeOnSimulatedD455Frames) {
  const PerceptionConfig config = shipped_config();
  const sim::World world = sim::load_world("paper_table1", 1);
  sim::DepthCameraConfig camera_config =
      sim::DepthCameraConfig::load(std::string(KESTREL_SOURCE_DIR) + "/config/sim.yaml");
  camera_config.noise.enabled = true;
  const sim::DepthCamera camera(world, camera_config);

  double max_centroid_diff = 0.0, ari_sum = 0.0, ari_min = 1.0;
  int frames = 0, dbscan_clusters = 0, euclidean_clusters = 0, identical = 0;
  std::size_t voxels_total = 0;
  std::vector<Eigen::Vector3d> sites;
  const Eigen::Vector3d along = world.goal() - world.start();
  for (double s = 0.0; s < along.norm(); s += 4.0) {
    const Eigen::Vector3d p = world.start() + along.normalized() * s;
    sim::Aabb room;
    room.extend(Eigen::Vector3d(p.x() - 0.5, p.y() - 0.5, 0.7));
    room.extend(Eigen::Vector3d(p.x() + 0.5, p.y() + 0.5, 1.7));
    if (!world.static_occupied_box(room)) sites.push_back(p);
  }
  sites.push_back(world.goal());
  for (const Eigen::Vector3d& site : sites) {
    for (int k = 0; k < 8; ++k) {
      const double t = 0.5 * frames;
      const Eigen::Isometry3d T_world_body = body_at({site.x(), site.y(), 1.2}, k * M_PI / 4);
      sim::DepthFrame frame;
      camera.render_from_body(T_world_body, t, &frame);
      const DepthImageView view = DepthImageView::dense(frame.depth_mm, frame.width, frame.height, t);
      std::vector<Eigen::Vector3f> raw, voxels;
      project_depth(view, camera_config.intrinsics, T_world_body * camera_config.T_body_camera, config.projection,
                    &raw);
      SCOPED_TRACE(::testing::Message() << "frame " << frames << " (" << raw.size() << " points)");
      max_centroid_diff = std::max(max_centroid_diff, test::expect_voxels_agree(raw, config.filter));

      VoxelFilter filter(config.filter);
      std::vector<std::uint32_t> counts;
      filter.filter(raw, &voxels, &counts);
      voxels_total += voxels.size();
      const test::ClusterComparison r =
          test::expect_clusters_agree(voxels, config.cluster.eps_m, config.cluster.min_points);
      dbscan_clusters += r.dbscan_clusters;
      euclidean_clusters += r.euclidean_clusters;
      identical += r.identical;
      ari_sum += r.ari;
      ari_min = std::min(ari_min, r.ari);
      ++frames;
    }
  }
  EXPECT_GE(frames, 40);
  EXPECT_GT(voxels_total, static_cast<std::size_t>(frames) * 100u) << "the frames saw almost nothing: not a test";
  // Each centroid was checked against its float summation bound above; the largest difference
  // is a few float ulps at the world's coordinates (up to 40 m: ulp 3.8e-6 m).
  // Reported, not asserted beyond the containment above: DBSCAN and Euclidean clustering with a
  // minimum size are different algorithms (README, "PCL").
  std::printf(
      "%d frames, %zu voxels: largest |Kestrel - PCL| centroid coordinate %.3g m; clusters DBSCAN %d, "
      "Euclidean (min size %d) %d, identical %d; ARI mean %.6f, lowest %.6f\n",
      frames, voxels_total, max_centroid_diff, dbscan_clusters, config.cluster.min_points, euclidean_clusters,
      identical, ari_sum / frames, ari_min);
  RecordProperty("max_centroid_diff_m", std::to_string(max_centroid_diff));
  RecordProperty("mean_ari", std::to_string(ari_sum / frames));
}
