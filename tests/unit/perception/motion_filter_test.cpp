#include "kestrel/perception/motion_filter.hpp"

#include <gtest/gtest.h>

#include <random>

#include "kestrel/perception/classification.hpp"

using namespace kestrel::perception;

namespace {

// A walker at 1.2 m/s along +x that bounces back at t = 3 s (as the simulator's agents do off
// a wall), seen at 30 Hz with 2 cm noise. Returns the mean velocity error over [t0, t1).
double mean_velocity_error(const KalmanConfig& config, double t0, double t1) {
  std::mt19937 rng(9);
  std::normal_distribution<double> noise(0.0, 0.02);
  const Eigen::Matrix3d R = Eigen::Matrix3d::Identity() * 0.05 * 0.05;
  auto truth = [](double t, Eigen::Vector3d* v) {
    *v = Eigen::Vector3d(t < 3.0 ? 1.2 : -1.2, 0, 0);
    return Eigen::Vector3d(t < 3.0 ? 1.2 * t : 3.6 - 1.2 * (t - 3.0), 0, 0.9);
  };
  Eigen::Vector3d v;
  ManoeuvreFilter f(config, truth(0.0, &v), R, 0.0);
  double sum = 0.0;
  int n = 0;
  for (int k = 1; k <= 180; ++k) {
    const double t = k / 30.0;
    f.predict(t);
    const Eigen::Vector3d p = truth(t, &v);
    f.update(p + Eigen::Vector3d(noise(rng), noise(rng), noise(rng)), R);
    if (t >= t0 && t < t1) {
      sum += (f.velocity() - v).norm();
      ++n;
    }
  }
  return sum / n;
}

}  // namespace

TEST(ManoeuvreFilter, WithoutTheManoeuvreModelItIsTheConservativeKalmanFilter) {
  KalmanConfig config;
  config.manoeuvre_accel_mps2 = 0.0;
  const Eigen::Matrix3d R = Eigen::Matrix3d::Identity() * 0.0025;
  ManoeuvreFilter imm(config, {0, 0, 1}, R, 0.0);
  ConstantVelocityKalman kf(config, {0, 0, 1}, R, 0.0);
  for (int k = 1; k <= 60; ++k) {
    const double t = k / 30.0;
    const Eigen::Vector3d z(0.8 * t, -0.2 * t, 1.0);
    imm.predict(t);
    kf.predict(t);
    imm.update(z, R);
    kf.update(z, R);
  }
  EXPECT_LT((imm.velocity() - kf.velocity()).norm(), 1e-12);
  EXPECT_LT((imm.position_covariance() - kf.position_covariance()).norm(), 1e-12);
  EXPECT_DOUBLE_EQ(imm.manoeuvre_probability(), 0.0);
}

TEST(ManoeuvreFilter, FollowsABounceFasterAndIsAsCalmInSteadyMotion) {
  KalmanConfig conservative;
  conservative.accel_noise_mps2 = 0.5;
  conservative.manoeuvre_accel_mps2 = 0.0;
  KalmanConfig imm = conservative;
  imm.manoeuvre_accel_mps2 = 4.0;
  // In the half second after the bounce (a 2.4 m/s change) the conservative filter is still
  // about 1 m/s off on average; the IMM has a third less error (the first few frames after
  // any change are lost to both: the change must show in the measurements first).
  const double single_after = mean_velocity_error(conservative, 3.0, 3.5);
  const double imm_after = mean_velocity_error(imm, 3.0, 3.5);
  EXPECT_GT(single_after, 0.9);
  EXPECT_LT(imm_after, 0.7 * single_after);
  // Before it, in steady walking, the IMM is hardly noisier.
  const double single_steady = mean_velocity_error(conservative, 1.5, 3.0);
  const double imm_steady = mean_velocity_error(imm, 1.5, 3.0);
  EXPECT_LT(imm_steady, 1.5 * single_steady + 0.02);
  EXPECT_LT(imm_steady, 0.1);
}

TEST(ManoeuvreFilter, SpeedCapHoldsTheEstimateAtTheLimit) {
  KalmanConfig config;
  const Eigen::Matrix3d R = Eigen::Matrix3d::Identity() * 0.0025;
  ManoeuvreFilter f(config, {0, 0, 1}, R, 0.0);
  for (int k = 1; k <= 30; ++k) {
    f.predict(k / 30.0);
    f.update(Eigen::Vector3d(5.0 * k / 30.0, 0, 1), R);  // 5 m/s
    f.limit_horizontal_speed(2.5);
  }
  EXPECT_NEAR(f.velocity().head<2>().norm(), 2.5, 1e-9);
}

TEST(ClassState, BecomesFinalAfterTheHorizonStaysDynamicWhenStickyAndDoubtReopensIt) {
  ClassState c;
  for (int k = 0; k <= 8; ++k) c.add(PointClass::kDynamic, k / 30.0, 0.3, true);
  EXPECT_EQ(c.current(), PointClass::kUnknown);  // 0 .. 0.267 s: t_h not yet covered
  c.add(PointClass::kDynamic, 9 / 30.0, 0.3, true);
  EXPECT_EQ(c.current(), PointClass::kDynamic);  // 0 .. 0.3 s agree
  // Standing still for a second: sticky keeps it dynamic; undecided frames change nothing.
  for (int k = 11; k <= 40; ++k) c.add(k % 3 ? PointClass::kStatic : PointClass::kUnknown, k / 30.0, 0.3, true);
  EXPECT_EQ(c.current(), PointClass::kDynamic);
  // Doubted (found again after being lost): a static run of t_h makes it static.
  c.doubt();
  for (int k = 41; k <= 51; ++k) c.add(PointClass::kStatic, k / 30.0, 0.3, true);
  EXPECT_EQ(c.current(), PointClass::kStatic);
  // Without stickiness the paper's rule flips it as soon as t_h of static votes agree.
  ClassState paper;
  for (int k = 0; k <= 10; ++k) paper.add(PointClass::kDynamic, k / 30.0, 0.3, false);
  for (int k = 11; k <= 21; ++k) paper.add(PointClass::kStatic, k / 30.0, 0.3, false);
  EXPECT_EQ(paper.current(), PointClass::kStatic);
}
