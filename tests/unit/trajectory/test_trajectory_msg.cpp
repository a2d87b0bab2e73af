// kestrel_msgs/BsplineTrajectory <-> Trajectory: every field both ways, yaw control points
// included (one of the copies this conversion replaced dropped them), the header left alone.
#include <gtest/gtest.h>

#include "kestrel/trajectory/trajectory_msg.hpp"

namespace kestrel::trajectory {
namespace {

Trajectory example() {
  Trajectory t;
  t.trajectory_id = 42;
  t.start_time_s = 1766400000.25;  // 2025-12-22, a quarter second past: the nanoseconds matter
  t.degree = 3;
  t.knot_span_s = 0.125;
  t.control_points = {{0.0, 0.0, 1.0}, {0.5, -0.25, 1.0}, {1.5, -0.5, 1.25}, {3.0, 0.0, 1.5}, {4.0, 1.0, 1.5}};
  t.yaw_control_points = {0.0, 0.1, 0.3, 0.6, 0.7};
  return t;
}

TEST(TrajectoryMsg, ToMsgFillsEveryFieldButTheHeader) {
  kestrel_msgs::msg::BsplineTrajectory m;
  m.header().frame_id("world");
  m.header().stamp().sec(7);
  to_msg(example(), &m);
  EXPECT_EQ(m.header().frame_id(), "world");
  EXPECT_EQ(m.header().stamp().sec(), 7);
  EXPECT_EQ(m.trajectory_id(), 42u);
  // Seconds since the epoch as a double resolve ~0.24 us here, and runtime::to_time_msg works in
  // nanoseconds of such a double: the quarter second lands within a microsecond.
  EXPECT_EQ(m.start_time().sec(), 1766400000);
  EXPECT_NEAR(static_cast<double>(m.start_time().nanosec()), 250000000.0, 1000.0);
  EXPECT_EQ(m.degree(), 3);
  EXPECT_DOUBLE_EQ(m.knot_span_s(), 0.125);
  ASSERT_EQ(m.control_points().size(), 5u);
  EXPECT_DOUBLE_EQ(m.control_points()[2].x(), 1.5);
  EXPECT_DOUBLE_EQ(m.control_points()[2].y(), -0.5);
  EXPECT_DOUBLE_EQ(m.control_points()[2].z(), 1.25);
  ASSERT_EQ(m.yaw_control_points().size(), 5u);
  EXPECT_DOUBLE_EQ(m.yaw_control_points()[3], 0.6);
}

TEST(TrajectoryMsg, RoundTripGivesTheSameTrajectory) {
  const Trajectory in = example();
  kestrel_msgs::msg::BsplineTrajectory m;
  to_msg(in, &m);
  const Trajectory out = from_msg(m);
  EXPECT_EQ(out.trajectory_id, in.trajectory_id);
  EXPECT_NEAR(out.start_time_s, in.start_time_s, 1e-6);
  EXPECT_EQ(out.degree, in.degree);
  EXPECT_DOUBLE_EQ(out.knot_span_s, in.knot_span_s);
  ASSERT_EQ(out.control_points.size(), in.control_points.size());
  for (std::size_t i = 0; i < in.control_points.size(); ++i) EXPECT_EQ(out.control_points[i], in.control_points[i]);
  EXPECT_EQ(out.yaw_control_points, in.yaw_control_points);
  // The same curve: start, middle and end of the domain.
  const UniformBspline a = in.position_spline(), b = out.position_spline();
  for (double t : {a.start_time(), 0.5 * (a.start_time() + a.end_time()), a.end_time()})
    EXPECT_NEAR((a.position(t) - b.position(t - in.start_time_s + out.start_time_s)).norm(), 0.0, 1e-12);
}

TEST(TrajectoryMsg, NoYawStaysNoYaw) {
  Trajectory in = example();
  in.yaw_control_points.clear();
  kestrel_msgs::msg::BsplineTrajectory m;
  to_msg(in, &m);
  EXPECT_TRUE(m.yaw_control_points().empty());
  EXPECT_FALSE(from_msg(m).yaw_spline().has_value());
}

}  // namespace
}  // namespace kestrel::trajectory
