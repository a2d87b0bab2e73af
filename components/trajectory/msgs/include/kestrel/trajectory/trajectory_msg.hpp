// kestrel_msgs/BsplineTrajectory <-> kestrel::trajectory::Trajectory: the one conversion the
// planner (writer), the flight-controller bridge (reader), the mission judge and the tests share.
// Field for field; the header is the caller's (the planner stamps it with the depth stamp of the
// obstacles it planned on). from_msg does not validate: a reader checks the curve before it flies
// it (kestrel-fc-bridge: fc/flight_trajectory.hpp). Includes generated message headers (Fast CDR
// only, no Fast DDS). Stateless, thread safe.
#pragma once

#include "kestrel/trajectory/trajectory.hpp"
#include "kestrel_msgs/msg/BsplineTrajectory.h"

namespace kestrel::trajectory {

Trajectory from_msg(const kestrel_msgs::msg::BsplineTrajectory& msg);

// Every field but the header, which *msg keeps.
void to_msg(const Trajectory& trajectory, kestrel_msgs::msg::BsplineTrajectory* msg);

}  // namespace kestrel::trajectory
