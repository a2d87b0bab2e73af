#include "kestrel/capture/depth_frame.hpp"

namespace kestrel::capture {

bool CameraModel::operator==(const CameraModel& o) const {
  const PinholeCamera& a = pinhole;
  const PinholeCamera& b = o.pinhole;
  return a.width == b.width && a.height == b.height && a.fx == b.fx && a.fy == b.fy && a.cx == b.cx && a.cy == b.cy &&
         distortion_model == o.distortion_model && distortion == o.distortion;
}

Eigen::Isometry3d PoseSample::T_world_body() const {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = q_world_body.normalized().toRotationMatrix();
  T.translation() = position_m;
  return T;
}

}  // namespace kestrel::capture
