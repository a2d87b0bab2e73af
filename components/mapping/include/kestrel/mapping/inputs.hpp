// What the map library takes, as plain structs mirroring the messages field for field, so the
// process converts trivially (no generated message code here):
//   Scan          <- kestrel_msgs/Scan         (cloud x, y, z FLOAT32 + class UINT8, sensor origin)
//   ObstacleList  <- kestrel_msgs/ObstacleArray
//   TrackedObstacle <- kestrel_msgs/Obstacle (ellipsoid = position/velocity/semi_axes + inflation,
//                      orientation), FootprintBox <- kestrel_msgs/ObstacleFootprint
// World frame ENU, metres, seconds.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "kestrel/common/ellipsoid.hpp"
#include "kestrel/common/footprint.hpp"

namespace kestrel::mapping {

// Same numbers as kestrel_msgs Scan_Constants / Obstacle_Constants.
enum class PointClass : std::uint8_t { kUnknown = 0, kStatic = 1, kDynamic = 2 };

struct Scan {
  std::uint32_t frame_index = 0;
  double stamp_s = 0.0;
  Eigen::Vector3d sensor_origin_m = Eigen::Vector3d::Zero();  // camera optical centre, world
  // Rays to points farther than this clear space up to max_range_m but mark nothing. > 0.
  double max_range_m = 0.0;
  std::vector<Eigen::Vector3f> points_m;  // world
  // Per point, or empty (all unknown). Every point is fused whatever its class (paper §III-C:
  // fuse first, then Re-Free confirmed dynamic obstacles).
  std::vector<PointClass> classes;
};

using kestrel::FootprintBox;  // kestrel/common/footprint.hpp, shared with perception

struct TrackedObstacle {
  std::uint32_t id = 0;
  PointClass classification = PointClass::kUnknown;
  bool class_final = false;
  bool lost = false;  // no cluster this frame: the ellipsoid is the filter's prediction
  // Current ellipsoid, inflation included (semi_axes = axes + inflation_m of the message).
  MovingEllipsoid ellipsoid;
  std::vector<FootprintBox> history;  // oldest first
};

struct ObstacleList {
  std::uint32_t frame_index = 0;
  double stamp_s = 0.0;
  std::vector<TrackedObstacle> obstacles;
};

}  // namespace kestrel::mapping
