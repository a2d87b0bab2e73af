// One setpoint of the stream the bridge sends the flight controller (world ENU, as published on
// vehicle/setpoint), and its MAVLink form: SET_POSITION_TARGET_LOCAL_NED in LOCAL_NED with
// position, velocity, acceleration feed-forward and yaw (and, if enabled, yaw rate).
#pragma once

#include <Eigen/Core>
#include <cstdint>

#include "kestrel/mavlink/messages.hpp"

namespace kestrel::fc {

// Mirrors kestrel_msgs/PositionSetpoint SOURCE_* (idl/kestrel_msgs/msg/PositionSetpoint.idl).
enum class SetpointSource : std::uint8_t { Trajectory = 0, Hold = 1, Brake = 2, Takeoff = 3, Land = 4 };
const char* to_string(SetpointSource s);

struct Setpoint {
  double stamp_s = 0.0;  // system clock: when it was sampled (= the time it is for)
  Eigen::Vector3d position = Eigen::Vector3d::Zero();      // m, ENU
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();      // m/s
  Eigen::Vector3d acceleration = Eigen::Vector3d::Zero();  // m/s^2
  double yaw_rad = 0.0;        // ENU
  double yaw_rate_radps = 0.0;
  std::uint32_t trajectory_id = 0;  // the trajectory it was sampled from (Trajectory source only)
  SetpointSource source = SetpointSource::Hold;
};

struct SetpointTarget {
  std::uint8_t system_id = 1;
  std::uint8_t component_id = 1;
  bool send_yaw_rate = true;  // false: yaw rate ignored (type_mask), yaw alone
};

mavlink::SetPositionTargetLocalNed to_mavlink(const Setpoint& s, std::uint32_t time_boot_ms,
                                              const SetpointTarget& target);

}  // namespace kestrel::fc
