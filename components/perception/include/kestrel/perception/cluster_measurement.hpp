// From a cluster's points to the centre and size the tracker measures (paper §III-A/C),
// corrected for what a depth camera cannot see:
//  - only the front of a body: the centroid of a round body's visible half lies (pi/4) R in
//    front of its axis when the pixels sample it evenly across its width (R from the lateral
//    spread: sqrt(3) sigma of an even spread, plus the voxel's own share voxel^2 / 12), so the
//    centre goes surface_offset_ratio * R behind the centroid along the horizontal view ray;
//  - the ground cut hides the feet: a cluster reaching down to the cut stands on the floor;
//  - a body cut off at a side of its silhouette — by the image border or by something nearer
//    in front of it (checked in the depth image just beyond the silhouette) — is wider than it
//    looks: that side is "blocked". With a track's size as prior, the centre is put one radius
//    in from the free edge (one half height down from a free top); without a free side the
//    measurement says little there, and its covariance says so.
// Method kCentroid is the plain mean of the points (the paper's baseline, and as far as the
// paper says its own method).
#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Geometry>

#include "kestrel/common/camera.hpp"
#include "kestrel/perception/types.hpp"

namespace kestrel::perception {

struct MeasurementConfig {
  enum class Method { kVisibilityAware, kCentroid };
  Method method = Method::kVisibilityAware;
  double surface_offset_ratio = 0.785;  // ~pi / 4: the visible half of a round body
  double floor_touch_margin_m = 0.1;  // above floor_z_m + ground_cut_m, still touching
  double occluder_margin_m = 0.25;    // a neighbour this much nearer hides the silhouette
  double noise_m = 0.05;              // sigma of a centre seen whole, per axis
  double reconstructed_noise_m = 0.1; // sigma along an axis placed from a free edge and a prior size
  double unobserved_noise_m = 1.0;    // sigma along an axis without a free edge
  double floor_z_m = 0.0;
  double ground_cut_m = 0.15;
  double voxel_size_m = 0.1;
};

// One cluster of the current frame as the tracker sees it.
struct ClusterMeasurement {
  Eigen::Vector3d center = Eigen::Vector3d::Zero();  // estimate without prior (association)
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Identity() * 0.0025;
  Eigen::Vector2d size = Eigen::Vector2d::Zero();    // horizontal radius, half height (m)
  FootprintBox footprint;                               // box of the cluster's points
  std::uint32_t point_count = 0;                     // filtered points (voxels)

  // What the estimate rests on, for re-estimating with a track's size.
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();   // count-weighted mean of the points
  Eigen::Vector2d ray = Eigen::Vector2d::UnitX();   // horizontal view direction through the mean
  double s_min = 0.0, s_max = 0.0;                  // lateral extremes about the mean, + = left of the ray
  double radius_seen = 0.0;                         // from the lateral spread
  double z_bottom = 0.0, z_top = 0.0;               // extent (z_bottom = floor when grounded)
  bool grounded = false;
  bool blocked_left = false, blocked_right = false, blocked_top = false, blocked_bottom = false;
  bool radius_valid = true, height_valid = true;    // the size seen is the size (nothing cut off)
  // Motion evidence from this frame's point votes (motion_voting.hpp), before the track is known:
  // points able to vote, and of them those voting dynamic (0 / 0 without a reference frame).
  std::uint32_t voters = 0, dynamic_votes = 0;
};

// The frame a cluster was seen in, for the silhouette checks.
struct ViewContext {
  const DepthImageView* depth = nullptr;
  const PinholeCamera* camera = nullptr;
  Eigen::Isometry3d T_camera_world = Eigen::Isometry3d::Identity();
};

// members: indices into the voxel arrays (centroids, counts, z_ranges as VoxelFilter gives
// them); sensor_origin: the camera centre in the world; view may be null (no silhouette checks).
ClusterMeasurement measure_cluster(const std::vector<Eigen::Vector3f>& centroids,
                                   const std::vector<std::uint32_t>& counts,
                                   const std::vector<Eigen::Vector2f>& z_ranges,
                                   const std::vector<std::uint32_t>& members, const Eigen::Vector3d& sensor_origin,
                                   double stamp_s, const MeasurementConfig& config, const ViewContext* view);

// Re-estimates centre and covariance with a prior size (radius, half height), e.g. a track's.
void estimate_center(const MeasurementConfig& config, const Eigen::Vector2d* prior_size, ClusterMeasurement* m);

}  // namespace kestrel::perception
