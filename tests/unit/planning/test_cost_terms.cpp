// Every term of J (paper eqs. 5-10) against central finite differences, and the values against
// sums worked out by hand.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <functional>
#include <random>

#include "kestrel/planning/bspline_optimizer.hpp"
#include "kestrel/planning/cost_terms.hpp"

namespace kestrel::planning {
namespace {

using Eigen::Vector3d;

ControlPoints random_points(int n, unsigned seed, double spread) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-spread, spread);
  ControlPoints q(n);
  for (int i = 0; i < n; ++i) q[i] = Vector3d(0.4 * i + u(rng), u(rng), 1.0 + u(rng));
  return q;
}

// Checks grad against central differences of f, every coordinate.
void expect_gradient(const std::function<double(const ControlPoints&, ControlPoints*)>& f, ControlPoints q) {
  ControlPoints grad(q.size(), Vector3d::Zero());
  f(q, &grad);
  double scale = 1.0;
  for (const auto& g : grad) scale = std::max(scale, g.cwiseAbs().maxCoeff());
  const double h = 1e-6;
  for (std::size_t i = 0; i < q.size(); ++i) {
    for (int k = 0; k < 3; ++k) {
      ControlPoints qp = q, qm = q;
      qp[i][k] += h;
      qm[i][k] -= h;
      const double fd = (f(qp, nullptr) - f(qm, nullptr)) / (2 * h);
      EXPECT_NEAR(grad[i][k], fd, 1e-5 * scale) << "point " << i << " axis " << k;
    }
  }
}

TEST(CostTerms, SmoothnessValueByHand) {
  // Q = 0, 1, 4, 9 (x only), dt = 0.5: A_0 = (0 - 2 + 4) / 0.25 = 8, A_1 = (1 - 8 + 9) / 0.25 = 8,
  // J_0 = (9 - 12 + 3 - 0) / 0.125 = 0 -> J_s = 64 + 64.
  const ControlPoints q = {Vector3d(0, 0, 0), Vector3d(1, 0, 0), Vector3d(4, 0, 0), Vector3d(9, 0, 0)};
  EXPECT_NEAR(smoothness_cost(q, 0.5, nullptr), 128.0, 1e-12);
  EXPECT_NEAR(smoothness_cost(q, 0.5, nullptr, 2.0), 256.0, 1e-12);
}

TEST(CostTerms, FeasibilityValueByHand) {
  // V_0 = 2 m/s with v_m = 1: g(4 - 1) = 27. A_0 = (0 - 2 + 1) / 1 = -1 within a_m = 2.
  const ControlPoints q = {Vector3d(0, 0, 0), Vector3d(2, 0, 0), Vector3d(3, 0, 0)};
  // V_1 = 1 -> g(0) = 0.
  EXPECT_NEAR(feasibility_cost(q, 1.0, 1.0, 2.0, nullptr), 27.0, 1e-12);
  // a_m = 0.5: A_0^2 - 0.25 = 0.75 -> + 0.421875
  EXPECT_NEAR(feasibility_cost(q, 1.0, 1.0, 0.5, nullptr), 27.0 + 0.421875, 1e-12);
}

TEST(CostTerms, StaticAndDynamicValuesByHand) {
  const ControlPoints q = {Vector3d(0, 0, 0), Vector3d(1, 0, 0)};
  // Anchor plane x = 0.5 with v into the obstacle = +x: Q_1 is 0.5 past it -> 0.125; Q_0 is outside.
  const std::vector<Anchor> anchors = {{1, Vector3d(0.5, 0, 0), Vector3d(1, 0, 0)},
                                       {0, Vector3d(0.5, 0, 0), Vector3d(1, 0, 0)}};
  EXPECT_NEAR(static_cost(q, anchors, nullptr), 0.125, 1e-12);
  // Sphere of radius 2 centred at (1.5, 0, 0): Q_1 at x = (-0.5, 0, 0): 1 - 0.25/4 = 0.9375.
  const std::vector<DynamicPair> pairs = {{1, Vector3d(1.5, 0, 0), Eigen::Matrix3d::Identity() / 4.0}};
  EXPECT_NEAR(dynamic_cost(q, pairs, nullptr), std::pow(0.9375, 3), 1e-12);
}

TEST(CostTerms, SmoothnessGradient) {
  expect_gradient([](const ControlPoints& q, ControlPoints* g) { return smoothness_cost(q, 0.15, g, 1.7); },
                  random_points(12, 1, 0.3));
}

TEST(CostTerms, FeasibilityGradientWithActiveLimits) {
  const ControlPoints q = random_points(12, 2, 0.3);
  // Limits low enough that most V_i and A_i violate them.
  double value = feasibility_cost(q, 0.15, 1.5, 20.0, nullptr);
  ASSERT_GT(value, 0.0);
  expect_gradient([](const ControlPoints& q, ControlPoints* g) { return feasibility_cost(q, 0.15, 1.5, 20.0, g, 3.0); },
                  q);
}

TEST(CostTerms, StaticGradient) {
  const ControlPoints q = random_points(12, 3, 0.3);
  std::vector<Anchor> anchors;
  for (int i = 3; i < 9; ++i) anchors.push_back({i, q[i] - Vector3d(0.2, 0.1, 0.0), Vector3d(0.6, 0.8, 0.0)});
  anchors.push_back({5, q[5] + Vector3d(0, 0, 0.3), Vector3d(0, 0, 1)});  // inactive: in front of the plane
  ASSERT_GT(static_cost(q, anchors, nullptr), 0.0);
  expect_gradient([&](const ControlPoints& q, ControlPoints* g) { return static_cost(q, anchors, g, 5.0); }, q);
}

TEST(CostTerms, DynamicGradient) {
  const ControlPoints q = random_points(12, 4, 0.3);
  Eigen::Matrix3d r = Eigen::AngleAxisd(0.7, Vector3d(0.2, 0.3, 1.0).normalized()).toRotationMatrix();
  const Eigen::Matrix3d theta = r * Vector3d(1 / 0.36, 1 / 0.25, 1 / 1.0).asDiagonal() * r.transpose();
  std::vector<DynamicPair> pairs;
  for (int i = 2; i < 10; ++i) pairs.push_back({i, q[i] + Vector3d(0.3, -0.2, 0.1) * (i % 3), theta});
  ASSERT_GT(dynamic_cost(q, pairs, nullptr), 0.0);
  expect_gradient([&](const ControlPoints& q, ControlPoints* g) { return dynamic_cost(q, pairs, g, 2.0); }, q);
}

TEST(CostTerms, TotalCostGradient) {
  const ControlPoints q = random_points(14, 5, 0.3);
  BsplineOptimizerConfig cfg;
  cfg.max_velocity_mps = 2.0;
  cfg.max_acceleration_mps2 = 10.0;
  std::vector<Anchor> anchors = {{6, q[6] - Vector3d(0.1, 0, 0), Vector3d(1, 0, 0)}};
  std::vector<DynamicPair> pairs = {{8, q[8] + Vector3d(0.2, 0.1, 0), Eigen::Matrix3d::Identity() / 0.25}};
  expect_gradient(
      [&](const ControlPoints& q, ControlPoints* g) {
        return total_cost(q, 0.15, cfg, 1e4, 1e3, 10.0, anchors, pairs, g);
      },
      q);
}

}  // namespace
}  // namespace kestrel::planning
