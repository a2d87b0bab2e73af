// A tiny exact ray caster for the perception tests: a floor at z = 0, axis-aligned boxes
// and upright cylinders, rendered into a 16-bit millimetre depth image from a camera pose.
// Independent of the library's own geometry, so the tests check it against a second opinion.
#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Geometry>

#include "kestrel/common/camera.hpp"
#include "kestrel/perception/types.hpp"

namespace kestrel::perception::test {

struct Box {
  Eigen::Vector3d lo, hi;
};
struct Cylinder {
  Eigen::Vector2d center;
  double radius;
  double z_lo, z_hi;
};

struct Scene {
  bool floor = true;
  std::vector<Box> boxes;
  std::vector<Cylinder> cylinders;
  double max_range_m = 8.0;  // beyond: no return (0)

  // Depth (metres along the optical axis) of the first hit through pixel (u, v), or 0.
  double depth_at(const PinholeCamera& cam, const Eigen::Isometry3d& T_world_camera, double u, double v) const;
  std::vector<std::uint16_t> render(const PinholeCamera& cam, const Eigen::Isometry3d& T_world_camera) const;
};

// A view of a rendered image.
inline DepthImageView view_of(const std::vector<std::uint16_t>& pixels, const PinholeCamera& cam, double stamp_s) {
  return DepthImageView::dense(pixels, cam.width, cam.height, stamp_s);
}

// A camera on a level, forward-looking vehicle at `position` with heading yaw_rad.
Eigen::Isometry3d level_camera(const Eigen::Vector3d& position, double yaw_rad);

}  // namespace kestrel::perception::test
