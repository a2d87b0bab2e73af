// The per-track filters of occlusion-aware tracking (paper §III-A): a Kalman filter with a
// conservative constant-velocity model for the centre, after Azim & Aycard 2012, and a
// random-walk filter for the size.
//
// Centre: state [p, v] (world, m and m/s); between frames v is constant up to white-noise
// acceleration of spectral density accel_noise_mps2^2 ("conservative": a small value keeps
// the velocity from chasing the jitter of a cluster's centroid; the vertical one is smaller
// still, as what walks here stays on the floor). Measurements are centres
// with a 3x3 covariance. Size: each component (horizontal radius, half height) wanders as a
// random walk. Not thread safe; copyable.
#pragma once

#include <Eigen/Core>

namespace kestrel::perception {

struct KalmanConfig {
  double accel_noise_mps2 = 0.5;           // sigma of the white-noise acceleration, horizontal
  double vertical_accel_noise_mps2 = 0.2;  // and vertical (walkers and furniture stay on the floor)
  double measurement_noise_m = 0.05;       // sigma of a measured centre, per axis
  double initial_velocity_sigma_mps = 1.0; // a new track's velocity is 0 +- this
  // The manoeuvre model of ManoeuvreFilter (motion_filter.hpp): a second constant-velocity
  // model with this much horizontal white acceleration (0: no second model), entered at
  // manoeuvre_rate_per_s and left at manoeuvre_end_rate_per_s (Markov switching rates).
  double manoeuvre_accel_mps2 = 4.0;
  double manoeuvre_rate_per_s = 0.5;
  double manoeuvre_end_rate_per_s = 4.0;
  double size_noise_m_per_sqrt_s = 0.05;   // random walk of the size
  double size_measurement_noise_m = 0.05;
};

class ConstantVelocityKalman {
 public:
  using Vector6d = Eigen::Matrix<double, 6, 1>;
  using Matrix6d = Eigen::Matrix<double, 6, 6>;

  ConstantVelocityKalman(const KalmanConfig& config, const Eigen::Vector3d& position, double stamp_s);
  // Starting from a measurement with its own covariance (a cut-off cluster is uncertain).
  ConstantVelocityKalman(const KalmanConfig& config, const Eigen::Vector3d& position,
                         const Eigen::Matrix3d& position_covariance, double stamp_s);

  // Propagates to stamp_s; a stamp at or before the filter's is a no-op.
  void predict(double stamp_s);
  void update(const Eigen::Vector3d& measured_position, const Eigen::Matrix3d& measurement_covariance);
  void update(const Eigen::Vector3d& measured_position);  // with the configured noise
  // Gaussian log-likelihood of a measurement against the current (predicted) state.
  double log_likelihood(const Eigen::Vector3d& measured_position, const Eigen::Matrix3d& measurement_covariance) const;

  // Raw state, for mixing several models (ManoeuvreFilter).
  const Vector6d& state() const { return x_; }
  const Matrix6d& covariance() const { return P_; }
  void set_state(const Vector6d& x, const Matrix6d& P) {
    x_ = x;
    P_ = P;
  }
  // The horizontal white acceleration of this model (m/s^2); the config's by default.
  void set_horizontal_accel_noise(double accel_mps2) { config_.accel_noise_mps2 = accel_mps2; }

  Eigen::Vector3d position() const { return x_.head<3>(); }
  Eigen::Vector3d velocity() const { return x_.tail<3>(); }
  Eigen::Vector3d position_at(double stamp_s) const { return position() + (stamp_s - stamp_s_) * velocity(); }
  Eigen::Matrix3d position_covariance() const { return P_.topLeftCorner<3, 3>(); }
  Eigen::Matrix3d velocity_covariance() const { return P_.bottomRightCorner<3, 3>(); }
  double stamp() const { return stamp_s_; }

 private:
  KalmanConfig config_;
  Vector6d x_;
  Matrix6d P_;
  double stamp_s_;
};

// Independent random walks for a small size vector (here: horizontal radius, half height).
class SizeFilter {
 public:
  SizeFilter(const KalmanConfig& config, const Eigen::Vector2d& size, double stamp_s);
  // Updates the components marked valid; the others only age.
  void update(const Eigen::Vector2d& measured_size, double stamp_s, bool radius_valid = true, bool height_valid = true);
  const Eigen::Vector2d& size() const { return size_; }

 private:
  KalmanConfig config_;
  Eigen::Vector2d size_;
  Eigen::Vector2d variance_;
  double stamp_s_;
};

}  // namespace kestrel::perception
