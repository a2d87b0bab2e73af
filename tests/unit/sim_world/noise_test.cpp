// The stereo noise model, dropout and range limits, statistically against the formula.
#include <gtest/gtest.h>

#include <cmath>

#include "gaussian_table.hpp"
#include "kestrel/sim/depth_camera.hpp"
#include "test_worlds.hpp"

using namespace kestrel::sim;
using Eigen::Isometry3d;
using Eigen::Vector3d;

namespace {

Isometry3d looking_along_x(const Vector3d& p) {
  Isometry3d T = Isometry3d::Identity();
  T.linear() = kestrel::R_body_optical();
  T.translation() = p;
  return T;
}

// A wall whose face is `distance` ahead of a camera at (0, 0, 15), covering the whole view.
World wall_at(double distance) {
  tw::Base b;
  b.bounds = "{min: [-10, -60, 0], max: [20, 60, 30]}";
  b.start = "[-1, 0, 1]";
  b.goal = "[-5, 0, 1]";
  b.floor = false;
  const double c = distance + 0.05;
  return World(tw::spec_of(tw::yaml_of(
      "static_obstacles:\n  boxes:\n    - {center: [" + std::to_string(c) + ", 0, 15], size: [0.1, 100, 30]}\n", b)));
}

struct Stats {
  double mean_m = 0, std_m = 0, valid_fraction = 0;
  long valid = 0;
};

Stats stats_of(const std::vector<uint16_t>& mm) {
  Stats s;
  double sum = 0, sum2 = 0;
  for (uint16_t v : mm) {
    if (v == 0) continue;
    ++s.valid;
    sum += v * 1e-3;
    sum2 += (v * 1e-3) * (v * 1e-3);
  }
  s.mean_m = sum / s.valid;
  s.std_m = std::sqrt(sum2 / s.valid - s.mean_m * s.mean_m);
  s.valid_fraction = static_cast<double>(s.valid) / mm.size();
  return s;
}

}  // namespace

TEST(StereoNoise, SigmaGrowsWithTheSquareOfDepth) {
  const StereoNoise n;
  // sigma(z) = z^2 0.08 / (426 * 0.095): 1.977 mm at 1 m, 17.79 mm at 3 m, 71.2 mm at 6 m.
  EXPECT_NEAR(n.sigma_m(1.0, 426.0), 0.08 / 40.47, 1e-12);
  EXPECT_NEAR(n.sigma_m(3.0, 426.0), 9 * 0.08 / 40.47, 1e-12);
  EXPECT_NEAR(n.sigma_m(6.0, 426.0), 0.07116, 1e-5);
}

TEST(StereoNoise, MeanIsTheTruthAndSpreadIsTheFormulaAtSeveralDepths) {
  for (double z : {1.0, 3.0, 5.0}) {
    const World world = wall_at(z);
    DepthCameraConfig c;  // noise on
    c.noise.dropout_rate = 0.0;  // no holes: every pixel is a sample (the default is the D455's 1 %)
    const DepthCamera cam(world, c);
    const Stats s = stats_of(cam.render(looking_along_x(Vector3d(0, 0, 15.0)), 0.25));
    const double sigma = c.noise.sigma_m(z, 426.0);
    // Whole-millimetre rounding adds a uniform error of variance (1 mm)^2 / 12; the table's
    // normal deviates have variance 0.99998.
    const double expected_std = std::sqrt(0.99998 * sigma * sigma + 1e-6 / 12.0);
    ASSERT_EQ(s.valid, 848 * 480);
    EXPECT_NEAR(s.mean_m, z, 5.0 * expected_std / std::sqrt(s.valid) + 1e-6) << z;
    // The standard error of a standard deviation from n samples is about std / sqrt(2 n) = 0.11 %.
    EXPECT_NEAR(s.std_m / expected_std, 1.0, 0.006) << z;
  }
}

TEST(StereoNoise, DeviatesAreNormal) {
  // The table's entries are the normal quantiles: Phi(entry k) = (k + 1/2) / 65536.
  const float* table = gaussian_table();
  const int n = 1 << kGaussianTableBits;
  for (int k : {0, 1, 100, 6554, 32767, 32768, 50000, n - 2, n - 1}) {
    const double p = 0.5 * std::erfc(-table[k] / std::sqrt(2.0));
    EXPECT_NEAR(p, (k + 0.5) / n, 2e-7 * std::max(1.0, std::abs(static_cast<double>(table[k])) * 10.0)) << k;
  }
  EXPECT_NEAR(normal_quantile(0.975), 1.959963984540054, 1e-12);
  EXPECT_NEAR(normal_quantile(1e-6), -4.753424308822899, 1e-10);
  // Within one sigma of the wall: whole millimetres within floor(sigma) of it, i.e. continuous
  // depths within floor(sigma) + 0.5 mm: erf(k / sqrt 2) with k = (floor(sigma) + 0.5) / sigma.
  const World world = wall_at(4.0);
  DepthCameraConfig c;
  c.noise.dropout_rate = 0.0;  // the fraction below is of all pixels, so none may drop out (the default drops 1 %)
  const DepthCamera cam(world, c);
  const auto mm = cam.render(looking_along_x(Vector3d(0, 0, 15.0)), 0.5);
  const double sigma_mm = 1000.0 * c.noise.sigma_m(4.0, 426.0);
  long inside = 0;
  for (uint16_t v : mm) inside += std::abs(v - 4000.0) <= sigma_mm;
  const double k = (std::floor(sigma_mm) + 0.5) / sigma_mm;
  EXPECT_NEAR(static_cast<double>(inside) / mm.size(), std::erf(k / std::sqrt(2.0)), 0.003);
}

TEST(StereoNoise, DropoutRateAndReproducibility) {
  const World world = wall_at(2.0);
  DepthCameraConfig c;
  c.noise.dropout_rate = 0.05;
  const DepthCamera cam(world, c);
  const auto pose = looking_along_x(Vector3d(0, 0, 15.0));
  const auto a = cam.render(pose, 1.0);
  const double n = a.size();
  const double dropped = 1.0 - stats_of(a).valid_fraction;
  EXPECT_NEAR(dropped, 0.05, 4.0 * std::sqrt(0.05 * 0.95 / n));
  EXPECT_EQ(cam.render(pose, 1.0), a);   // same stamp: same image
  EXPECT_NE(cam.render(pose, 1.05), a);  // another stamp: fresh noise
  c.noise.seed = 2;
  const DepthCamera other(world, c);
  EXPECT_NE(other.render(pose, 1.0), a);
}

TEST(StereoNoise, RangeLimitsInvalidateNearAndFarReturns) {
  DepthCameraConfig quiet;
  quiet.noise.enabled = false;
  const auto pose = looking_along_x(Vector3d(0, 0, 15.0));
  {
    const World w = wall_at(0.35);  // nearer than 0.4 m
    EXPECT_EQ(stats_of(DepthCamera(w, quiet).render(pose, 0.0)).valid, 0);
  }
  {
    const World w = wall_at(6.4);  // beyond 6 m
    EXPECT_EQ(stats_of(DepthCamera(w, quiet).render(pose, 0.0)).valid, 0);
  }
  {
    const World w = wall_at(5.9);
    const auto mm = DepthCamera(w, quiet).render(pose, 0.0);
    EXPECT_EQ(stats_of(mm).valid, 848 * 480);
    EXPECT_EQ(mm[1000], 5900);
  }
  {
    // With noise, a wall at 6.1 m is mostly beyond range; what comes back is never over 6 m:
    // P(6.1 + sigma n <= 6) = Phi(-0.1 / 0.0736) = 8.7 %.
    const World w = wall_at(6.1);
    const auto mm = DepthCamera(w, DepthCameraConfig{}).render(pose, 0.0);
    long valid = 0;
    for (uint16_t v : mm) {
      if (!v) continue;
      ++valid;
      ASSERT_LE(v, 6000);
      ASSERT_GE(v, 400);
    }
    const double p = 0.5 * std::erfc((0.1 / DepthCameraConfig{}.noise.sigma_m(6.1, 426.0)) / std::sqrt(2.0));
    EXPECT_NEAR(static_cast<double>(valid) / mm.size(), p, 0.005);
  }
}
