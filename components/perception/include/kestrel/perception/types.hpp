// The data the perception library takes and gives (paper §III). Plain structs; the process
// converts them to and from ROS-shaped messages field for field:
//   DepthImageView  <- sensor_msgs/Image 16UC1 (millimetres, 0 = no return)
//   Scan            -> kestrel_msgs/Scan        (cloud x, y, z FLOAT32 + class UINT8)
//   Obstacle        -> kestrel_msgs/Obstacle, ObstacleFootprint -> kestrel_msgs/ObstacleFootprint
//   ObstacleArray   -> kestrel_msgs/ObstacleArray
// World frame ENU, metres, seconds (stamps are seconds of the system clock).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "kestrel/common/ellipsoid.hpp"
#include "kestrel/common/footprint.hpp"

namespace kestrel::perception {

// Same numbers as kestrel_msgs Scan_Constants / Obstacle_Constants.
enum class PointClass : std::uint8_t { kUnknown = 0, kStatic = 1, kDynamic = 2 };

const char* to_string(PointClass c);

// A 16-bit depth image in host byte order. A view: it does not own the pixels, which must
// stay valid for the call it is passed to. size_bytes is what the buffer really holds, so a
// header that lies about its size is caught instead of read past.
struct DepthImageView {
  double stamp_s = 0.0;
  int width = 0;
  int height = 0;
  std::size_t step_bytes = 0;  // bytes per row (>= 2 * width)
  const std::uint16_t* data = nullptr;
  std::size_t size_bytes = 0;

  // A view of a dense row-major image of width x height pixels (rows not padded), e.g. a
  // rendered or decoded frame.
  static DepthImageView dense(const std::vector<std::uint16_t>& pixels, int width, int height, double stamp_s) {
    DepthImageView v;
    v.stamp_s = stamp_s;
    v.width = width;
    v.height = height;
    v.step_bytes = 2 * static_cast<std::size_t>(width);
    v.data = pixels.data();
    v.size_bytes = 2 * pixels.size();
    return v;
  }

  std::uint16_t at(int u, int v) const {
    return *reinterpret_cast<const std::uint16_t*>(reinterpret_cast<const std::uint8_t*>(data) +
                                                   static_cast<std::size_t>(v) * step_bytes +
                                                   2 * static_cast<std::size_t>(u));
  }
};

using kestrel::FootprintBox;  // kestrel/common/footprint.hpp, shared with the map server

// One tracked obstacle as a moving ellipsoid (paper §III-C).
struct Obstacle {
  std::uint32_t id = 0;
  PointClass classification = PointClass::kUnknown;
  bool class_final = false;
  bool lost = false;  // no cluster this frame: position is the filter's propagation
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // ellipsoid centre at the frame's stamp
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
  Eigen::Vector3d semi_axes = Eigen::Vector3d::Zero();  // from the cluster's extent, without inflation
  double inflation_m = 0.0;                             // r: the ellipsoid is semi_axes + r
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();  // world <- ellipsoid axes
  Eigen::Matrix3d position_covariance = Eigen::Matrix3d::Zero();
  Eigen::Matrix3d velocity_covariance = Eigen::Matrix3d::Zero();
  double age_s = 0.0;
  std::uint32_t point_count = 0;   // filtered points of this frame's cluster (0 when lost)
  std::vector<FootprintBox> history;  // oldest first; the map server Re-Frees these boxes

  // The planner's view: semi-axes inflated by r, stamped at `stamp_s`.
  MovingEllipsoid ellipsoid(double stamp_s) const;
};

struct ObstacleArray {
  double stamp_s = 0.0;
  std::uint32_t frame_index = 0;
  std::vector<Obstacle> obstacles;
};

// Every filtered point of one frame in the world frame with its class, and the camera's
// optical centre, where every ray starts.
struct Scan {
  double stamp_s = 0.0;
  std::uint32_t frame_index = 0;
  Eigen::Vector3d sensor_origin = Eigen::Vector3d::Zero();
  float max_range_m = 0.0f;
  std::vector<Eigen::Vector3f> points;
  std::vector<PointClass> classes;  // one per point
};

}  // namespace kestrel::perception
