// What an operator's tools send to and read from a vehicle, as plain types: kestrel_msgs'
// VehicleCommand, VehicleCommandAck and VehicleStatus, and nav_msgs/Odometry, without DDS
// (the conversions are in kestrel_mission_msgs, mission_msgs.hpp). Values of the enums are the
// messages' constants.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <string>

namespace kestrel::mission {

enum class VehicleCommandKind : uint8_t {
  kArm = 1,
  kDisarm = 2,
  kTakeoff = 3,
  kLand = 4,
  kHold = 5,
  kStartFollowing = 6,
  kStopFollowing = 7,
};
const char* to_string(VehicleCommandKind c);  // "ARM", "TAKEOFF", …

struct CommandRequest {
  uint32_t request_id = 0;
  VehicleCommandKind command = VehicleCommandKind::kArm;
  float altitude_m = 0.0f;  // TAKEOFF only
};

enum class AckResult : uint8_t {
  kAccepted = 0,
  kTemporarilyRejected = 1,
  kDenied = 2,
  kUnsupported = 3,
  kFailed = 4,
  kInProgress = 5,
  kTimeout = 100,
  kNoLink = 101,
  kRefused = 102,
};

struct CommandAck {
  uint32_t request_id = 0;
  AckResult result = AckResult::kInProgress;
  std::string message;
};

// The bridge's own flight phase (VehicleStatus PHASE_*).
enum class FlightPhase : uint8_t { kGround = 0, kTakingOff = 1, kAirborne = 2, kLanding = 3 };

struct VehicleState {
  bool link_up = false;
  bool armed = false;
  FlightPhase phase = FlightPhase::kGround;
  std::string mode;
};

struct VehicleOdometry {
  double stamp_s = 0.0;  // the system clock, as every stamp
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();   // world ENU
  Eigen::Vector3d velocity_mps = Eigen::Vector3d::Zero();  // world ENU
};

}  // namespace kestrel::mission
