// ODOMETRY and LOCAL_POSITION_NED + ATTITUDE_QUATERNION into ENU/FLU odometry, with hand-worked
// values, and every rejection counted.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "kestrel/fc/angles.hpp"
#include "kestrel/fc/odometry_converter.hpp"
#include "kestrel/mavlink/enums.hpp"

namespace kestrel::fc {
namespace {

namespace ml = kestrel::mavlink;
constexpr double kT0 = 1.7e9;

void expect_vec(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double eps = 1e-6) {
  EXPECT_NEAR(a.x(), b.x(), eps);
  EXPECT_NEAR(a.y(), b.y(), eps);
  EXPECT_NEAR(a.z(), b.z(), eps);
}

// Nose east (NED yaw +90 deg), level, at 1 m north, 2 m east, 1.5 m up, flying forward (east)
// at 2 m/s and climbing 0.5 m/s; yawing clockwise (NED r = +0.3 rad/s).
ml::Odometry east_flying_odometry() {
  ml::Odometry m;
  m.time_usec = 12'000'000;
  m.x = 1, m.y = 2, m.z = -1.5;
  const Eigen::Quaterniond q(Eigen::AngleAxisd(M_PI_2, Eigen::Vector3d::UnitZ()));
  m.q = {static_cast<float>(q.w()), static_cast<float>(q.x()), static_cast<float>(q.y()), static_cast<float>(q.z())};
  m.vx = 2.0F, m.vy = 0.0F, m.vz = -0.5F;  // body FRD: forward 2, up 0.5
  m.rollspeed = 0, m.pitchspeed = 0, m.yawspeed = 0.3F;
  m.frame_id = ml::mav_frame::kLocalNed;
  m.child_frame_id = ml::mav_frame::kBodyFrd;
  return m;
}

TEST(OdometryConverter, OdometryWithBodyVelocity) {
  OdometryConverter c;
  const auto o = c.on_odometry(east_flying_odometry(), kT0 + 0.001);
  ASSERT_TRUE(o);
  expect_vec(o->position_enu, {2, 1, 1.5});
  // FLU: forward 2, up 0.5; world ENU: east 2, up 0.5.
  expect_vec(o->velocity_flu, {2, 0, 0.5});
  expect_vec(o->velocity_enu, {2, 0, 0.5});
  // Clockwise from above is a negative ENU/FLU yaw rate.
  expect_vec(o->angular_velocity_flu, {0, 0, -0.3});
  EXPECT_NEAR(std::abs(o->q_enu_flu.dot(Eigen::Quaterniond::Identity())), 1.0, 1e-6);  // nose along +x
  EXPECT_NEAR(o->stamp_s, kT0 + 0.001, 1e-6);  // first sample: mapped to its reception
  EXPECT_EQ(c.counters().samples, 1u);
}

TEST(OdometryConverter, OdometryWithLocalVelocity) {
  ml::Odometry m = east_flying_odometry();
  m.child_frame_id = ml::mav_frame::kLocalNed;
  m.vx = 1.0F, m.vy = 2.0F, m.vz = 0.0F;  // NED: 1 north, 2 east
  OdometryConverter c;
  const auto o = c.on_odometry(m, kT0);
  ASSERT_TRUE(o);
  expect_vec(o->velocity_enu, {2, 1, 0});
  // Nose east: east is forward, north is left.
  expect_vec(o->velocity_flu, {2, 1, 0});
}

TEST(OdometryConverter, TimestampsFollowTheFcClock) {
  OdometryConverter c;
  ml::Odometry m = east_flying_odometry();
  c.on_odometry(m, kT0 + 0.002);  // 2 ms delay sets the offset
  m.time_usec += 10'000;          // 10 ms later on the FC
  const auto o = c.on_odometry(m, kT0 + 0.010 + 0.009);  // 9 ms delay this time
  ASSERT_TRUE(o);
  EXPECT_NEAR(o->stamp_s, kT0 + 0.012, 1e-5);  // FC time + the 2 ms offset, not the reception time
}

TEST(OdometryConverter, RejectsBadOdometry) {
  OdometryConverter c;
  ml::Odometry m = east_flying_odometry();
  m.x = std::numeric_limits<float>::quiet_NaN();
  EXPECT_FALSE(c.on_odometry(m, kT0));
  m = east_flying_odometry();
  m.q = {0.5F, 0.0F, 0.0F, 0.0F};  // norm 0.5
  EXPECT_FALSE(c.on_odometry(m, kT0));
  m = east_flying_odometry();
  m.frame_id = ml::mav_frame::kBodyFrd;  // a pose in the body frame means nothing here
  EXPECT_FALSE(c.on_odometry(m, kT0));
  EXPECT_EQ(c.counters().rejected_non_finite, 1u);
  EXPECT_EQ(c.counters().rejected_quaternion, 1u);
  EXPECT_EQ(c.counters().rejected_frame, 1u);
  EXPECT_EQ(c.counters().samples, 0u);
}

TEST(OdometryConverter, CountsEstimatorResets) {
  OdometryConverter c;
  ml::Odometry m = east_flying_odometry();
  c.on_odometry(m, kT0);
  m.reset_counter = 1;
  c.on_odometry(m, kT0 + 0.01);
  c.on_odometry(m, kT0 + 0.02);
  EXPECT_EQ(c.counters().estimator_resets, 1u);
}

ml::AttitudeQuaternion north_level_attitude(std::uint32_t time_boot_ms) {
  ml::AttitudeQuaternion a;
  a.time_boot_ms = time_boot_ms;
  a.q1 = 1, a.q2 = 0, a.q3 = 0, a.q4 = 0;  // nose north
  a.rollspeed = 0.1F;
  return a;
}

TEST(OdometryConverter, LocalPositionWithAttitude) {
  OdometryConverter c;
  c.on_attitude(north_level_attitude(5000), kT0);
  ml::LocalPositionNed p;
  p.time_boot_ms = 5010;
  p.x = 3, p.y = 4, p.z = -2;
  p.vx = 1, p.vy = 0, p.vz = 0;  // 1 m/s north = forward
  const auto o = c.on_local_position(p, kT0 + 0.011);
  ASSERT_TRUE(o);
  EXPECT_FALSE(o->from_odometry_message);
  expect_vec(o->position_enu, {4, 3, 2});
  expect_vec(o->velocity_enu, {0, 1, 0});
  expect_vec(o->velocity_flu, {1, 0, 0});
  expect_vec(o->angular_velocity_flu, {0.1, 0, 0});
  EXPECT_NEAR(yaw_of(o->q_enu_flu), M_PI_2, 1e-6);
}

TEST(OdometryConverter, LocalPositionNeedsARecentAttitude) {
  OdometryConverter c;
  ml::LocalPositionNed p;
  p.time_boot_ms = 5000;
  EXPECT_FALSE(c.on_local_position(p, kT0));  // no attitude at all
  c.on_attitude(north_level_attitude(4000), kT0);
  EXPECT_FALSE(c.on_local_position(p, kT0));  // 1 s old attitude
  EXPECT_EQ(c.counters().no_attitude, 2u);
}

TEST(OdometryConverter, LocalPositionIgnoredWhileOdometryArrives) {
  OdometryConverter c;
  c.on_odometry(east_flying_odometry(), kT0);
  c.on_attitude(north_level_attitude(12000), kT0);
  ml::LocalPositionNed p;
  p.time_boot_ms = 12000;
  EXPECT_FALSE(c.on_local_position(p, kT0 + 0.1));  // ODOMETRY 0.1 s ago: it is the source
  EXPECT_TRUE(c.on_local_position(p, kT0 + 1.0));   // absent for 1 s > 0.5 s: fall back
}

}  // namespace
}  // namespace kestrel::fc
