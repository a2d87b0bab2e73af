#include "kestrel/common/camera.hpp"

#include <cmath>

namespace kestrel {

PinholeCamera PinholeCamera::d455_848x480() { return PinholeCamera{}; }

bool PinholeCamera::project(const Eigen::Vector3d& p, double* u, double* v) const {
  if (p.z() <= 1e-9) return false;
  *u = fx * p.x() / p.z() + cx;
  *v = fy * p.y() / p.z() + cy;
  return true;
}

Eigen::Vector3d PinholeCamera::back_project(double u, double v, double z) const { return ray(u, v) * z; }

double PinholeCamera::horizontal_fov_rad() const {
  return std::atan(cx / fx) + std::atan((width - cx) / fx);
}

double PinholeCamera::vertical_fov_rad() const {
  return std::atan(cy / fy) + std::atan((height - cy) / fy);
}

Eigen::Matrix3d R_body_optical() {
  // Columns are the optical axes expressed in the body frame:
  // optical x (right) = -y_body, optical y (down) = -z_body, optical z (forward) = +x_body.
  Eigen::Matrix3d R;
  R << 0, 0, 1,
      -1, 0, 0,
      0, -1, 0;
  return R;
}

Eigen::Isometry3d camera_extrinsic(const Eigen::Vector3d& t, double roll, double pitch, double yaw) {
  Eigen::Matrix3d R_body_mount = (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
                                  Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
                                  Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
                                     .toRotationMatrix();
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = R_body_mount * R_body_optical();
  T.translation() = t;
  return T;
}

}  // namespace kestrel
