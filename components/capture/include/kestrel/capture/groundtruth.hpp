// A dataset's ground-truth trajectory turned into vehicle odometry, so that perception (paper
// §III), which looks up T_world_body at each depth stamp and applies its own T_body_camera,
// sees the recorded camera where the dataset says it was.
//
// TUM/Bonn poses are T_dataset_tracked: the tracked frame in the motion-capture frame. For TUM
// the tracked frame is the colour camera's optical frame (z forward, x right, y down), to which
// the depth images are registered, so T_tracked_camera = I. Each pose becomes
//     T_world_body = T_world_dataset * T_dataset_tracked * T_tracked_camera * T_body_camera^-1
// with T_body_camera the mounting perception is configured with (config/perception.yaml,
// camera.translation_m / rpy_rad: give the same numbers here) and T_world_dataset either
//   - identity ("dataset"): Kestrel's world is the motion-capture frame as it is, or
//   - "first_body": the world is the body frame of the first pose, lifted by first_body_height_m,
//     so the sequence starts at (0, 0, h) facing +x; z is up only as far as the camera was level
//     then (the motion-capture frames of TUM and Bonn are not gravity-aligned in general).
// The twist is by central differences (one-sided at the ends) of neighbouring poses: linear
// velocity and angular velocity (from the relative rotation) in the body frame.
#pragma once

#include <vector>

#include <Eigen/Geometry>

#include "kestrel/capture/depth_frame.hpp"
#include "kestrel/capture/tum_dataset.hpp"

namespace kestrel::capture {

enum class GroundtruthWorld { kDataset, kFirstBody };

struct GroundtruthConfig {
  Eigen::Isometry3d T_body_camera = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d T_tracked_camera = Eigen::Isometry3d::Identity();
  GroundtruthWorld world = GroundtruthWorld::kDataset;
  double first_body_height_m = 0.0;  // first_body only
};

// Poses in stamp order (as read_tum_trajectory returns them); the result has one sample each.
std::vector<PoseSample> groundtruth_to_odometry(const std::vector<TumPose>& poses, const GroundtruthConfig& config);

}  // namespace kestrel::capture
