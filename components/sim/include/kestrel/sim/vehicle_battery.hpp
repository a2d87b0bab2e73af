// The simulated flight battery behind SYS_STATUS: charge drains with the current the motors
// draw, and the voltage sags with it, so the stack's battery handling sees realistic numbers.
//
// Current: I = idle + hover·(T/T_hover)^1.5 while armed (momentum theory: rotor power grows
// with thrust^1.5 at fixed disc area), idle alone when disarmed. Open-circuit voltage is linear
// in the remaining charge between empty and full cell voltages; terminal voltage = OCV − I·R.
// Deterministic, explicit time. Not thread safe.
#pragma once

namespace kestrel::sim {

struct BatteryParams {
  int cells = 4;                        // series cells (4S LiPo)
  double capacity_mah = 2200.0;
  double cell_full_v = 4.2;
  double cell_empty_v = 3.5;
  double internal_resistance_ohm = 0.02;  // whole pack
  double hover_current_a = 14.0;          // motors at hover thrust
  double idle_current_a = 0.8;            // flight controller, receiver, companion computer
  double initial_remaining = 1.0;         // fraction at boot
  double low_remaining = 0.15;            // below: arming refused (PX4 BAT_LOW_THR)
  double critical_remaining = 0.07;       // below: warning (PX4 BAT_CRIT_THR)
  void validate() const;                  // std::invalid_argument naming the first bad field
};

class Battery {
 public:
  explicit Battery(const BatteryParams& params);  // throws on bad params

  // thrust_ratio = actual thrust / hover thrust (ignored when not armed).
  void step(double dt_s, bool armed, double thrust_ratio);

  double remaining() const { return remaining_; }  // fraction [0, 1]
  double current_a() const { return current_a_; }
  double voltage_v() const;
  const BatteryParams& params() const { return params_; }

 private:
  BatteryParams params_;
  double remaining_;
  double current_a_;
};

}  // namespace kestrel::sim
