// The OBVP heuristic against brute force: the cost of the cubic integrated numerically, and the
// optimal duration found by scanning every T on a fine grid.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "kestrel/planning/obvp.hpp"

namespace kestrel::planning {
namespace {

using Eigen::Vector3d;

// ∫_0^T |u|^2 dt by Simpson's rule on the cubic's acceleration.
double integrate_effort(const ObvpCubic& c) {
  const int n = 2000;
  const double h = c.duration_s / n;
  double s = 0.0;
  for (int k = 0; k <= n; ++k) {
    const double w = (k == 0 || k == n) ? 1.0 : (k % 2 ? 4.0 : 2.0);
    s += w * c.acceleration(k * h).squaredNorm();
  }
  return s * h / 3.0;
}

struct Case {
  Vector3d p0, v0, p1, v1;
};

std::vector<Case> random_cases() {
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> pos(-5.0, 5.0), vel(-2.0, 2.0);
  std::vector<Case> cases;
  for (int k = 0; k < 12; ++k)
    cases.push_back({Vector3d(pos(rng), pos(rng), pos(rng)), Vector3d(vel(rng), vel(rng), vel(rng)),
                     Vector3d(pos(rng), pos(rng), pos(rng)), Vector3d(vel(rng), vel(rng), vel(rng))});
  cases.push_back({Vector3d(0, 0, 0), Vector3d(2, 0, 0), Vector3d(0, 0, 0), Vector3d(-2, 0, 0)});  // same place
  cases.push_back({Vector3d(0, 0, 0), Vector3d(1, 1, 0), Vector3d(4, 4, 0), Vector3d(1, 1, 0)});  // dp ∥ v
  return cases;
}

TEST(Obvp, CubicMeetsBothStates) {
  for (const Case& c : random_cases()) {
    const ObvpCubic cub = obvp_fixed_duration(c.p0, c.v0, c.p1, c.v1, 1.7, 10.0);
    EXPECT_LT((cub.position(0) - c.p0).norm(), 1e-12);
    EXPECT_LT((cub.velocity(0) - c.v0).norm(), 1e-12);
    EXPECT_LT((cub.position(1.7) - c.p1).norm(), 1e-9);
    EXPECT_LT((cub.velocity(1.7) - c.v1).norm(), 1e-9);
  }
}

TEST(Obvp, ClosedFormEffortEqualsTheIntegral) {
  for (const Case& c : random_cases()) {
    for (double t : {0.3, 1.0, 2.5, 7.0}) {
      const ObvpCubic cub = obvp_fixed_duration(c.p0, c.v0, c.p1, c.v1, t, 0.0 + 1.0);
      const double integral = integrate_effort(cub);
      EXPECT_NEAR(obvp_control_effort(c.p0, c.v0, c.p1, c.v1, t), integral, 1e-9 * std::max(1.0, integral));
      EXPECT_NEAR(cub.cost, integral + t, 1e-9 * std::max(1.0, integral));
    }
  }
}

TEST(Obvp, OptimalDurationBeatsEveryDurationOnAFineGrid) {
  for (double rho : {0.5, 10.0, 200.0}) {
    for (const Case& c : random_cases()) {
      double best_t = 0.0, best = 1e300;
      for (double t = 0.005; t < 30.0; t += 0.0005) {
        const double j = obvp_control_effort(c.p0, c.v0, c.p1, c.v1, t) + rho * t;
        if (j < best) {
          best = j;
          best_t = t;
        }
      }
      const double t_star = obvp_optimal_duration(c.p0, c.v0, c.p1, c.v1, rho);
      const ObvpCubic cub = obvp_optimal(c.p0, c.v0, c.p1, c.v1, rho);
      // Brute force is the judge: the closed form is never worse and lands on the same T.
      EXPECT_LE(cub.cost, best * (1.0 + 1e-9)) << "rho " << rho;
      EXPECT_NEAR(t_star, best_t, 2e-3 * std::max(1.0, best_t)) << "rho " << rho;
      EXPECT_NEAR(cub.cost, integrate_effort(cub) + rho * cub.duration_s, 1e-6 * best);
    }
  }
}

TEST(Obvp, RestToRestHasTheTextbookAnswer) {
  // J = rho T + 12 d^2 / T^3 is least at T = (36 d^2 / rho)^(1/4), where J = 4 rho T / 3.
  const double d = 3.0, rho = 10.0;
  const double t = std::pow(36.0 * d * d / rho, 0.25);
  const ObvpCubic c = obvp_optimal(Vector3d::Zero(), Vector3d::Zero(), Vector3d(d, 0, 0), Vector3d::Zero(), rho);
  EXPECT_NEAR(c.duration_s, t, 1e-9);
  EXPECT_NEAR(c.cost, 4.0 * rho * t / 3.0, 1e-9);
}

TEST(Obvp, LowerBoundOnTheDurationIsHonoured) {
  const Vector3d p1(10, 0, 0);
  const double free_t = obvp_optimal_duration(Vector3d::Zero(), Vector3d::Zero(), p1, Vector3d::Zero(), 100.0);
  const double bound = free_t * 1.5;
  EXPECT_NEAR(obvp_optimal_duration(Vector3d::Zero(), Vector3d::Zero(), p1, Vector3d::Zero(), 100.0, bound), bound,
              1e-12);
  EXPECT_DOUBLE_EQ(obvp_optimal_duration(p1, Vector3d::Zero(), p1, Vector3d::Zero(), 10.0), 0.0);
  EXPECT_THROW(obvp_optimal_duration(p1, Vector3d::Zero(), p1, Vector3d::Zero(), 0.0), std::invalid_argument);
}

}  // namespace
}  // namespace kestrel::planning
