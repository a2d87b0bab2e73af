// The vehicle's state from the flight controller's MAVLink stream, in Kestrel's frames: ODOMETRY
// (331) when the FC sends it, else LOCAL_POSITION_NED (32) combined with the latest
// ATTITUDE_QUATERNION (31). NED/FRD become ENU/FLU (kestrel/sim/fc_endpoint_frames.hpp); the FC's timestamps become
// system-clock stamps (clock_mapper.hpp). One sample comes out per position message, so
// vehicle/odometry runs at the FC's rate.
//
// ODOMETRY: frame_id LOCAL_NED or LOCAL_FRD (taken as the FC's local frame either way);
// child_frame_id BODY_FRD (velocity in the body, as PX4 sends it) or LOCAL_NED/LOCAL_FRD (velocity
// in the local frame). Other frames, non-finite values and quaternions far from unit norm are
// dropped and counted. While ODOMETRY arrives (within odometry_absent_after_s), LOCAL_POSITION_NED
// is ignored, so the two paths never interleave.
//
// Not thread safe.
#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <optional>

#include "kestrel/fc/clock_mapper.hpp"
#include "kestrel/mavlink/messages.hpp"

namespace kestrel::fc {

// nav_msgs/Odometry's content: pose of body (FLU) in world (ENU); twist in the body frame.
struct VehicleOdometry {
  double stamp_s = 0.0;  // system clock
  Eigen::Vector3d position_enu = Eigen::Vector3d::Zero();       // m
  Eigen::Quaterniond q_enu_flu = Eigen::Quaterniond::Identity();
  Eigen::Vector3d velocity_enu = Eigen::Vector3d::Zero();       // m/s, world frame
  Eigen::Vector3d velocity_flu = Eigen::Vector3d::Zero();       // m/s, body frame
  Eigen::Vector3d angular_velocity_flu = Eigen::Vector3d::Zero();  // rad/s, body frame
  bool from_odometry_message = true;  // false: LOCAL_POSITION_NED + ATTITUDE_QUATERNION
  std::uint8_t reset_counter = 0;     // ODOMETRY's estimator reset counter
};

struct OdometryConverterConfig {
  double odometry_absent_after_s = 0.5;  // no ODOMETRY for this long: use LOCAL_POSITION_NED
  double max_attitude_age_s = 0.1;       // attitude older than this (FC clock) is not combined
  void validate() const;
};

struct OdometryCounters {
  std::uint64_t odometry_messages = 0;
  std::uint64_t local_position_messages = 0;
  std::uint64_t attitude_messages = 0;
  std::uint64_t samples = 0;             // VehicleOdometry produced
  std::uint64_t rejected_non_finite = 0;
  std::uint64_t rejected_quaternion = 0;  // norm not within 1 +- 0.1
  std::uint64_t rejected_frame = 0;       // unsupported frame_id / child_frame_id
  std::uint64_t no_attitude = 0;          // LOCAL_POSITION_NED without a recent attitude
  std::uint64_t estimator_resets = 0;     // reset_counter changes
};

class OdometryConverter {
 public:
  explicit OdometryConverter(OdometryConverterConfig config = {}, ClockMapperConfig clock = {});

  // t_received_s: system clock when the frame's bytes arrived (minus serial transmission time).
  std::optional<VehicleOdometry> on_odometry(const mavlink::Odometry& m, double t_received_s);
  std::optional<VehicleOdometry> on_local_position(const mavlink::LocalPositionNed& m, double t_received_s);
  void on_attitude(const mavlink::AttitudeQuaternion& m, double t_received_s);

  const OdometryCounters& counters() const { return counters_; }
  const ClockMapper& clock() const { return clock_; }

 private:
  OdometryConverterConfig config_;
  ClockMapper clock_;
  OdometryCounters counters_;
  double last_odometry_received_s_ = -1e18;
  bool have_reset_counter_ = false;
  std::uint8_t reset_counter_ = 0;
  std::optional<mavlink::AttitudeQuaternion> attitude_;
};

}  // namespace kestrel::fc
