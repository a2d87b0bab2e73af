// Where a tracked obstacle's cluster was at one past frame: an axis-aligned box in the world
// frame. Perception keeps a second of these per track and sends them with each obstacle
// (kestrel_msgs/ObstacleFootprint); the map server Re-Frees the cells they cover.
#pragma once

#include <Eigen/Core>

namespace kestrel {

struct FootprintBox {
  double stamp_s = 0.0;
  Eigen::Vector3d center_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d half_extent_m = Eigen::Vector3d::Zero();
};

}  // namespace kestrel
