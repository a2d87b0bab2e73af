// Trajectory checks and sampling: the bridge's samples against the planner library's
// UniformBspline evaluation and against the cubic B-spline written out by hand; every refusal.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "kestrel/fc/flight_trajectory.hpp"
#include "kestrel/fc/setpoint_generator.hpp"
#include "kestrel/trajectory/uniform_bspline.hpp"

namespace kestrel::fc {
namespace {

constexpr double kT0 = 1.7e9;

trajectory::Trajectory wavy_trajectory(double start_s) {
  trajectory::Trajectory t;
  t.trajectory_id = 7;
  t.start_time_s = start_s;
  t.degree = 3;
  t.knot_span_s = 0.2;
  for (int i = 0; i < 12; ++i)
    t.control_points.emplace_back(0.25 * i, 0.3 * std::sin(0.8 * i), 1.5 + 0.05 * std::cos(i));
  return t;
}

// The uniform cubic B-spline of one segment, from its basis matrix (independent of de Boor).
Eigen::Vector3d cubic_by_hand(const trajectory::Trajectory& t, double time, int derivative) {
  const double rel = (time - t.start_time_s) / t.knot_span_s;
  const int s = std::min(static_cast<int>(std::floor(rel)), static_cast<int>(t.control_points.size()) - 4);
  const double u = rel - s, dt = t.knot_span_s;
  const auto& q = t.control_points;
  double b[4];
  if (derivative == 0) {
    b[0] = std::pow(1 - u, 3) / 6, b[1] = (3 * u * u * u - 6 * u * u + 4) / 6;
    b[2] = (-3 * u * u * u + 3 * u * u + 3 * u + 1) / 6, b[3] = u * u * u / 6;
  } else if (derivative == 1) {
    b[0] = -(1 - u) * (1 - u) / 2 / dt, b[1] = (9 * u * u - 12 * u) / 6 / dt;
    b[2] = (-9 * u * u + 6 * u + 3) / 6 / dt, b[3] = u * u / 2 / dt;
  } else {
    b[0] = (1 - u) / (dt * dt), b[1] = (3 * u - 2) / (dt * dt), b[2] = (-3 * u + 1) / (dt * dt), b[3] = u / (dt * dt);
  }
  return b[0] * q[s] + b[1] * q[s + 1] + b[2] * q[s + 2] + b[3] * q[s + 3];
}

TEST(FlightTrajectory, SamplesAreThePlannerLibrarysEvaluation) {
  const trajectory::Trajectory t = wavy_trajectory(kT0);
  const TrajectoryCheck c = check_trajectory(t, kT0, TrajectoryLimits{}, Geofence{});
  ASSERT_TRUE(c.trajectory) << c.message;
  const trajectory::UniformBspline reference(t.control_points, 3, 0.2, kT0);
  for (double dt = 0.0; dt < reference.duration(); dt += 0.02) {  // the 50 Hz grid
    const Kinematics k = c.trajectory->sample(kT0 + dt);
    EXPECT_EQ(k.position, reference.position(kT0 + dt));
    EXPECT_EQ(k.velocity, reference.velocity(kT0 + dt));
    EXPECT_EQ(k.acceleration, reference.acceleration(kT0 + dt));
    // ... and that evaluation is the cubic B-spline (times near 1.7e9 s cost ~1e-7 s of resolution).
    EXPECT_LT((k.position - cubic_by_hand(t, kT0 + dt, 0)).norm(), 1e-5);
    EXPECT_LT((k.velocity - cubic_by_hand(t, kT0 + dt, 1)).norm(), 1e-4);
    EXPECT_LT((k.acceleration - cubic_by_hand(t, kT0 + dt, 2)).norm(), 1e-3);
  }
  EXPECT_NEAR(c.trajectory->end_time() - kT0, (12 - 3) * 0.2, 1e-6);
}

TEST(FlightTrajectory, GeneratorStreamIsThePlannerLibrarysEvaluation) {
  // What the bridge would send: each 50 Hz setpoint equals the library's evaluation at its stamp.
  const trajectory::Trajectory t = wavy_trajectory(kT0 + 0.01);
  const auto c = check_trajectory(t, kT0, TrajectoryLimits{}, Geofence{});
  ASSERT_TRUE(c.trajectory);
  GeneratorConfig config;
  config.max_jump_m = 10.0;
  config.max_velocity_jump_mps = 10.0;
  SetpointGenerator g(config);
  g.hold(t.control_points[0]);
  g.set_following(true);
  g.offer(c.trajectory);
  const trajectory::UniformBspline reference(t.control_points, 3, 0.2, t.start_time_s);
  int sampled = 0;
  for (int i = 0; i < 100; ++i) {
    const double now = kT0 + 0.02 * i;
    const auto tick = g.sample(now, nullptr);
    ASSERT_TRUE(tick.setpoint);
    if (tick.setpoint->source != SetpointSource::Trajectory) {
      EXPECT_LT(now, t.start_time_s);  // before its start the hold goes on
      continue;
    }
    ++sampled;
    EXPECT_EQ(tick.setpoint->trajectory_id, 7u);
    EXPECT_EQ(tick.setpoint->position, reference.position(now));
    EXPECT_EQ(tick.setpoint->velocity, reference.velocity(now));
    EXPECT_EQ(tick.setpoint->acceleration, reference.acceleration(now));
  }
  EXPECT_EQ(sampled, 99);  // from the first tick at or after its start
}

TEST(FlightTrajectory, EndsAtRestWhenTheLastControlPointsAreEqual) {
  trajectory::Trajectory t = wavy_trajectory(kT0);
  TrajectoryLimits limits;
  limits.max_acceleration_mps2 = 50.0;  // stopping within one knot span is abrupt
  auto c = check_trajectory(t, kT0, limits, {});
  ASSERT_TRUE(c.trajectory) << c.message;
  EXPECT_FALSE(c.trajectory->ends_at_rest());
  t.control_points.push_back(t.control_points.back());
  t.control_points.push_back(t.control_points.back());
  c = check_trajectory(t, kT0, limits, {});
  ASSERT_TRUE(c.trajectory) << c.message;
  EXPECT_TRUE(c.trajectory->ends_at_rest());
}

TEST(FlightTrajectory, YawSpline) {
  trajectory::Trajectory t = wavy_trajectory(kT0);
  for (std::size_t i = 0; i < t.control_points.size(); ++i) t.yaw_control_points.push_back(0.1 * i);
  const auto c = check_trajectory(t, kT0, {}, {});
  ASSERT_TRUE(c.trajectory && c.trajectory->has_yaw());
  // A linear control polygon gives a linear yaw in the middle: 0.1 rad per 0.2 s knot span.
  EXPECT_NEAR(c.trajectory->yaw_rate(kT0 + 0.9), 0.5, 1e-6);
}

void expect_refused(const trajectory::Trajectory& t, double received, TrajectoryRefusal r, const std::string& words,
                    const TrajectoryLimits& limits = {}, const Geofence& fence = {}) {
  const TrajectoryCheck c = check_trajectory(t, received, limits, fence);
  EXPECT_FALSE(c.trajectory);
  EXPECT_EQ(c.refusal, r) << c.message;
  EXPECT_NE(c.message.find(words), std::string::npos) << c.message;
  EXPECT_NE(c.message.find("trajectory 7 refused"), std::string::npos) << c.message;
}

TEST(FlightTrajectory, Refusals) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  trajectory::Trajectory t = wavy_trajectory(kT0);
  t.control_points[4].y() = nan;
  expect_refused(t, kT0, TrajectoryRefusal::NonFinite, "control point 4 is not finite");

  t = wavy_trajectory(kT0);
  t.start_time_s = nan;
  expect_refused(t, kT0, TrajectoryRefusal::NonFinite, "start time");

  t = wavy_trajectory(kT0);
  t.yaw_control_points.assign(12, 0.0);
  t.yaw_control_points[3] = std::numeric_limits<double>::infinity();
  expect_refused(t, kT0, TrajectoryRefusal::NonFinite, "yaw control point 3");

  t = wavy_trajectory(kT0);
  t.degree = 9;
  expect_refused(t, kT0, TrajectoryRefusal::BadShape, "degree 9");

  t = wavy_trajectory(kT0);
  t.control_points.resize(3);
  expect_refused(t, kT0, TrajectoryRefusal::BadShape, "needs at least 4");

  t = wavy_trajectory(kT0);
  t.yaw_control_points.assign(5, 0.0);
  expect_refused(t, kT0, TrajectoryRefusal::BadShape, "as many as position");

  t = wavy_trajectory(kT0);
  t.knot_span_s = -0.1;
  expect_refused(t, kT0, TrajectoryRefusal::BadShape, "knot span");

  // Far in the past: started 10 s before arrival (it lasts 1.8 s, so it has also ended).
  t = wavy_trajectory(kT0 - 10.0);
  expect_refused(t, kT0, TrajectoryRefusal::TooOld, "ended");
  // Started 1 s ago, still running, but older than max_start_age_s (0.5 s).
  t = wavy_trajectory(kT0 - 1.0);
  expect_refused(t, kT0, TrajectoryRefusal::TooOld, "before its arrival");
  // Far in the future: a clock in another epoch, or a planner stamping with the wrong clock.
  t = wavy_trajectory(kT0 + 3600.0);
  expect_refused(t, kT0, TrajectoryRefusal::TooEarly, "after its arrival");

  TrajectoryLimits slow;
  slow.max_velocity_mps = 0.5;  // the wavy curve's control polygon moves ~1.3 m/s
  expect_refused(wavy_trajectory(kT0), kT0, TrajectoryRefusal::TooFast, "velocity control point", slow);
  TrajectoryLimits gentle;
  gentle.max_acceleration_mps2 = 0.5;
  expect_refused(wavy_trajectory(kT0), kT0, TrajectoryRefusal::TooFast, "acceleration control point", gentle);
  TrajectoryLimits short_only;
  short_only.max_duration_s = 1.0;
  expect_refused(wavy_trajectory(kT0), kT0, TrajectoryRefusal::TooLong, "lasts 1.8 s", short_only);

  Geofence fence;
  fence.enabled = true;
  fence.min_m = {-1, -1, 0};
  fence.max_m = {2, 1, 3};  // the curve reaches x = 2.75
  expect_refused(wavy_trajectory(kT0), kT0, TrajectoryRefusal::OutsideFence, "outside the geofence", {}, fence);
}

TEST(FlightTrajectory, SlightlyLateAndSlightlyEarlyAreAccepted) {
  EXPECT_TRUE(check_trajectory(wavy_trajectory(kT0 - 0.05), kT0, {}, {}).trajectory);  // 50 ms transport
  EXPECT_TRUE(check_trajectory(wavy_trajectory(kT0 + 0.5), kT0, {}, {}).trajectory);   // queued replan
}

}  // namespace
}  // namespace kestrel::fc
