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

// T_body_camera for a camera at translation_m (3 numbers) with roll, pitch, yaw rpy_rad (3
// numbers) of its forward axis from the body's: common/camera.hpp's camera_extrinsic, as
// config/perception.yaml's camera.translation_m / rpy_rad give it.
Eigen::Isometry3d camera_mount_transform(const std::vector<double>& translation_m,
                                         const std::vector<double>& rpy_rad);
// A rigid transform from a translation (3 numbers) and a quaternion (x, y, z, w; normalised here).
Eigen::Isometry3d rigid_transform(const std::vector<double>& translation_m,
                                  const std::vector<double>& quaternion_xyzw);

struct GroundtruthConfig {
  // The mounting of config/perception.yaml's default camera: 0.1 m ahead of the body origin,
  // looking forward. T_body_camera is computed from the two lists (here and when loading); a
  // caller that knows the transform may set it directly.
  std::vector<double> camera_mount_translation_m = {0.1, 0.0, 0.0};
  std::vector<double> camera_mount_rpy_rad = {0.0, 0.0, 0.0};
  Eigen::Isometry3d T_body_camera = camera_mount_transform(camera_mount_translation_m, camera_mount_rpy_rad);
  // TUM tracks the camera itself: identity. Computed from the two lists in the same way.
  std::vector<double> tracked_to_camera_translation_m = {0.0, 0.0, 0.0};
  std::vector<double> tracked_to_camera_quaternion_xyzw = {0.0, 0.0, 0.0, 1.0};
  Eigen::Isometry3d T_tracked_camera =
      rigid_transform(tracked_to_camera_translation_m, tracked_to_camera_quaternion_xyzw);
  GroundtruthWorld world = GroundtruthWorld::kDataset;
  double first_body_height_m = 0.0;  // first_body only
};

// Poses in stamp order (as read_tum_trajectory returns them); the result has one sample each.
std::vector<PoseSample> groundtruth_to_odometry(const std::vector<TumPose>& poses, const GroundtruthConfig& config);

}  // namespace kestrel::capture
