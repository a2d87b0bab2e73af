// A track's motion filter: an interacting multiple model (IMM, Blom & Bar-Shalom 1988) of two
// constant-velocity Kalman filters — the paper's conservative one (§III-A) and a manoeuvre
// one with much larger horizontal acceleration noise — mixed by Markov switching.
//
// Why: a walker who turns, stops or bounces off a wall changes velocity at once; the
// conservative filter alone takes about a second to follow (its velocity error then dominates
// the mean), a nervous one alone chases centroid jitter. The IMM keeps the conservative
// estimate while the motion is steady and hands over to the manoeuvre model within a few frames
// of a change, by how well each predicted the measurements. With manoeuvre_accel_mps2 = 0 it is
// exactly the single conservative filter. Not thread safe; copyable.
#pragma once

#include <Eigen/Core>

#include "kestrel/perception/kalman.hpp"

namespace kestrel::perception {

class ManoeuvreFilter {
 public:
  ManoeuvreFilter(const KalmanConfig& config, const Eigen::Vector3d& position,
                  const Eigen::Matrix3d& position_covariance, double stamp_s);

  void predict(double stamp_s);  // mixes the models, then propagates each
  void update(const Eigen::Vector3d& measured_position, const Eigen::Matrix3d& measurement_covariance);
  void limit_horizontal_speed(double max_mps);

  // The combined estimate.
  Eigen::Vector3d position() const { return x_.head<3>(); }
  Eigen::Vector3d velocity() const { return x_.tail<3>(); }
  Eigen::Vector3d position_at(double stamp_s) const { return position() + (stamp_s - stamp_s_) * velocity(); }
  Eigen::Matrix3d position_covariance() const { return P_.topLeftCorner<3, 3>(); }
  Eigen::Matrix3d velocity_covariance() const { return P_.bottomRightCorner<3, 3>(); }
  double manoeuvre_probability() const { return two_ ? mu_[1] : 0.0; }
  double stamp() const { return stamp_s_; }

 private:
  void combine();

  KalmanConfig config_;
  bool two_;
  ConstantVelocityKalman model_[2];
  double mu_[2] = {1.0, 0.0};
  ConstantVelocityKalman::Vector6d x_;
  ConstantVelocityKalman::Matrix6d P_;
  double stamp_s_;
};

}  // namespace kestrel::perception
