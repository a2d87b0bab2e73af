#include "kestrel/perception/kalman.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Cholesky>
#include <Eigen/LU>

namespace kestrel::perception {

ConstantVelocityKalman::ConstantVelocityKalman(const KalmanConfig& config, const Eigen::Vector3d& position,
                                               double stamp_s)
    : config_(config), stamp_s_(stamp_s) {
  x_.head<3>() = position;
  x_.tail<3>().setZero();
  P_.setZero();
  const double sm = config.measurement_noise_m;
  const double sv = config.initial_velocity_sigma_mps;
  P_.topLeftCorner<3, 3>() = Eigen::Matrix3d::Identity() * sm * sm;
  P_.bottomRightCorner<3, 3>() = Eigen::Matrix3d::Identity() * sv * sv;
}

ConstantVelocityKalman::ConstantVelocityKalman(const KalmanConfig& config, const Eigen::Vector3d& position,
                                               const Eigen::Matrix3d& position_covariance, double stamp_s)
    : ConstantVelocityKalman(config, position, stamp_s) {
  P_.topLeftCorner<3, 3>() = position_covariance;
}

void ConstantVelocityKalman::predict(double stamp_s) {
  const double dt = stamp_s - stamp_s_;
  if (!(dt > 0.0)) return;
  // x <- F x, P <- F P F^T + Q with F = [I dt I; 0 I] and the discretised white-noise
  // acceleration Q = q [dt^3/3 I, dt^2/2 I; dt^2/2 I, dt I], q = sigma_a^2. Written per block.
  x_.head<3>() += dt * x_.tail<3>();
  const Eigen::Matrix3d Ppp = P_.topLeftCorner<3, 3>();
  const Eigen::Matrix3d Ppv = P_.topRightCorner<3, 3>();
  const Eigen::Matrix3d Pvv = P_.bottomRightCorner<3, 3>();
  const double qh = config_.accel_noise_mps2 * config_.accel_noise_mps2;
  const double qv = config_.vertical_accel_noise_mps2 * config_.vertical_accel_noise_mps2;
  const Eigen::Matrix3d Q = Eigen::Vector3d(qh, qh, qv).asDiagonal();
  P_.topLeftCorner<3, 3>() = Ppp + dt * (Ppv + Ppv.transpose()) + dt * dt * Pvv + dt * dt * dt / 3.0 * Q;
  P_.topRightCorner<3, 3>() = Ppv + dt * Pvv + dt * dt / 2.0 * Q;
  P_.bottomLeftCorner<3, 3>() = P_.topRightCorner<3, 3>().transpose();
  P_.bottomRightCorner<3, 3>() = Pvv + dt * Q;
  stamp_s_ = stamp_s;
}

void ConstantVelocityKalman::update(const Eigen::Vector3d& z, const Eigen::Matrix3d& R) {
  // H = [I 0]: S = Ppp + R, K = P H^T S^-1 = [Ppp; Pvp] S^-1. Joseph form keeps P symmetric
  // and positive over thousands of updates.
  const Eigen::Matrix3d S = P_.topLeftCorner<3, 3>() + R;
  const Eigen::Matrix<double, 6, 3> PHt = P_.leftCols<3>();
  const Eigen::Matrix<double, 6, 3> K = PHt * S.inverse();
  x_ += K * (z - x_.head<3>());
  Matrix6d IKH = Matrix6d::Identity();
  IKH.leftCols<3>() -= K;
  P_ = IKH * P_ * IKH.transpose() + K * R * K.transpose();
}

double ConstantVelocityKalman::log_likelihood(const Eigen::Vector3d& z, const Eigen::Matrix3d& R) const {
  const Eigen::Matrix3d S = P_.topLeftCorner<3, 3>() + R;
  const Eigen::LDLT<Eigen::Matrix3d> ldlt(S);
  const Eigen::Vector3d nu = z - x_.head<3>();
  const double log_det = ldlt.vectorD().array().log().sum();
  return -0.5 * (nu.dot(ldlt.solve(nu)) + log_det + 3.0 * std::log(2.0 * M_PI));
}

void ConstantVelocityKalman::update(const Eigen::Vector3d& z) {
  const double s = config_.measurement_noise_m;
  update(z, Eigen::Matrix3d::Identity() * s * s);
}

SizeFilter::SizeFilter(const KalmanConfig& config, const Eigen::Vector2d& size, double stamp_s)
    : config_(config), size_(size), stamp_s_(stamp_s) {
  const double s = config.size_measurement_noise_m;
  variance_.setConstant(s * s);
}

void SizeFilter::update(const Eigen::Vector2d& z, double stamp_s, bool radius_valid, bool height_valid) {
  const double dt = std::max(0.0, stamp_s - stamp_s_);
  const double q = config_.size_noise_m_per_sqrt_s * config_.size_noise_m_per_sqrt_s;
  const double r = config_.size_measurement_noise_m * config_.size_measurement_noise_m;
  const bool valid[2] = {radius_valid, height_valid};
  for (int i = 0; i < 2; ++i) {
    const double p = variance_[i] + q * dt;
    if (!valid[i]) {
      variance_[i] = p;
      continue;
    }
    const double k = p / (p + r);
    size_[i] += k * (z[i] - size_[i]);
    variance_[i] = (1.0 - k) * p;
  }
  stamp_s_ = stamp_s;
}

}  // namespace kestrel::perception
