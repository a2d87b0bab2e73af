// Test fixture: the position controller flying the quadrotor directly (no autopilot), the
// loop a PX4 vehicle runs between its trajectory setpoint and its motors.
#pragma once

#include "kestrel/sim/position_controller.hpp"
#include "kestrel/sim/quadrotor.hpp"
#include "kestrel/sim/vehicle_loop.hpp"

namespace kestrel::sim::test {

struct ClosedLoop {
  ClosedLoop(const QuadrotorParams& q, PositionControllerParams c, const Eigen::Vector3d& start_m)
      : quadrotor(q, start_m, 0.0), controller(with_hover_thrust(c, q)) {}

  static PositionControllerParams with_hover_thrust(PositionControllerParams c, const QuadrotorParams& q) {
    c.hover_thrust = q.hover_thrust();
    return c;
  }

  // One control + physics step; returns what the controller commanded.
  ControllerOutput step(const TrajectorySetpoint& setpoint, double dt_s) {
    ControllerOutput out;
    ok = controller.update(controller_input(quadrotor.state()), setpoint, dt_s, out) && ok;
    quadrotor.set_command(quadrotor_command(out));
    quadrotor.step(dt_s);
    return out;
  }

  const QuadrotorState& state() const { return quadrotor.state(); }

  Quadrotor quadrotor;
  PositionController controller;
  bool ok = true;  // every update() accepted its setpoint
};

inline TrajectorySetpoint hold_at(const Eigen::Vector3d& p, double yaw_rad = 0.0) {
  TrajectorySetpoint sp;
  sp.position_m = p;
  sp.yaw_rad = yaw_rad;
  return sp;
}

}  // namespace kestrel::sim::test
