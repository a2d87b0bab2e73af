// The simulated vehicle's flight logic: what PX4's commander (arming, modes, offboard-loss
// failsafe), navigator (takeoff, hold, land) and land detector do around the position
// controller and the quadrotor. Simulator issue, items 4 and 5; the MAVLink side is
// fc_endpoint.hpp. World frame ENU, body FLU, SI units; the clock is its own: time since boot,
// advanced only by step(). Deterministic. Not thread safe: one thread steps it and feeds it.
//
// Modes: AUTO.LOITER (boot mode, "Hold"), POSCTL (no sticks: holds like Hold), AUTO.TAKEOFF
// (climb to the target, then Hold), AUTO.LAND (descend, auto-disarm after touchdown), OFFBOARD
// (track the latest setpoint; needs a stream before the switch; a gap > offboard_loss_timeout_s
// falls back to Hold, as PX4's offboard-loss failsafe does; landed, it takes off only for a
// setpoint above it or climbing, as PX4). Mode changes are always accepted
// while disarmed, as in PX4 (arming then checks the offboard stream).
#pragma once

#include <cstdint>
#include <deque>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "kestrel/sim/position_controller.hpp"
#include "kestrel/sim/quadrotor.hpp"
#include "kestrel/sim/vehicle_battery.hpp"
#include "kestrel/sim/vehicle_params.hpp"

namespace kestrel::sim {

enum class FlightMode { kPosctl, kAutoTakeoff, kAutoLoiter, kAutoLand, kOffboard };
enum class LandedState { kOnGround, kTakeoff, kInAir, kLanding };
// MAV_RESULT's meanings: TemporarilyRejected = not now (PX4's answer to refused arming and
// mode changes), Denied = never with these parameters, Unsupported = not simulated.
enum class CommandResult { kAccepted, kTemporarilyRejected, kDenied, kUnsupported, kFailed };
const char* to_string(FlightMode mode);

struct AutopilotEvent {  // a STATUSTEXT-worthy event
  enum class Severity { kInfo, kWarning, kCritical };
  Severity severity = Severity::kInfo;
  std::string text;  // at most 50 characters (one STATUSTEXT)
};

struct AutopilotCounters {
  std::uint64_t setpoints_accepted = 0;
  std::uint64_t setpoints_invalid = 0;   // failed setpoint_is_valid()
  std::uint64_t offboard_losses = 0;     // offboard-loss failsafes
  std::uint64_t auto_disarms = 0;
};

class VehicleAutopilot {
 public:
  // Disarmed, landed, in AUTO.LOITER at spawn_position_m (z ≥ 0). Throws on bad params.
  VehicleAutopilot(const VehicleParams& params, const Eigen::Vector3d& spawn_position_m, double spawn_yaw_rad);

  void step(double dt_s);  // one control + physics step; 0 < dt ≤ 5 ms (std::invalid_argument)

  CommandResult arm(bool force);     // force skips the checks (PX4: param2 = 21196)
  CommandResult disarm(bool force);  // force also in the air: the motors stop and it falls
  CommandResult takeoff(double altitude_above_home_m);  // NaN: params.takeoff_altitude_m
  CommandResult land();
  CommandResult set_mode(FlightMode mode);
  // An offboard setpoint (world ENU) arriving now; false when invalid (counted, not a keepalive).
  bool submit_offboard_setpoint(const TrajectorySetpoint& setpoint);
  bool offboard_available() const;  // the stream is fast and fresh enough for OFFBOARD

  std::uint64_t time_us() const { return time_us_; }
  double time_s() const { return static_cast<double>(time_us_) * 1e-6; }
  bool armed() const { return armed_; }
  FlightMode mode() const { return mode_; }
  bool landed() const { return landed_; }
  LandedState landed_state() const;
  const Eigen::Vector3d& home_position_m() const { return home_m_; }
  const Eigen::Vector3d& spawn_position_m() const { return spawn_m_; }
  const Quadrotor& quadrotor() const { return quadrotor_; }
  const Battery& battery() const { return battery_; }
  const VehicleParams& params() const { return params_; }
  const TrajectorySetpoint& active_setpoint() const { return active_setpoint_; }  // tracked last step
  const AutopilotCounters& counters() const { return counters_; }
  std::vector<AutopilotEvent> take_events();  // events since the last call, oldest first

 private:
  bool stream_fresh() const;
  bool wants_takeoff(const TrajectorySetpoint& sp) const;
  void enter_hold(FlightMode mode);
  void disarm_now(const char* reason);
  TrajectorySetpoint mode_setpoint() const;
  void update_landed(double dt_s);
  void event(AutopilotEvent::Severity severity, std::string text);

  VehicleParams params_;
  Quadrotor quadrotor_;
  PositionController controller_;
  Battery battery_;
  std::uint64_t time_us_ = 0;
  bool armed_ = false;
  FlightMode mode_ = FlightMode::kAutoLoiter;
  bool landed_ = true;
  bool flown_since_arming_ = false;
  double ground_contact_s_ = 0.0;
  bool battery_low_warned_ = false;
  bool battery_critical_warned_ = false;
  std::uint64_t armed_at_us_ = 0;
  std::uint64_t landed_at_us_ = 0;
  Eigen::Vector3d spawn_m_;
  Eigen::Vector3d home_m_;
  Eigen::Vector3d target_m_;  // hold point, takeoff target, or land point (z unused)
  double target_yaw_rad_ = 0.0;
  TrajectorySetpoint offboard_setpoint_;
  std::deque<std::uint64_t> setpoint_times_us_;  // arrival times of the last offboard_min_setpoints
  TrajectorySetpoint active_setpoint_;
  AutopilotCounters counters_;
  std::vector<AutopilotEvent> events_;
};

}  // namespace kestrel::sim
