// A pinhole depth camera in the optical frame (z forward, x right, y down; DESIGN.md §4)
// and its mounting on the vehicle.
#pragma once

#include <Eigen/Geometry>

namespace kestrel {

struct PinholeCamera {
  int width = 848;
  int height = 480;
  double fx = 426.0;  // px
  double fy = 426.0;  // px
  double cx = 424.0;  // px
  double cy = 240.0;  // px

  // The D455's depth stream at 848x480 (about 87 x 58 degrees).
  static PinholeCamera d455_848x480();

  // Pixel coordinates of a point in the optical frame; false if behind the camera.
  bool project(const Eigen::Vector3d& p_camera, double* u, double* v) const;
  // The point at depth z (metres along the optical axis) through pixel centre (u, v).
  Eigen::Vector3d back_project(double u, double v, double z) const;
  // The ray through pixel (u, v) scaled so its z component is 1.
  Eigen::Vector3d ray(double u, double v) const { return {(u - cx) / fx, (v - cy) / fy, 1.0}; }
  bool inside(double u, double v) const { return u >= 0.0 && v >= 0.0 && u < width && v < height; }
  double horizontal_fov_rad() const;
  double vertical_fov_rad() const;
};

// The rotation from the optical frame to a forward-looking camera body (x forward, y left, z up).
Eigen::Matrix3d R_body_optical();

// T_body_camera (camera = optical frame) for a camera mounted at translation_m in the
// vehicle body frame (FLU), its own forward axis turned by roll, pitch and yaw (rad, about
// the body's x, y, z) from the vehicle's.
Eigen::Isometry3d camera_extrinsic(const Eigen::Vector3d& translation_m, double roll_rad, double pitch_rad,
                                   double yaw_rad);

}  // namespace kestrel
