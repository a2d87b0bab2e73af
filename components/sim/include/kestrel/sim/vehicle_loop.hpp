// The two conversions of the loop a PX4 vehicle runs between its trajectory setpoint and its
// motors: the position controller's input from the quadrotor's state, and the quadrotor's
// command from the controller's output (a zero thrust keeps the command's upright direction).
// VehicleAutopilot runs this loop; tests and the planner benchmark fly the controller directly.
#pragma once

#include "kestrel/sim/position_controller.hpp"
#include "kestrel/sim/quadrotor.hpp"

namespace kestrel::sim {

inline ControllerInput controller_input(const QuadrotorState& s) {
  ControllerInput in;
  in.position_m = s.position_m;
  in.velocity_mps = s.velocity_mps;
  in.acceleration_mps2 = s.acceleration_mps2;
  in.yaw_rad = s.yaw_rad;
  return in;
}

inline QuadrotorCommand quadrotor_command(const ControllerOutput& out) {
  QuadrotorCommand cmd;
  cmd.thrust = out.thrust_world.norm();
  if (cmd.thrust > 1e-9) cmd.thrust_direction_world = out.thrust_world / cmd.thrust;
  cmd.yaw_rad = out.yaw_rad;
  cmd.yaw_rate_radps = out.yaw_rate_radps;
  return cmd;
}

}  // namespace kestrel::sim
