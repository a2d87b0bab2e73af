// A planner trajectory (kestrel_msgs/BsplineTrajectory as kestrel::trajectory::Trajectory) checked
// and ready to sample. Sampling is the planner library's own evaluation (UniformBspline, paper
// §IV-B), so the bridge flies exactly the curve the planner optimised.
//
// check_trajectory() refuses, with a code and one readable line:
//   non-finite      a NaN/inf control point, knot span or start time
//   bad-shape       degree outside [1, 7], too few control points, yaw count mismatch
//   too-old         starts more than max_start_age_s before its arrival, or has already ended
//   too-early       starts more than max_start_lead_s after its arrival
//   too-long        longer than max_duration_s
//   too-fast        a velocity/acceleration control point above the limits (the curve lies in the
//                   convex hull of its derivative control points, so the curve cannot exceed them)
//   outside-fence   a control point outside the geofence (the curve lies in their convex hull)
// Immutable once made: safe to share between threads.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "kestrel/fc/geofence.hpp"
#include "kestrel/fc/motion_rules.hpp"
#include "kestrel/trajectory/trajectory.hpp"

namespace kestrel::fc {

struct TrajectoryLimits {
  double max_start_age_s = 0.5;
  double max_start_lead_s = 2.0;
  double max_duration_s = 300.0;
  double max_velocity_mps = 3.0;
  double max_acceleration_mps2 = 6.0;
  double rest_speed_mps = 0.05;  // an end slower than this is "at rest": the bridge holds it
  void validate() const;
};

enum class TrajectoryRefusal { None, NonFinite, BadShape, TooOld, TooEarly, TooLong, TooFast, OutsideFence, Jump };
const char* to_string(TrajectoryRefusal r);

class FlightTrajectory {
 public:
  uint32_t id() const { return id_; }
  double start_time() const { return position_.start_time(); }
  double end_time() const { return position_.end_time(); }
  double received_time() const { return received_s_; }
  bool ends_at_rest() const { return ends_at_rest_; }
  bool has_yaw() const { return yaw_.has_value(); }

  Kinematics sample(double t_s) const;   // clamped to [start, end]
  double yaw(double t_s) const;          // has_yaw() only: rad, ENU
  double yaw_rate(double t_s) const;     // rad/s
  const trajectory::UniformBspline& position_spline() const { return position_; }

 private:
  friend struct TrajectoryCheck check_trajectory(const trajectory::Trajectory&, double, const TrajectoryLimits&,
                                                 const Geofence&);
  FlightTrajectory(uint32_t id, trajectory::UniformBspline position, std::optional<trajectory::ScalarBspline> yaw,
                   double received_s, bool ends_at_rest)
      : id_(id), position_(std::move(position)), yaw_(std::move(yaw)), received_s_(received_s),
        ends_at_rest_(ends_at_rest) {}
  uint32_t id_;
  trajectory::UniformBspline position_;
  std::optional<trajectory::ScalarBspline> yaw_;
  double received_s_;
  bool ends_at_rest_;
};

struct TrajectoryCheck {
  std::shared_ptr<const FlightTrajectory> trajectory;  // null when refused
  TrajectoryRefusal refusal = TrajectoryRefusal::None;
  std::string message;  // "trajectory 7 refused (too-fast): velocity control point 4 is 5.2 m/s > 3.0"
};

// received_s: system-clock time of arrival. Never throws on bad data.
TrajectoryCheck check_trajectory(const trajectory::Trajectory& t, double received_s, const TrajectoryLimits& limits,
                                 const Geofence& fence);

}  // namespace kestrel::fc
