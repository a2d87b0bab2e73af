// kestrel-planner's message conversions: the wire types of its topics <-> the planner library's
// plain structs (components/planning/README.md, "The process"). Conversions from the wire check
// what a malformed or hostile message could get wrong and return "" or a one-line reason (then
// *out is unspecified) instead of throwing; conversions to the wire cannot fail.
// Includes generated message headers (Fast CDR only, no Fast DDS). Stateless, thread safe.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "geometry_msgs/msg/PoseStamped.h"
#include "kestrel/common/ellipsoid.hpp"
#include "kestrel/mapping/local_grid.hpp"
#include "kestrel/planning/replan_fsm.hpp"
#include "kestrel/planning/trajectory_types.hpp"
#include "kestrel_msgs/msg/BsplineTrajectory.h"
#include "kestrel_msgs/msg/LocalMap.h"
#include "kestrel_msgs/msg/ObstacleArray.h"
#include "kestrel_msgs/msg/PlannerStatus.h"
#include "kestrel_msgs/msg/PositionSetpoint.h"
#include "kestrel_msgs/msg/VehicleStatus.h"
#include "nav_msgs/msg/Odometry.h"

namespace kestrel::planning::msgs {

inline constexpr const char* kWorldFrame = "world";

// vehicle/odometry as kestrel-fc-bridge publishes it: pose of base_link (FLU) in world (ENU),
// twist in base_link. Out: position, velocity rotated into the world, yaw (ENU, from +x toward
// +y), the header stamp. Refused: non-finite values, a quaternion whose norm is off 1 by more
// than 10 %, a frame other than "world" (or empty).
std::string from_msg(const nav_msgs::msg::Odometry& msg, Odometry* out);

// map/local -> the mapping library's LocalGrid and its stamp. Sizes, geometry and bitset lengths
// are checked before anything is allocated; grids over max_voxels are refused.
std::string from_msg(const kestrel_msgs::msg::LocalMap& msg, std::size_t max_voxels,
                     std::shared_ptr<const mapping::LocalGrid>* grid, double* stamp_s);

struct ObstacleList {
  double stamp_s = 0.0;                     // the list's header stamp: its depth image's stamp
  std::vector<MovingEllipsoid> ellipsoids;  // stamped with stamp_s
  int skipped_static = 0;                   // CLASS_STATIC obstacles: the map has them
};
// perception/obstacles -> moving ellipsoids. Each semi-axis is inflated by the message's
// inflation_m or min_inflation_m, whichever is larger (a non-finite or negative inflation_m
// counts as 0). Non-finite positions, velocities, axes or orientations are passed on for
// sanitize_obstacles() to repair or drop and count; a zero or non-finite quaternion becomes a
// non-finite rotation (repaired there into the enclosing sphere). Refused as a whole: a frame
// other than "world" (or empty), a zero stamp.
std::string from_msg(const kestrel_msgs::msg::ObstacleArray& msg, double min_inflation_m, ObstacleList* out);

// planner/goal: the position in the frame "world" (or empty). A non-finite position is passed on:
// the state machine refuses it and says so in planner/status.
std::string from_msg(const geometry_msgs::msg::PoseStamped& msg, Eigen::Vector3d* goal);

struct Setpoint {
  CommandedState state;  // from_planner left false: the caller knows which ids are its own
  uint32_t trajectory_id = 0;
  bool from_trajectory = false;  // source SOURCE_TRAJECTORY
};
// vehicle/setpoint (kestrel-fc-bridge). Refused: non-finite values, a frame other than "world"
// (or empty), an unknown source.
std::string from_msg(const kestrel_msgs::msg::PositionSetpoint& msg, Setpoint* out);

// vehicle/status (kestrel-fc-bridge): armed, the flight phase and the header stamp. Refused: an
// unknown flight phase.
std::string from_msg(const kestrel_msgs::msg::VehicleStatus& msg, VehicleState* out);

// planner/trajectory: header.stamp = obstacles_stamp_s (the depth stamp of the newest obstacle
// list the plan used; 0 when none), frame "world"; start_time on the system clock.
void to_msg(const Trajectory& trajectory, double obstacles_stamp_s, kestrel_msgs::msg::BsplineTrajectory* msg);
// planner/status, stamped now_s.
void to_msg(const PlannerStatusReport& status, double now_s, kestrel_msgs::msg::PlannerStatus* msg);

}  // namespace kestrel::planning::msgs
