// Uniform B-spline evaluation against values worked out by hand from the cubic basis
// (1-u)^3/6, (3u^3-6u^2+4)/6, (-3u^3+3u^2+3u+1)/6, u^3/6 and the end relations.
#include <gtest/gtest.h>

#include <random>
#include <stdexcept>

#include "kestrel/trajectory/trajectory.hpp"
#include "kestrel/trajectory/uniform_bspline.hpp"

namespace kestrel::trajectory {
namespace {

using Eigen::Vector3d;

// Q = (0,0,0), (1,2,0), (3,3,1), (4,1,2), (6,0,0); dt = 0.5 s; starts at t = 10 s.
UniformBspline example() {
  return UniformBspline({Vector3d(0, 0, 0), Vector3d(1, 2, 0), Vector3d(3, 3, 1), Vector3d(4, 1, 2), Vector3d(6, 0, 0)},
                        3, 0.5, 10.0);
}

void expect_vec(const Vector3d& got, const Vector3d& want, double tol = 1e-12) {
  EXPECT_NEAR(got.x(), want.x(), tol);
  EXPECT_NEAR(got.y(), want.y(), tol);
  EXPECT_NEAR(got.z(), want.z(), tol);
}

TEST(UniformBspline, DomainIsNumControlPointsMinusDegreeKnotSpans) {
  const UniformBspline b = example();
  EXPECT_DOUBLE_EQ(b.start_time(), 10.0);
  EXPECT_DOUBLE_EQ(b.duration(), 1.0);  // (5 - 3) * 0.5
  EXPECT_DOUBLE_EQ(b.end_time(), 11.0);
}

TEST(UniformBspline, StartStateFromTheFirstThreeControlPoints) {
  const UniformBspline b = example();
  // p = (Q0 + 4 Q1 + Q2) / 6, v = (Q2 - Q0) / (2 dt), a = (Q0 - 2 Q1 + Q2) / dt^2
  expect_vec(b.position(10.0), Vector3d(7.0 / 6, 11.0 / 6, 1.0 / 6));
  expect_vec(b.velocity(10.0), Vector3d(3, 3, 1));
  expect_vec(b.acceleration(10.0), Vector3d(4, -4, 4));
}

TEST(UniformBspline, MidSegmentPositionFromTheBasis) {
  // u = 0.5: weights 1/48, 23/48, 23/48, 1/48.
  expect_vec(example().position(10.25), Vector3d(2.0, 29.0 / 12, 25.0 / 48));
}

TEST(UniformBspline, JerkIsTheThirdDifferencePerSegment) {
  const UniformBspline b = example();
  // J_0 = (Q3 - 3 Q2 + 3 Q1 - Q0) / dt^3 = (-2, -2, -1) * 8 ; J_1 = (Q4 - 3 Q3 + 3 Q2 - Q1) / dt^3
  expect_vec(b.jerk(10.1), Vector3d(-16, -16, -8));
  expect_vec(b.jerk(10.9), Vector3d((6 - 12 + 9 - 1) * 8.0, (0 - 3 + 9 - 2) * 8.0, (0 - 6 + 3 - 0) * 8.0));
  expect_vec(b.evaluate(10.3, 4), Vector3d::Zero());  // above the degree
}

TEST(UniformBspline, EndStateAndClamping) {
  const UniformBspline b = example();
  expect_vec(b.position(11.0), Vector3d(25.0 / 6, 7.0 / 6, 9.0 / 6));
  expect_vec(b.velocity(11.0), Vector3d(3, -3, -1));
  // Outside the domain: the clamped time's values, derivatives included.
  expect_vec(b.position(12.0), b.position(11.0));
  expect_vec(b.velocity(12.0), b.velocity(11.0));
  expect_vec(b.position(9.0), b.position(10.0));
  expect_vec(b.acceleration(-1e9), b.acceleration(10.0));
  expect_vec(b.position(std::numeric_limits<double>::quiet_NaN()), b.position(10.0));
}

TEST(UniformBspline, DerivativeControlPointsAreDifferencesOverTheKnotSpan) {
  const UniformBspline b = example();
  const auto& v = b.derivative_control_points(1);
  ASSERT_EQ(v.size(), 4u);
  expect_vec(v[0], Vector3d(2, 4, 0));   // (Q1 - Q0) / 0.5
  expect_vec(v[3], Vector3d(4, -2, -4));  // (Q4 - Q3) / 0.5
  const auto& a = b.derivative_control_points(2);
  ASSERT_EQ(a.size(), 3u);
  expect_vec(a[0], Vector3d(4, -4, 4));  // (V1 - V0) / 0.5
  EXPECT_TRUE(b.derivative_control_points(4).empty());
  // The velocity spline is the degree-2 B-spline of V: at a knot, (V_s + V_{s+1}) / 2.
  expect_vec(b.velocity(10.5), 0.5 * (v[1] + v[2]));
}

TEST(UniformBspline, DerivativesMatchFiniteDifferencesAtRandomTimes) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  std::vector<Vector3d> q(12);
  for (auto& p : q) p = Vector3d(u(rng), u(rng), u(rng));
  const UniformBspline b(q, 3, 0.2, 1.0);
  std::uniform_real_distribution<double> ut(b.start_time() + 0.01, b.end_time() - 0.01);
  const double h = 1e-5;
  for (int k = 0; k < 50; ++k) {
    const double t = ut(rng);
    expect_vec(b.velocity(t), (b.position(t + h) - b.position(t - h)) / (2 * h), 1e-5);
    expect_vec(b.acceleration(t), (b.velocity(t + h) - b.velocity(t - h)) / (2 * h), 1e-5);
  }
  // Continuity of position, velocity and acceleration across every knot (C2 for a cubic).
  for (int s = 1; s < b.num_control_points() - 3; ++s) {
    const double t = b.start_time() + s * 0.2;
    for (int d = 0; d <= 2; ++d) expect_vec(b.evaluate(t - 1e-9, d), b.evaluate(t + 1e-9, d), 1e-5);
  }
}

TEST(UniformBspline, GrevilleAbscissaOfACubicIsOneKnotSpanEarlier) {
  const UniformBspline b = example();
  EXPECT_DOUBLE_EQ(b.control_point_time(0), 9.5);
  EXPECT_DOUBLE_EQ(b.control_point_time(1), 10.0);
  EXPECT_DOUBLE_EQ(b.control_point_time(4), 11.5);
  // Control points on a straight line at equal steps: the curve passes through Q_i at t_i.
  std::vector<Vector3d> line;
  for (int i = 0; i < 8; ++i) line.emplace_back(i * 0.3, 1.0, 2.0);
  const UniformBspline l(line, 3, 0.1, 0.0);
  for (int i = 1; i <= 6; ++i) expect_vec(l.position(l.control_point_time(i)), line[i]);
}

TEST(UniformBspline, LowerDegrees) {
  const std::vector<Vector3d> q = {Vector3d(0, 0, 0), Vector3d(2, 0, 0), Vector3d(2, 4, 0)};
  const UniformBspline lin(q, 1, 1.0, 0.0);  // the control polygon itself
  expect_vec(lin.position(0.5), Vector3d(1, 0, 0));
  expect_vec(lin.position(1.25), Vector3d(2, 1, 0));
  expect_vec(lin.velocity(1.25), Vector3d(0, 4, 0));
  const UniformBspline quad(q, 2, 1.0, 0.0);  // one segment: (1-u)^2/2, (-2u^2+2u+1)/2, u^2/2
  expect_vec(quad.position(0.0), Vector3d(1, 0, 0));
  expect_vec(quad.position(1.0), Vector3d(2, 2, 0));
  expect_vec(quad.position(0.5), Vector3d(0.125 * 0 + 0.75 * 2 + 0.125 * 2, 0.125 * 4, 0));
}

TEST(UniformBspline, RejectsInvalidShapes) {
  const std::vector<Vector3d> four(4, Vector3d::Zero());
  EXPECT_THROW(UniformBspline(four, 0, 0.1, 0.0), std::invalid_argument);
  EXPECT_THROW(UniformBspline(four, 4, 0.1, 0.0), std::invalid_argument);  // needs 5 points
  EXPECT_THROW(UniformBspline(four, 3, 0.0, 0.0), std::invalid_argument);
  EXPECT_THROW(UniformBspline(four, 3, 0.1, std::numeric_limits<double>::infinity()), std::invalid_argument);
  std::vector<Vector3d> bad = four;
  bad[2].y() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(UniformBspline(bad, 3, 0.1, 0.0), std::invalid_argument);
  EXPECT_NO_THROW(UniformBspline(four, 3, 0.1, 0.0));
}

TEST(Trajectory, YawSplineSharesTheTiming) {
  Trajectory t;
  t.start_time_s = 2.0;
  t.knot_span_s = 0.5;
  t.control_points = {Vector3d::Zero(), Vector3d::Zero(), Vector3d::Zero(), Vector3d::Zero(), Vector3d::Zero()};
  EXPECT_FALSE(t.yaw_spline().has_value());
  t.yaw_control_points = {0.0, 0.0, 0.6, 1.2, 1.2};
  const auto yaw = t.yaw_spline();
  ASSERT_TRUE(yaw.has_value());
  EXPECT_NEAR(yaw->evaluate(2.0), (0.0 + 0.0 + 0.6) / 6.0, 1e-12);
  EXPECT_NEAR(yaw->evaluate(2.0, 1), 0.6 / 1.0, 1e-12);  // (y2 - y0) / (2 dt)
  EXPECT_DOUBLE_EQ(t.end_time_s(), 3.0);
  t.yaw_control_points.pop_back();
  EXPECT_THROW(t.yaw_spline(), std::invalid_argument);
}

}  // namespace
}  // namespace kestrel::trajectory
