#include "kestrel/planning/fsm_inputs.hpp"

#include <cmath>

namespace kestrel::planning {
namespace {

// Finite, at most timeout_s old and not more than that ahead of now (a clock off by more than
// the timeout is as untrustworthy as an old stamp).
bool fresh(double stamp_s, double now_s, double timeout_s) {
  return std::isfinite(stamp_s) && now_s - stamp_s <= timeout_s && stamp_s <= now_s + timeout_s;
}

}  // namespace

const char* InputAssessment::problem() const {
  if (!odometry_ok()) return "odometry invalid or stale";
  if (!map_fresh) return "local map missing or stale";
  if (!obstacles_ok()) return "moving obstacles missing or stale";
  return "";
}

InputAssessment assess_inputs(const FsmInputs& in, const ReplanConfig& config) {
  const double now = in.now_s;
  InputAssessment a;
  a.odometry_present = in.odometry.has_value();
  if (in.odometry) {
    const Odometry& o = *in.odometry;
    a.odometry_finite = all_finite(o.position) && all_finite(o.velocity);
    a.odometry_fresh = fresh(o.stamp_s, now, config.odometry_timeout_s);
    a.odometry_age_s = now - o.stamp_s;
  }
  a.map_present = in.grid != nullptr;
  if (in.grid) {
    // A map stamped ahead of now counts as fresh (its producer's clock runs ahead; the map is
    // as new as it gets).
    a.map_fresh = std::isfinite(in.grid_stamp_s) && now - in.grid_stamp_s <= config.map_timeout_s;
    a.map_age_s = now - in.grid_stamp_s;
  }
  a.obstacles_required = config.obstacles_required;
  a.obstacles_stamped = in.obstacles_stamp_s.has_value();
  if (in.obstacles_stamp_s) {
    a.obstacles_fresh = fresh(*in.obstacles_stamp_s, now, config.obstacles_timeout_s);
    a.obstacles_age_s = now - *in.obstacles_stamp_s;
  }
  a.commanded_present = in.commanded.has_value();
  if (in.commanded) {
    const CommandedState& c = *in.commanded;
    a.commanded_fresh = all_finite(c.position) && all_finite(c.velocity) && all_finite(c.acceleration) &&
                        std::isfinite(c.yaw_rad) && std::isfinite(c.yaw_rate_radps) &&
                        fresh(c.stamp_s, now, config.odometry_timeout_s);
    a.commanded_from_planner = c.from_planner;
  }
  if (in.vehicle) {
    a.vehicle_known = fresh(in.vehicle->stamp_s, now, config.vehicle_status_timeout_s);
    const FlightPhase phase = in.vehicle->phase;
    a.vehicle_on_ground = a.vehicle_known && (phase == FlightPhase::kGround || !in.vehicle->armed);
    a.vehicle_landing = a.vehicle_known && !a.vehicle_on_ground && phase == FlightPhase::kLanding;
    a.vehicle_airborne = a.vehicle_known && !a.vehicle_on_ground && phase == FlightPhase::kAirborne;
  }
  return a;
}

}  // namespace kestrel::planning
