// Ray hits and distances against hand-computed values, and the ellipsoid distance against a
// brute-force search over the surface.
#include "kestrel/sim/primitives.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace kestrel::sim;
using Eigen::Vector3d;

namespace {

double hit(const Ray& r, const Box& b, double t_max = 100.0) {
  double t;
  return intersect(r, b, t_max, &t) ? t : -1.0;
}
double hit(const Ray& r, const Cylinder& c, double t_max = 100.0) {
  double t;
  return intersect(r, c, t_max, &t) ? t : -1.0;
}
double hit(const Ray& r, const Ellipsoid& e, double t_max = 100.0) {
  double t;
  return intersect(r, e, t_max, &t) ? t : -1.0;
}
Ray ray(Vector3d o, Vector3d d) { return Ray{o, d}; }

}  // namespace

TEST(Primitives, RayAgainstBoxHandComputed) {
  const Box b{Vector3d(5, 0, 0), Vector3d(1, 1, 1), 0.0};
  EXPECT_DOUBLE_EQ(hit(ray({0, 0, 0}, {1, 0, 0}), b), 4.0);
  EXPECT_DOUBLE_EQ(hit(ray({0, 0.5, -0.5}, {1, 0, 0}), b), 4.0);
  // Non-unit direction: t is in units of |direction|.
  EXPECT_DOUBLE_EQ(hit(ray({0, 0, 0}, {2, 0, 0}), b), 2.0);
  // Oblique: enters through the face y = -1 at x = 4.5 (from (0, -5.5) along (1, 1)).
  EXPECT_NEAR(hit(ray({0, -5.5, 0}, {1, 1, 0}), b), 4.5, 1e-12);
  // Grazing the face plane y = 1 touches the box; just beside it misses.
  EXPECT_DOUBLE_EQ(hit(ray({0, 1, 0}, {1, 0, 0}), b), 4.0);
  EXPECT_LT(hit(ray({0, 1.001, 0}, {1, 0, 0}), b), 0.0);
  // Behind the origin, beyond t_max, and from inside (t = 0).
  EXPECT_LT(hit(ray({0, 0, 0}, {-1, 0, 0}), b), 0.0);
  EXPECT_LT(hit(ray({0, 0, 0}, {1, 0, 0}), b, 3.9), 0.0);
  EXPECT_DOUBLE_EQ(hit(ray({5, 0, 0}, {1, 0, 0}), b), 0.0);
  // Turned by 45 degrees: the ray along x meets the corner at x = 5 - sqrt(2).
  const Box turned{Vector3d(5, 0, 0), Vector3d(1, 1, 1), M_PI / 4};
  EXPECT_NEAR(hit(ray({0, 0, 0}, {1, 0, 0}), turned), 5.0 - std::sqrt(2.0), 1e-12);
  // At y = 0.5 the face x' + y' = sqrt 2 (rotated frame) is met at x = 5 - sqrt(2) + 0.5.
  EXPECT_NEAR(hit(ray({0, 0.5, 0}, {1, 0, 0}), turned), 5.0 - std::sqrt(2.0) + 0.5, 1e-12);
}

TEST(Primitives, RayAgainstVerticalCylinderHandComputed) {
  const Cylinder c{Eigen::Vector2d(5, 0), 1.0, 0.0, 2.0};
  EXPECT_DOUBLE_EQ(hit(ray({0, 0, 1}, {1, 0, 0}), c), 4.0);
  // Off axis by 0.6: enters at x = 5 - sqrt(1 - 0.36) = 4.2.
  EXPECT_NEAR(hit(ray({0, 0.6, 1}, {1, 0, 0}), c), 4.2, 1e-12);
  // Tangent at y = 1: touches at x = 5. Just outside: misses.
  EXPECT_NEAR(hit(ray({0, 1, 1}, {1, 0, 0}), c), 5.0, 1e-12);
  EXPECT_LT(hit(ray({0, 1.0001, 1}, {1, 0, 0}), c), 0.0);
  // Down through the top cap: from z = 5 to z = 2.
  EXPECT_DOUBLE_EQ(hit(ray({5, 0, 5}, {0, 0, -1}), c), 3.0);
  // Above the top: misses. Oblique onto the cap: z = 3 - 0.2 t reaches 2 at t = 5, x = 5.
  EXPECT_LT(hit(ray({0, 0, 2.5}, {1, 0, 0}), c), 0.0);
  EXPECT_NEAR(hit(ray({0, 0, 3}, {1, 0, -0.2}), c), 5.0, 1e-12);
  // Vertical ray beside the cylinder misses; inside the side wall hits the cap.
  EXPECT_LT(hit(ray({6.5, 0, 5}, {0, 0, -1}), c), 0.0);
  EXPECT_DOUBLE_EQ(hit(ray({5.5, 0, 5}, {0, 0, -1}), c), 3.0);
  EXPECT_DOUBLE_EQ(hit(ray({5, 0, 1}, {1, 0, 0}), c), 0.0);
}

TEST(Primitives, RayAgainstEllipsoidHandComputed) {
  const Ellipsoid e{Vector3d(5, 0, 0), Vector3d(1, 2, 3)};
  EXPECT_DOUBLE_EQ(hit(ray({0, 0, 0}, {1, 0, 0}), e), 4.0);
  // At y = 1: x^2 + 1/4 = 1, enters at x = 5 - sqrt(0.75).
  EXPECT_NEAR(hit(ray({0, 1, 0}, {1, 0, 0}), e), 5.0 - std::sqrt(0.75), 1e-12);
  // Tangent at y = 2 touches at x = 5; beyond misses.
  EXPECT_NEAR(hit(ray({0, 2, 0}, {1, 0, 0}), e), 5.0, 1e-12);
  EXPECT_LT(hit(ray({0, 2.001, 0}, {1, 0, 0}), e), 0.0);
  // Along z from below: the pole at z = -3.
  EXPECT_DOUBLE_EQ(hit(ray({5, 0, -10}, {0, 0, 1}), e), 7.0);
  EXPECT_DOUBLE_EQ(hit(ray({5, 0.5, 0.5}, {0, 1, 0}), e), 0.0);
}

TEST(Primitives, FloorIsTheHalfSpaceBelowZeroAndTIsAlongTheDirection) {
  double t;
  ASSERT_TRUE(intersect_floor(Ray{Vector3d(0, 0, 2), Vector3d(1, 0, -1)}, 10, &t));
  EXPECT_DOUBLE_EQ(t, 2.0);
  EXPECT_FALSE(intersect_floor(Ray{Vector3d(0, 0, 2), Vector3d(1, 0, 0.1)}, 10, &t));
  EXPECT_FALSE(intersect_floor(Ray{Vector3d(0, 0, 2), Vector3d(0, 0, -1)}, 1.5, &t));
  ASSERT_TRUE(intersect_floor(Ray{Vector3d(0, 0, -1), Vector3d(1, 0, 0)}, 10, &t));
  EXPECT_EQ(t, 0.0);
}

TEST(Primitives, SignedDistanceToBoxAndCylinderHandComputed) {
  const Box b{Vector3d(5, 0, 0), Vector3d(1, 1, 1), 0.0};
  EXPECT_DOUBLE_EQ(signed_distance(Vector3d(7, 0, 0), b), 1.0);
  EXPECT_DOUBLE_EQ(signed_distance(Vector3d(5, 0, 0), b), -1.0);
  EXPECT_DOUBLE_EQ(signed_distance(Vector3d(5.5, 0.8, 0), b), -0.2);
  EXPECT_DOUBLE_EQ(signed_distance(Vector3d(7, 3, 0), b), std::sqrt(5.0));  // to the edge (6, 1, z)
  const Box turned{Vector3d(0, 0, 0), Vector3d(1, 1, 1), M_PI / 4};
  EXPECT_NEAR(signed_distance(Vector3d(3, 0, 0), turned), 3.0 - std::sqrt(2.0), 1e-12);  // to the corner
  EXPECT_NEAR(signed_distance(Vector3d(2, 2, 0), turned), 2.0 * std::sqrt(2.0) - 1.0, 1e-12);  // to a face

  const Cylinder c{Eigen::Vector2d(5, 0), 1.0, 0.0, 2.0};
  EXPECT_DOUBLE_EQ(signed_distance(Vector3d(7, 0, 1), c), 1.0);
  EXPECT_DOUBLE_EQ(signed_distance(Vector3d(5, 0, 1), c), -1.0);
  EXPECT_DOUBLE_EQ(signed_distance(Vector3d(5, 0, 1.8), c), -0.2);
  EXPECT_DOUBLE_EQ(signed_distance(Vector3d(5, 0, 3), c), 1.0);
  EXPECT_DOUBLE_EQ(signed_distance(Vector3d(7, 0, 4), c), std::sqrt(5.0));  // to the rim
}

namespace {

// Brute force: the nearest of a grid over the surface parameters, refined around the best.
double brute_force_distance(const Vector3d& p, const Ellipsoid& e) {
  auto surface = [&](double th, double ph) {
    return Vector3d(e.center.x() + e.semi_axes.x() * std::sin(th) * std::cos(ph),
                    e.center.y() + e.semi_axes.y() * std::sin(th) * std::sin(ph), e.center.z() + e.semi_axes.z() * std::cos(th));
  };
  double best = 1e300, bt = 0, bp = 0;
  const int n = 200;
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j < 2 * n; ++j) {
      const double th = M_PI * i / n, ph = M_PI * j / n;
      const double d = (surface(th, ph) - p).norm();
      if (d < best) best = d, bt = th, bp = ph;
    }
  double span = M_PI / n;
  for (int round = 0; round < 40; ++round) {
    const double ct = bt, cp = bp;
    for (int i = -10; i <= 10; ++i)
      for (int j = -10; j <= 10; ++j) {
        const double th = ct + span * i / 10, ph = cp + span * j / 10;
        const double d = (surface(th, ph) - p).norm();
        if (d < best) best = d, bt = th, bp = ph;
      }
    span *= 0.5;
  }
  return best;
}

}  // namespace

TEST(Primitives, EllipsoidDistanceMatchesBruteForceInsideAndOutside) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> axis(0.2, 2.0), coord(-3.0, 3.0);
  int inside = 0;
  for (int k = 0; k < 60; ++k) {
    const Ellipsoid e{Vector3d(coord(rng), coord(rng), coord(rng)), Vector3d(axis(rng), axis(rng), axis(rng))};
    // Points near the ellipsoid, about half of them inside: a random direction scaled by the
    // semi-axes and a factor in [0.3, 1.7].
    const Vector3d dir = Vector3d(coord(rng), coord(rng), coord(rng)).normalized();
    const Vector3d p = e.center + dir.cwiseProduct(e.semi_axes) * (0.3 + 1.4 * (k % 10) / 9.0);
    const double sd = signed_distance(p, e);
    const double inside_now = (p - e.center).cwiseQuotient(e.semi_axes).squaredNorm() < 1.0;
    inside += inside_now;
    EXPECT_EQ(sd < 0.0, inside_now) << k;
    EXPECT_NEAR(std::abs(sd), brute_force_distance(p, e), 1e-7) << "case " << k;
  }
  EXPECT_GT(inside, 20);
  // Degenerate positions: the centre (nearest is the end of the shortest axis), on an axis, a sphere.
  const Ellipsoid e{Vector3d(1, 2, 3), Vector3d(3, 2, 1)};
  EXPECT_NEAR(signed_distance(Vector3d(1, 2, 3), e), -1.0, 1e-12);
  EXPECT_NEAR(signed_distance(Vector3d(5, 2, 3), e), 1.0, 1e-12);
  EXPECT_NEAR(signed_distance(Vector3d(1, 2, 3.5), e), -0.5, 1e-12);
  const Ellipsoid sphere{Vector3d(0, 0, 0), Vector3d(1, 1, 1)};
  EXPECT_NEAR(signed_distance(Vector3d(1, 2, 2), sphere), 2.0, 1e-12);
}

TEST(Primitives, BoxOverlapsAabbBySeparatingAxes) {
  Aabb cube;
  cube.min = Vector3d(0, 0, 0);
  cube.max = Vector3d(1, 1, 1);
  // A 45-degree box whose corner points at the cube: its centre at (2.3, 0.5) puts the corner
  // at x = 2.3 - sqrt(0.5) = 1.59 (apart); at 1.6 it reaches x = 0.89 (overlap).
  const Vector3d h(0.5, 0.5, 0.5);
  EXPECT_FALSE(overlaps(cube, Box{Vector3d(2.3, 0.5, 0.5), h, M_PI / 4}));
  EXPECT_TRUE(overlaps(cube, Box{Vector3d(1.6, 0.5, 0.5), h, M_PI / 4}));
  // Diagonally off the corner (1, 1), a face of the turned box faces it: the gap is the centre's
  // distance 0.8 sqrt(2) = 1.13 less the half width 0.5.
  EXPECT_FALSE(overlaps(cube, Box{Vector3d(1.8, 1.8, 0.5), h, M_PI / 4}));
  EXPECT_TRUE(overlaps(cube, Box{Vector3d(1.3, 1.3, 0.5), h, M_PI / 4}));  // 0.42 - 0.5 < 0
  EXPECT_TRUE(overlaps(cube, Box{Vector3d(1.4, 1.4, 0.5), h, 0.0}));
  EXPECT_FALSE(overlaps(cube, Box{Vector3d(0.5, 0.5, 1.6), h, 0.3}));  // above
  EXPECT_TRUE(overlaps(cube, Cylinder{Eigen::Vector2d(1.5, 0.5), 0.6, 0.0, 1.0}));
  EXPECT_FALSE(overlaps(cube, Cylinder{Eigen::Vector2d(1.5, 1.5), 0.7, 0.0, 1.0}));  // 0.707 to the corner
  EXPECT_TRUE(overlaps(cube, Cylinder{Eigen::Vector2d(1.5, 1.5), 0.71, 0.0, 1.0}));
}

TEST(Primitives, BoundingBoxesContainTheShapes) {
  const Box b{Vector3d(1, 2, 3), Vector3d(2, 1, 0.5), 0.4};
  const Aabb a = bounding_box(b);
  EXPECT_NEAR(a.max.x() - 1, 2 * std::cos(0.4) + 1 * std::sin(0.4), 1e-12);
  EXPECT_NEAR(a.max.y() - 2, 2 * std::sin(0.4) + 1 * std::cos(0.4), 1e-12);
  EXPECT_DOUBLE_EQ(a.max.z(), 3.5);
  Aabb unit;
  unit.min = Vector3d::Zero();
  unit.max = Vector3d::Ones();
  EXPECT_DOUBLE_EQ(unit.distance(Vector3d(2, 3, 0.5)), std::sqrt(5.0));
  EXPECT_DOUBLE_EQ(unit.distance(Vector3d(0.5, 0.5, 0.5)), 0.0);
}
