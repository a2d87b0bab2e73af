// NED <-> ENU and FRD <-> FLU as the bridge uses them (the stack's one copy, the simulator
// endpoint's kestrel/sim/fc_endpoint_frames.hpp): positions, velocities, attitudes and headings
// against values worked out by hand from the axis definitions (x north / y east / z down vs
// x east / y north / z up; x forward / y right / z down vs x forward / y left / z up).
#include <gtest/gtest.h>

#include <cmath>

#include "kestrel/fc/angles.hpp"
#include "kestrel/sim/fc_endpoint_frames.hpp"

namespace kestrel::fc {
namespace {

using sim::frames::enu_from_ned;
using sim::frames::flu_from_frd;
using sim::frames::frd_from_flu;
using sim::frames::ned_from_enu;
Eigen::Vector3d ned_to_enu(const Eigen::Vector3d& v) { return enu_from_ned(v); }
Eigen::Vector3d enu_to_ned(const Eigen::Vector3d& v) { return ned_from_enu(v); }
Eigen::Vector3d frd_to_flu(const Eigen::Vector3d& v) { return flu_from_frd(v); }
Eigen::Vector3d flu_to_frd(const Eigen::Vector3d& v) { return frd_from_flu(v); }
Eigen::Quaterniond ned_frd_to_enu_flu(const Eigen::Quaterniond& q) { return sim::frames::q_enu_flu_from_ned_frd(q); }
Eigen::Quaterniond enu_flu_to_ned_frd(const Eigen::Quaterniond& q) { return sim::frames::q_ned_frd_from_enu_flu(q); }
double yaw_ned_to_enu(double y) { return sim::frames::yaw_enu_from_ned(y); }
double yaw_enu_to_ned(double y) { return sim::frames::yaw_ned_from_enu(y); }
// Same heading up to whole turns (the helper wraps to [-pi, pi), the bridge's limiter to (-pi, pi]).
void expect_angle(double a, double b) { EXPECT_NEAR(wrap_angle(a - b), 0.0, 1e-12) << a << " vs " << b; }

constexpr double kEps = 1e-12;

void expect_vec(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double eps = kEps) {
  EXPECT_NEAR(a.x(), b.x(), eps);
  EXPECT_NEAR(a.y(), b.y(), eps);
  EXPECT_NEAR(a.z(), b.z(), eps);
}

// Same rotation (q and -q are the same attitude).
void expect_same_rotation(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b, double eps = 1e-12) {
  EXPECT_NEAR(std::abs(a.dot(b)), 1.0, eps) << a.coeffs().transpose() << " vs " << b.coeffs().transpose();
}

TEST(Frames, PositionNedToEnu) {
  // 3 m north, 4 m east, 2 m below the origin = 4 m east, 3 m north, -2 m up.
  expect_vec(ned_to_enu({3, 4, 2}), {4, 3, -2});
  expect_vec(enu_to_ned({4, 3, -2}), {3, 4, 2});
  // Flying 1.5 m high in ENU is z = -1.5 in NED.
  expect_vec(enu_to_ned({0, 0, 1.5}), {0, 0, -1.5});
}

TEST(Frames, VelocityNedToEnu) {
  // Climbing at 1 m/s (NED vz = -1) while going east at 2 m/s.
  expect_vec(ned_to_enu({0, 2, -1}), {2, 0, 1});
}

TEST(Frames, BodyFrdToFlu) {
  // 1 m/s forward, 0.5 m/s to the right, 0.2 m/s down = forward 1, left -0.5, up -0.2.
  expect_vec(frd_to_flu({1, 0.5, 0.2}), {1, -0.5, -0.2});
  expect_vec(flu_to_frd({1, -0.5, -0.2}), {1, 0.5, 0.2});
  // Rates: a positive FRD yaw rate (clockwise seen from above) is a negative FLU yaw rate.
  expect_vec(frd_to_flu({0.1, 0.2, 0.3}), {0.1, -0.2, -0.3});
}

TEST(Frames, RoundTripsAreIdentity) {
  const Eigen::Vector3d v(0.3, -1.7, 2.9);
  expect_vec(enu_to_ned(ned_to_enu(v)), v);
  expect_vec(flu_to_frd(frd_to_flu(v)), v);
}

TEST(Frames, LevelFacingNorthIsYaw90InEnu) {
  // NED identity attitude: nose north, level. In ENU the nose points along +y: yaw +90 deg.
  const Eigen::Quaterniond q = ned_frd_to_enu_flu(Eigen::Quaterniond::Identity());
  expect_same_rotation(q, Eigen::Quaterniond(Eigen::AngleAxisd(M_PI_2, Eigen::Vector3d::UnitZ())));
  EXPECT_NEAR(yaw_of(q), M_PI_2, kEps);
  // Body axes: forward = north = ENU +y; left = west = ENU -x; up = ENU +z.
  expect_vec(q * Eigen::Vector3d::UnitX(), {0, 1, 0});
  expect_vec(q * Eigen::Vector3d::UnitY(), {-1, 0, 0});
  expect_vec(q * Eigen::Vector3d::UnitZ(), {0, 0, 1});
}

TEST(Frames, FacingEastIsYawZeroInEnu) {
  // NED yaw +90 deg (nose east) is ENU yaw 0 (nose along +x).
  const Eigen::Quaterniond q_ned(Eigen::AngleAxisd(M_PI_2, Eigen::Vector3d::UnitZ()));
  const Eigen::Quaterniond q = ned_frd_to_enu_flu(q_ned);
  expect_same_rotation(q, Eigen::Quaterniond::Identity());
  EXPECT_NEAR(yaw_of(q), 0.0, kEps);
}

TEST(Frames, PitchNoseUpFacingNorth) {
  // NED: nose north, pitched up 30 deg (positive pitch about FRD y = right wing).
  const double pitch = 30.0 * M_PI / 180.0;
  const Eigen::Quaterniond q_ned(Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()));
  const Eigen::Quaterniond q = ned_frd_to_enu_flu(q_ned);
  // The nose points north and up: ENU (0, cos 30, sin 30).
  expect_vec(q * Eigen::Vector3d::UnitX(), {0, std::cos(pitch), std::sin(pitch)});
  // The left wing still points west, level.
  expect_vec(q * Eigen::Vector3d::UnitY(), {-1, 0, 0});
}

TEST(Frames, RollRightWingDownFacingEast) {
  // NED: nose east (yaw 90 deg), rolled 20 deg right wing down (positive roll about FRD x).
  const double roll = 20.0 * M_PI / 180.0;
  const Eigen::Quaterniond q_ned = Eigen::AngleAxisd(M_PI_2, Eigen::Vector3d::UnitZ()) *
                                   Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX());
  const Eigen::Quaterniond q = ned_frd_to_enu_flu(q_ned);
  expect_vec(q * Eigen::Vector3d::UnitX(), {1, 0, 0});  // nose east
  // Left wing (north when level) goes up when the right wing goes down: (0, cos 20, sin 20).
  expect_vec(q * Eigen::Vector3d::UnitY(), {0, std::cos(roll), std::sin(roll)});
}

TEST(Frames, QuaternionMapsVectorsLikeTheFrameMaps) {
  // For any attitude: q_enu_flu * v_flu == ned_to_enu(q_ned_frd * flu_to_frd(v_flu)).
  const Eigen::Quaterniond q_ned = Eigen::Quaterniond(Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, -2, 0.5).normalized()));
  const Eigen::Vector3d v_flu(0.4, -1.1, 2.3);
  const Eigen::Quaterniond q = ned_frd_to_enu_flu(q_ned);
  expect_vec(q * v_flu, ned_to_enu(q_ned * flu_to_frd(v_flu)));
  expect_same_rotation(enu_flu_to_ned_frd(q), q_ned);
  EXPECT_GE(q.w(), 0.0);
}

TEST(Frames, YawConversions) {
  expect_angle(yaw_ned_to_enu(0.0), M_PI_2);         // north
  expect_angle(yaw_ned_to_enu(M_PI_2), 0.0);         // east
  expect_angle(yaw_ned_to_enu(M_PI), -M_PI_2);       // south
  expect_angle(yaw_ned_to_enu(-M_PI_2), M_PI);       // west
  expect_angle(yaw_enu_to_ned(M_PI / 4), M_PI / 4);  // north-east is 45 deg in both
  expect_angle(yaw_enu_to_ned(yaw_ned_to_enu(2.5)), 2.5);
  EXPECT_EQ(sim::frames::yaw_rate_ned_from_enu(0.3), -0.3);  // counter-clockwise is negative in NED
}

TEST(Frames, WrapAngle) {
  EXPECT_NEAR(wrap_angle(3 * M_PI), M_PI, kEps);
  EXPECT_NEAR(wrap_angle(-M_PI), M_PI, kEps);
  EXPECT_NEAR(wrap_angle(2 * M_PI + 0.1), 0.1, kEps);
  EXPECT_NEAR(wrap_angle(-0.1), -0.1, kEps);
}

}  // namespace
}  // namespace kestrel::fc
