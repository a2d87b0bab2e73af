#include "kestrel/capture/groundtruth.hpp"

#include <Eigen/Geometry>

#include "kestrel/common/camera.hpp"

namespace kestrel::capture {
namespace {

double seconds_between(int64_t a_ns, int64_t b_ns) { return 1e-9 * static_cast<double>(b_ns - a_ns); }

}  // namespace

Eigen::Isometry3d camera_mount_transform(const std::vector<double>& t, const std::vector<double>& rpy) {
  return camera_extrinsic(Eigen::Vector3d(t[0], t[1], t[2]), rpy[0], rpy[1], rpy[2]);
}

Eigen::Isometry3d rigid_transform(const std::vector<double>& t, const std::vector<double>& q_xyzw) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::Quaterniond(q_xyzw[3], q_xyzw[0], q_xyzw[1], q_xyzw[2]).normalized().toRotationMatrix();
  T.translation() = Eigen::Vector3d(t[0], t[1], t[2]);
  return T;
}

std::vector<PoseSample> groundtruth_to_odometry(const std::vector<TumPose>& poses, const GroundtruthConfig& c) {
  std::vector<PoseSample> out;
  if (poses.empty()) return out;
  const Eigen::Isometry3d T_tracked_body = c.T_tracked_camera * c.T_body_camera.inverse();
  Eigen::Isometry3d T_world_dataset = Eigen::Isometry3d::Identity();
  if (c.world == GroundtruthWorld::kFirstBody) {
    const Eigen::Isometry3d T_dataset_body0 = poses.front().T_dataset_tracked * T_tracked_body;
    T_world_dataset = Eigen::Translation3d(0.0, 0.0, c.first_body_height_m) * T_dataset_body0.inverse();
  }
  std::vector<Eigen::Isometry3d> T_world_body(poses.size());
  for (std::size_t i = 0; i < poses.size(); ++i) {
    T_world_body[i] = T_world_dataset * poses[i].T_dataset_tracked * T_tracked_body;
  }
  out.resize(poses.size());
  for (std::size_t i = 0; i < poses.size(); ++i) {
    PoseSample& s = out[i];
    s.stamp_ns = poses[i].stamp_ns;
    s.position_m = T_world_body[i].translation();
    s.q_world_body = Eigen::Quaterniond(T_world_body[i].linear()).normalized();
    if (poses.size() < 2) continue;
    const std::size_t a = i == 0 ? 0 : i - 1;
    const std::size_t b = i + 1 == poses.size() ? i : i + 1;
    const double dt = seconds_between(poses[a].stamp_ns, poses[b].stamp_ns);
    const Eigen::Matrix3d R = T_world_body[i].linear();
    const Eigen::Vector3d v_world = (T_world_body[b].translation() - T_world_body[a].translation()) / dt;
    s.velocity_body_mps = R.transpose() * v_world;
    // R_b = R_a * exp([w_a]x dt): the rotation from a to b seen in a's body frame; i's frame is
    // between the two, the difference is second order in the rotation over dt.
    const Eigen::AngleAxisd delta(T_world_body[a].linear().transpose() * T_world_body[b].linear());
    s.angular_velocity_body_radps = delta.axis() * delta.angle() / dt;
  }
  return out;
}

}  // namespace kestrel::capture
