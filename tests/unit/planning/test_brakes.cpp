// Brakes the bridge accepts: the ramped brake and the evasive brake keep their B-spline
// acceleration control points within 5.5 m/s^2 (kestrel-fc-bridge refuses above 6).
#include <gtest/gtest.h>

#include "kestrel/planning/brake.hpp"
#include "kestrel/planning/predicted_obstacles.hpp"

namespace kestrel::planning {
namespace {

using Eigen::Vector3d;

// The limits these tests work their numbers out for: a 4 m/s^2 brake within 5.5 m/s^2.
BrakeLimits limits(double max_control_acceleration_mps2 = 5.5) { return {4.0, max_control_acceleration_mps2}; }

TEST(Brakes, FromACruiseTheRampCostsAFewCentimetres) {
  BoundaryState s;
  s.position = Vector3d(0, 0, 1.2);
  s.velocity = Vector3d(2, 0, 0);
  // Unlimited: the constant-deceleration reference itself, v^2 / (2 a) = 4 / 8 = 0.5 m ahead --
  // but its fit reaches 8 m/s^2 at the stop, above the bridge's 6.
  const Trajectory raw = brake_trajectory(s, 10.0, limits(100.0));
  const UniformBspline r = raw.position_spline();
  EXPECT_LT((r.position(r.end_time()) - Vector3d(0.5, 0, 1.2)).norm(), 1e-6);
  EXPECT_GT(max_control_acceleration(raw), 6.0);
  // Within 5.5 m/s^2: a ramp (0.1 s here) adds about v * ramp / 2 = 0.1 m.
  const Trajectory b = brake_trajectory(s, 10.0, limits(5.5));
  const UniformBspline sp = b.position_spline();
  EXPECT_LE(max_control_acceleration(b), 5.5);
  EXPECT_GT(sp.position(sp.end_time()).x(), 0.5);
  EXPECT_LT(sp.position(sp.end_time()).x(), 0.65);
  EXPECT_LT(sp.velocity(sp.end_time()).norm(), 1e-9);
}

TEST(Brakes, StayWithinTheBridgesAccelerationLimitFromAnAcceleratingState) {
  const TrajectoryCheckConfig box;  // no map, default band 0.5-2.0 m
  for (const Vector3d& a0 : {Vector3d(3, 0, 0), Vector3d(0, 3, 0), Vector3d(-3, 0, 0), Vector3d(2, 2, 0)}) {
    BoundaryState s;
    s.position = Vector3d(0, 0, 1.2);
    s.velocity = Vector3d(2.5, 0, 0);
    s.acceleration = a0;
    const Trajectory b = brake_trajectory(s, 10.0, limits());
    const UniformBspline sp = b.position_spline();
    EXPECT_LT((sp.position(10.0) - s.position).norm(), 1e-9);
    EXPECT_LT((sp.acceleration(10.0) - a0).norm(), 1e-9);
    EXPECT_LT(sp.velocity(sp.end_time()).norm(), 1e-9);
    EXPECT_LE(max_control_acceleration(b), 5.5) << a0.transpose();
    // A walker ahead: the evasive brake swerves, within the same limit.
    MovingEllipsoid w;
    w.position = Vector3d(2.0, 0.2, 0.9);
    w.velocity = Vector3d(-1, 0, 0);
    w.semi_axes = Vector3d(0.6, 0.6, 1.25);
    w.stamp = 10.0;
    const PredictedObstacles obs({w}, 0.05);
    BrakeOptions options;
    options.limits = limits();
    options.obstacles = &obs;
    options.band = box;
    options.max_speed_mps = 2.5;
    const Trajectory e = evasive_brake_trajectory(s, 10.0, options);
    EXPECT_LE(max_control_acceleration(e), 5.5) << a0.transpose();
    EXPECT_LT((e.position_spline().position(10.0) - s.position).norm(), 1e-9);
  }
}
}  // namespace
}  // namespace kestrel::planning
