#include "kestrel/perception/motion_filter.hpp"

#include <algorithm>
#include <cmath>

namespace kestrel::perception {

ManoeuvreFilter::ManoeuvreFilter(const KalmanConfig& config, const Eigen::Vector3d& position,
                                 const Eigen::Matrix3d& position_covariance, double stamp_s)
    : config_(config),
      two_(config.manoeuvre_accel_mps2 > 0.0),
      model_{ConstantVelocityKalman(config, position, position_covariance, stamp_s),
             ConstantVelocityKalman(config, position, position_covariance, stamp_s)},
      stamp_s_(stamp_s) {
  model_[1].set_horizontal_accel_noise(config.manoeuvre_accel_mps2);
  combine();
}

void ManoeuvreFilter::predict(double stamp_s) {
  const double dt = stamp_s - stamp_s_;
  if (!(dt > 0.0)) return;
  if (two_) {
    // Switching probabilities over dt, then each model starts from its mixture.
    const double p01 = 1.0 - std::exp(-config_.manoeuvre_rate_per_s * dt);
    const double p10 = 1.0 - std::exp(-config_.manoeuvre_end_rate_per_s * dt);
    const double pi[2][2] = {{1.0 - p01, p01}, {p10, 1.0 - p10}};
    double c[2];
    for (int j = 0; j < 2; ++j) c[j] = pi[0][j] * mu_[0] + pi[1][j] * mu_[1];
    ConstantVelocityKalman::Vector6d x0[2];
    ConstantVelocityKalman::Matrix6d P0[2];
    for (int j = 0; j < 2; ++j) {
      x0[j].setZero();
      for (int i = 0; i < 2; ++i) x0[j] += pi[i][j] * mu_[i] / c[j] * model_[i].state();
      P0[j].setZero();
      for (int i = 0; i < 2; ++i) {
        const ConstantVelocityKalman::Vector6d d = model_[i].state() - x0[j];
        P0[j] += pi[i][j] * mu_[i] / c[j] * (model_[i].covariance() + d * d.transpose());
      }
    }
    for (int j = 0; j < 2; ++j) {
      model_[j].set_state(x0[j], P0[j]);
      mu_[j] = c[j];
    }
  }
  for (int j = 0; j < (two_ ? 2 : 1); ++j) model_[j].predict(stamp_s);
  stamp_s_ = stamp_s;
  combine();
}

void ManoeuvreFilter::update(const Eigen::Vector3d& z, const Eigen::Matrix3d& R) {
  if (two_) {
    // Mode probabilities by each model's likelihood of the measurement (in logs: the
    // likelihoods of a bad measurement underflow).
    const double l0 = model_[0].log_likelihood(z, R), l1 = model_[1].log_likelihood(z, R);
    const double top = std::max(l0, l1);
    const double w0 = mu_[0] * std::exp(l0 - top), w1 = mu_[1] * std::exp(l1 - top);
    // Neither model may vanish, or it could never take over again.
    mu_[0] = std::clamp(w0 / (w0 + w1), 1e-4, 1.0 - 1e-4);
    mu_[1] = 1.0 - mu_[0];
  }
  for (int j = 0; j < (two_ ? 2 : 1); ++j) model_[j].update(z, R);
  combine();
}

void ManoeuvreFilter::limit_horizontal_speed(double max_mps) {
  for (int j = 0; j < (two_ ? 2 : 1); ++j) {
    ConstantVelocityKalman::Vector6d x = model_[j].state();
    const double speed = x.segment<2>(3).norm();
    if (max_mps > 0.0 && speed > max_mps) {
      x.segment<2>(3) *= max_mps / speed;
      model_[j].set_state(x, model_[j].covariance());
    }
  }
  combine();
}

void ManoeuvreFilter::combine() {
  if (!two_) {
    x_ = model_[0].state();
    P_ = model_[0].covariance();
    return;
  }
  x_ = mu_[0] * model_[0].state() + mu_[1] * model_[1].state();
  P_.setZero();
  for (int j = 0; j < 2; ++j) {
    const ConstantVelocityKalman::Vector6d d = model_[j].state() - x_;
    P_ += mu_[j] * (model_[j].covariance() + d * d.transpose());
  }
}

}  // namespace kestrel::perception
