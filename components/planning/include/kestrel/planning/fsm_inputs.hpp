// What the replan state machine is given each step (FsmInputs), and the one judgement of it that
// every decision of that step reads (InputAssessment): ReplanFsm::step computes it first, its
// brakes and plan starts read it, and kestrel-planner's health reports from it, so freshness is
// decided in one place.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <limits>
#include <optional>
#include <vector>

#include "kestrel/common/ellipsoid.hpp"
#include "kestrel/mapping/local_grid.hpp"
#include "kestrel/planning/replan_config.hpp"

namespace kestrel::planning {

struct Odometry {
  double stamp_s = 0.0;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
  double yaw_rad = 0.0;
};

// What the flight controller is being commanded right now (kestrel-fc-bridge's vehicle/setpoint).
// While the bridge flies its own rule (hold, take-off, brake) rather than one of this planner's
// trajectories, plans start from this state, so the bridge can switch to them without a jump.
struct CommandedState {
  double stamp_s = 0.0;  // when the setpoint was commanded
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
  Eigen::Vector3d acceleration = Eigen::Vector3d::Zero();
  double yaw_rad = 0.0;
  double yaw_rate_radps = 0.0;
  bool from_planner = false;  // a sample of one of this planner's trajectories
};

// kestrel-fc-bridge's flight phase; values are kestrel_msgs/VehicleStatus's PHASE_* constants.
enum class FlightPhase : uint8_t { kGround = 0, kTakingOff = 1, kAirborne = 2, kLanding = 3 };

// The vehicle as the bridge reports it (vehicle/status).
struct VehicleState {
  double stamp_s = 0.0;
  bool armed = false;
  FlightPhase phase = FlightPhase::kGround;
};

struct FsmInputs {
  double now_s = 0.0;
  std::optional<Odometry> odometry;                         // latest received, if any
  const mapping::LocalGrid* grid = nullptr;                 // latest local map, if any
  double grid_stamp_s = 0.0;
  // The latest moving obstacles (stamps inside). Not used when obstacles_stamp_s is set and stale.
  const std::vector<MovingEllipsoid>* obstacles = nullptr;
  // When the latest obstacle list was measured (its depth stamp); nullopt: none received yet, or
  // (in-process callers) obstacles known without a stamp.
  std::optional<double> obstacles_stamp_s;
  // Ignored when older than odometry_timeout_s, or when it samples one of this planner's
  // trajectories (from_planner: the planner's own trajectory is the exact continuation then).
  std::optional<CommandedState> commanded;
  // nullopt (never received, or in-process callers): the machine flies as it always did. Known
  // on the ground or landing: it rests (ReplanFsm).
  std::optional<VehicleState> vehicle;
};

// The step's inputs, judged once. A stamp is fresh when finite, at most its timeout old and (for
// odometry, obstacles and commands) not more than that in the future. Ages are now - stamp (NaN
// when there is no stamp).
struct InputAssessment {
  bool odometry_present = false;
  bool odometry_finite = false;  // position and velocity finite (false when absent)
  bool odometry_fresh = false;   // its stamp (false when absent)
  double odometry_age_s = std::numeric_limits<double>::quiet_NaN();
  bool map_present = false;
  bool map_fresh = false;
  double map_age_s = std::numeric_limits<double>::quiet_NaN();
  bool obstacles_required = false;  // ReplanConfig::obstacles_required
  bool obstacles_stamped = false;   // FsmInputs::obstacles_stamp_s given
  bool obstacles_fresh = false;
  double obstacles_age_s = std::numeric_limits<double>::quiet_NaN();
  bool commanded_present = false;
  bool commanded_fresh = false;  // every value finite and its stamp fresh (odometry_timeout_s)
  bool commanded_from_planner = false;
  // The vehicle's state, when known (younger than vehicle_status_timeout_s). On the ground: the
  // ground phase or disarmed; landing: the flight controller lands it. In either the bridge
  // follows no trajectory, and the machine rests.
  bool vehicle_known = false;
  bool vehicle_on_ground = false;
  bool vehicle_landing = false;
  bool vehicle_airborne = false;

  bool odometry_ok() const { return odometry_finite && odometry_fresh; }
  bool obstacles_ok() const { return !obstacles_required || obstacles_fresh; }
  // Plans need fresh odometry, a fresh map and, when required, a fresh obstacle list.
  bool plannable() const { return odometry_ok() && map_fresh && obstacles_ok(); }
  // The obstacle list may be used: fresh, or handed over without a stamp.
  bool obstacles_usable() const { return !obstacles_stamped || obstacles_fresh; }
  // The bridge flies a rule of its own (hold, take-off, brake): plans and brakes start from it.
  bool follows_commanded() const { return commanded_fresh && !commanded_from_planner; }
  bool vehicle_rests() const { return vehicle_on_ground || vehicle_landing; }
  // The first reason plannable() is false, as planner/status names it; "" when plannable.
  const char* problem() const;
};

InputAssessment assess_inputs(const FsmInputs& in, const ReplanConfig& config);

}  // namespace kestrel::planning
