// What the setpoint stream says at each tick: the sample of the rule in force. Rules are a
// checked trajectory (flight_trajectory.hpp), or hold / brake / take-off (motion_rules.hpp), or
// "track the vehicle" (hold wherever odometry puts it, so a later switch into OFFBOARD/GUIDED does
// not jump), or none (no stream). Nothing else can produce a setpoint.
//
// Trajectories: offer() queues one (replacing any queued one); once following is enabled and its
// start time has come, the next sample() switches to it -- unless its position at that moment is
// more than max_jump_m (or its velocity max_velocity_jump_mps) away from what the current rule
// commands then, in which case it is refused and the current rule goes on. A planner replan starts
// from the old trajectory's state, so the stream is continuous across the switch.
// At the end of a trajectory the generator keeps its end point (the bridge decides, through the
// failsafe machine, whether to hold it or brake: see bridge.hpp).
//
// Yaw: yaw.hpp's modes and rate limit apply to every rule; holds and brakes keep the heading.
// Not thread safe (the bridge holds it under its lock). Times are system-clock seconds.
#pragma once

#include <memory>
#include <optional>
#include <string>

#include "kestrel/fc/flight_trajectory.hpp"
#include "kestrel/fc/motion_rules.hpp"
#include "kestrel/fc/odometry_converter.hpp"
#include "kestrel/fc/setpoint.hpp"
#include "kestrel/fc/yaw.hpp"

namespace kestrel::fc {

struct GeneratorConfig {
  YawConfig yaw;
  double brake_deceleration_mps2 = 2.0;
  double max_jump_m = 0.5;              // a trajectory further than this from the current setpoint is refused
  double max_velocity_jump_mps = 1.0;   // likewise for velocity
  void validate() const;
};

enum class RuleKind { None, TrackVehicle, Hold, Brake, Takeoff, Trajectory };
const char* to_string(RuleKind k);

class SetpointGenerator {
 public:
  explicit SetpointGenerator(GeneratorConfig config);

  // Rules take effect at once; the vehicle odometry (may be null) seeds positions and headings.
  void stop();
  void track_vehicle();
  void hold(const Eigen::Vector3d& position);
  // Brakes from the state the current rule commands at now (a trajectory's exact sample); a hold
  // or a brake already under way is kept. With no commanded state, brakes from the odometry.
  void brake(double now_s, const VehicleOdometry* odometry);
  void takeoff(const Eigen::Vector3d& from, double target_z_m, double now_s, double climb_rate_mps);

  void offer(std::shared_ptr<const FlightTrajectory> trajectory);
  void clear_pending() { pending_.reset(); }
  void set_following(bool following) { following_ = following; }
  bool following() const { return following_; }

  struct Tick {
    std::optional<Setpoint> setpoint;   // none while the rule is None (or no odometry to track)
    bool switched = false;              // switched to a new trajectory in this tick
    std::string refused;                // a queued trajectory refused in this tick (jump), with why
  };
  // Switches to the queued trajectory if it is due (no setpoint): lets the caller judge the new
  // state before sampling. sample() does the same first.
  Tick advance(double now_s, const VehicleOdometry* odometry);
  Tick sample(double now_s, const VehicleOdometry* odometry);

  // What the current rule commands at now (no yaw, no side effects); nullopt for None/TrackVehicle.
  std::optional<Kinematics> commanded(double now_s) const;

  RuleKind rule() const { return rule_; }
  const std::shared_ptr<const FlightTrajectory>& active() const { return active_; }
  const std::shared_ptr<const FlightTrajectory>& pending() const { return pending_; }
  const std::optional<Setpoint>& last() const { return last_; }
  const GeneratorConfig& config() const { return config_; }

 private:
  void try_switch(double now_s, const VehicleOdometry* odometry, Tick* tick);
  YawTarget yaw_target(double now_s, const Kinematics& k, const VehicleOdometry* odometry) const;
  void seed_yaw(const VehicleOdometry* odometry);

  GeneratorConfig config_;
  RuleKind rule_ = RuleKind::None;
  bool following_ = false;
  Eigen::Vector3d hold_point_ = Eigen::Vector3d::Zero();
  std::optional<BrakeRule> brake_;
  std::optional<TakeoffRule> takeoff_;
  std::shared_ptr<const FlightTrajectory> active_, pending_;
  YawRateLimiter yaw_;
  std::optional<Setpoint> last_;
};

}  // namespace kestrel::fc
