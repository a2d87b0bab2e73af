#include "kestrel/perception/kalman.hpp"

#include <gtest/gtest.h>

#include <random>

using namespace kestrel::perception;

TEST(ConstantVelocityKalman, PredictMovesTheMeanAndGrowsTheCovarianceAsWorkedOut) {
  KalmanConfig config;
  config.measurement_noise_m = 0.1;
  config.initial_velocity_sigma_mps = 2.0;
  config.accel_noise_mps2 = 3.0;
  ConstantVelocityKalman fresh(config, {1, 2, 3}, 10.0);
  fresh.predict(10.5);
  // Per axis, P0 = diag(0.01, 4); after dt = 0.5 with q = 9:
  //   Ppp = 0.01 + 0.25 * 4 + 9 * 0.125 / 3 = 1.385, Ppv = 0.5 * 4 + 9 * 0.25 / 2 = 3.125, Pvv = 4 + 4.5 = 8.5
  EXPECT_NEAR(fresh.position_covariance()(0, 0), 1.385, 1e-12);
  EXPECT_NEAR(fresh.velocity_covariance()(1, 1), 8.5, 1e-12);
  EXPECT_NEAR(fresh.position_covariance()(0, 1), 0.0, 1e-12);
  EXPECT_EQ(fresh.position(), Eigen::Vector3d(1, 2, 3));
  // Going back in time is a no-op.
  fresh.predict(10.0);
  EXPECT_NEAR(fresh.position_covariance()(0, 0), 1.385, 1e-12);
}

TEST(ConstantVelocityKalman, NoiseFreeConstantVelocityIsLearnedExactly) {
  KalmanConfig config;
  ConstantVelocityKalman kf(config, {0, 0, 1}, 0.0);
  const Eigen::Vector3d v(1.2, -0.7, 0.0);
  for (int k = 1; k <= 150; ++k) {
    const double t = k / 30.0;
    kf.predict(t);
    kf.update(Eigen::Vector3d(0, 0, 1) + t * v);
  }
  EXPECT_LT((kf.velocity() - v).norm(), 1e-3);
  EXPECT_LT((kf.position() - (Eigen::Vector3d(0, 0, 1) + 5.0 * v)).norm(), 1e-4);
}

TEST(ConstantVelocityKalman, TracksANoisyConstantVelocityPointWithinBounds) {
  // 30 Hz centroids with 3 cm noise per axis, sigma_a = 0.3 m/s^2. Worked out separately
  // (steady-state gain, then the stationary covariance of the error recursion
  // e' = (I - KH) F e - K n for a target without acceleration): per axis the position error
  // has sigma 0.014 m and the velocity error 0.065 m/s, while the filter itself believes
  // 0.016 m and 0.126 m/s (it allows for manoeuvres the target does not make).
  KalmanConfig config;
  config.measurement_noise_m = 0.03;
  config.accel_noise_mps2 = 0.3;
  config.vertical_accel_noise_mps2 = 0.3;
  std::mt19937 rng(42);
  std::normal_distribution<double> noise(0.0, 0.03);
  const Eigen::Vector3d p0(2, -1, 0.9), v(-1.0, 0.5, 0.0);
  ConstantVelocityKalman kf(config, p0, 0.0);
  double worst_p = 0, worst_v = 0, sum_p2 = 0, sum_v2 = 0;
  Eigen::Vector3d mean_v_error = Eigen::Vector3d::Zero();
  int n = 0;
  for (int k = 1; k <= 600; ++k) {
    const double t = k / 30.0;
    kf.predict(t);
    kf.update(p0 + t * v + Eigen::Vector3d(noise(rng), noise(rng), noise(rng)));
    if (t < 2.0) continue;  // converged
    const Eigen::Vector3d ep = kf.position() - (p0 + t * v), ev = kf.velocity() - v;
    worst_p = std::max(worst_p, ep.norm());
    worst_v = std::max(worst_v, ev.norm());
    sum_p2 += ep.squaredNorm();
    sum_v2 += ev.squaredNorm();
    mean_v_error += ev;
    ++n;
  }
  const double rms_p_axis = std::sqrt(sum_p2 / (3 * n)), rms_v_axis = std::sqrt(sum_v2 / (3 * n));
  EXPECT_LT(rms_p_axis, 1.5 * 0.014);
  EXPECT_LT(rms_v_axis, 1.5 * 0.065);
  EXPECT_GT(rms_v_axis, 0.5 * 0.065);  // the noise really reached the estimate
  EXPECT_LT(worst_p, 0.06);
  EXPECT_LT(worst_v, 0.3);
  EXPECT_LT((mean_v_error / n).norm(), 0.05);
  // Not overconfident: its own sigma covers the error it makes.
  EXPECT_NEAR(std::sqrt(kf.velocity_covariance()(0, 0)), 0.126, 0.005);
  EXPECT_NEAR(std::sqrt(kf.position_covariance()(0, 0)), 0.016, 0.001);
  EXPECT_GT(std::sqrt(kf.velocity_covariance()(0, 0)), rms_v_axis);
}

TEST(SizeFilter, ConvergesToAConstantSize) {
  KalmanConfig config;
  SizeFilter f(config, {0.5, 0.5}, 0.0);
  for (int k = 1; k <= 60; ++k) f.update({0.3, 0.9}, k / 30.0);
  EXPECT_NEAR(f.size().x(), 0.3, 0.01);
  EXPECT_NEAR(f.size().y(), 0.9, 0.01);
}
