// Depth image -> points in the world frame (paper §III, first step).
//
// Every pixel_stride-th pixel in both directions is back-projected with the pinhole model
// (pixel (i, j) is the ray through u = i, v = j: integer coordinates are pixel centres, as
// in ROS's CameraInfo), kept when its depth lies in [min_depth_m, max_depth_m], moved into
// the world with T_world_camera, and dropped as ground when it lies below
// floor_z_m + ground_cut_m (the floor must be neither clustered nor voted dynamic).
//
// The same pass measures how rough the image is — the share of neighbouring samples whose
// depths jump by more than max(jump_min_mm, jump_ratio * depth) — so the caller can reject a
// frame of garbage (random depth is rough almost everywhere; a real scene is smooth almost
// everywhere) without a second pass over 400 000 pixels.
#pragma once

#include <cstddef>
#include <vector>

#include <Eigen/Geometry>

#include "kestrel/common/camera.hpp"
#include "kestrel/perception/types.hpp"

namespace kestrel::perception {

struct ProjectionConfig {
  int pixel_stride = 2;       // sample every n-th pixel in u and v (1 = all)
  double min_depth_m = 0.3;   // along the optical axis
  double max_depth_m = 5.0;
  double floor_z_m = 0.0;     // world height of the floor
  double ground_cut_m = 0.15; // points lower than floor_z_m + this are ground
  int jump_min_mm = 100;      // roughness: neighbours jumping more than max(this, ratio * depth)
  double jump_ratio = 0.1;
};

struct ProjectionStats {
  std::size_t sampled = 0;       // pixels looked at
  std::size_t no_return = 0;     // depth 0
  std::size_t out_of_range = 0;  // nonzero but outside [min, max]
  std::size_t ground = 0;
  std::size_t kept = 0;          // points appended
  std::size_t neighbour_pairs = 0;  // horizontally adjacent samples both with a return
  std::size_t rough_pairs = 0;      // of those, depth jumps

  double rough_fraction() const {
    return neighbour_pairs == 0 ? 0.0 : static_cast<double>(rough_pairs) / neighbour_pairs;
  }
};

// Appends to *points_world (cleared first). The image must already be checked against the
// camera (same width and height, enough bytes); the caller owns that check.
ProjectionStats project_depth(const DepthImageView& depth, const PinholeCamera& camera,
                              const Eigen::Isometry3d& T_world_camera, const ProjectionConfig& config,
                              std::vector<Eigen::Vector3f>* points_world);

}  // namespace kestrel::perception
