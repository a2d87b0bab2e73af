#include "kestrel/planning/planner_parameters.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace kestrel::planning {

PlannerParameters load_planner_parameters(const Config& root) {
  PlannerParameters out;
  PlannerConfig& p = out.planner;
  ReplanConfig& r = out.replan;

  const double v_max = root.get_double("limits.max_velocity_mps", 0.1, 20.0);
  const double a_max = root.get_double("limits.max_acceleration_mps2", 0.1, 30.0);
  const double z_min = root.get_double("limits.min_altitude_m", -100.0, 100.0);
  const double z_max = root.get_double("limits.max_altitude_m", -100.0, 100.0);
  if (!(z_min < z_max)) root.fail("limits.min_altitude_m", "must be below limits.max_altitude_m");

  auto& s = p.search;
  s.max_velocity_mps = v_max;
  s.max_acceleration_mps2 = a_max;
  s.acc_samples_per_axis = root.get_int("search.acc_samples_per_axis", 3, 11);
  if (s.acc_samples_per_axis % 2 == 0) root.fail("search.acc_samples_per_axis", "must be odd");
  s.primitive_durations_s = root.get<std::vector<double>>("search.primitive_durations_s");
  if (s.primitive_durations_s.empty()) root.fail("search.primitive_durations_s", "needs at least one duration");
  for (double d : s.primitive_durations_s)
    if (!(d > 0.0 && d <= 5.0)) root.fail("search.primitive_durations_s", "each duration must be in (0, 5] s");
  s.rho = root.get_double("search.rho", 1e-3, 1e6);
  s.heuristic_weight = root.get_double("search.heuristic_weight", 1.0, 100.0);
  s.resolution_m = root.get_double("search.resolution_m", 0.01, 5.0);
  s.time_resolution_s = root.get_double("search.time_resolution_s", 0.0, 10.0);
  s.horizon_m = root.get_double("search.horizon_m", 0.5, 100.0);
  s.goal_tolerance_m = root.get_double("search.goal_tolerance_m", 0.01, 5.0);
  s.shot_distance_m = root.get_double("search.shot_distance_m", 0.01, 100.0);
  s.shot_refinement_expansions = root.get_int("search.shot_refinement_expansions", 0, 1000000);
  s.check_step_m = root.get_double("search.check_step_m", 0.01, 1.0);
  s.max_expansions = root.get_int("search.max_expansions", 1, 10000000);
  s.max_nodes = root.get_int("search.max_nodes", 2, 10000000);
  p.search_clearance_m = root.get_double("search.dynamic_clearance_m", 0.0, 5.0);
  s.check_dynamic = root.get<bool>("search.use_moving_obstacles");

  const bool unknown_is_occupied = root.get<bool>("map.unknown_is_occupied");
  s.unknown_is_occupied = unknown_is_occupied;
  r.map_timeout_s = root.get_double("map.timeout_s", 0.01, 60.0);
  const std::vector<double> bmin = root.get_doubles("map.bounds_min_m", 3);
  const std::vector<double> bmax = root.get_doubles("map.bounds_max_m", 3);
  r.bounds_min_m = Eigen::Vector3d(bmin[0], bmin[1], bmin[2]);
  r.bounds_max_m = Eigen::Vector3d(bmax[0], bmax[1], bmax[2]);
  r.bound_predictions = root.get<bool>("map.bound_predictions");
  p.bound_growth_max_m = root.get_double("map.bound_prediction_growth_max_m", 0.0, 100.0);
  p.bound_reflect = root.get<bool>("map.bound_prediction_reflect");
  if (!(r.bounds_min_m.array() < r.bounds_max_m.array()).all())
    root.fail("map.bounds_min_m", "must be below map.bounds_max_m on every axis");
  // The flight box: the map bounds less a margin horizontally (walkers turn at the walls), the
  // altitude band within them vertically.
  const double margin = root.get_double("map.bounds_margin_m", 0.0, 100.0);
  s.box_min_xy = r.bounds_min_m.head<2>().array() + margin;
  s.box_max_xy = r.bounds_max_m.head<2>().array() - margin;
  if (!(s.box_min_xy.array() < s.box_max_xy.array()).all()) root.fail("map.bounds_margin_m", "leaves no room inside the bounds");
  s.min_altitude_m = std::max(z_min, r.bounds_min_m.z());
  s.max_altitude_m = std::min(z_max, r.bounds_max_m.z());
  if (!(s.min_altitude_m < s.max_altitude_m))
    root.fail("limits.min_altitude_m", "the altitude band does not overlap map.bounds_min_m/bounds_max_m in z");

  auto& o = p.optimizer;
  o.max_velocity_mps = v_max;
  o.max_acceleration_mps2 = a_max;
  p.num_control_points = root.get_int("optimization.control_points", 7, 200);
  p.min_knot_span_s = root.get_double("optimization.min_knot_span_s", 0.005, 1.0);
  o.lambda_feasibility = root.get_double("optimization.lambda_feasibility", 0.0, 1e12);
  o.lambda_static = root.get_double("optimization.lambda_static", 0.0, 1e12);
  o.lambda_dynamic = root.get_double("optimization.lambda_dynamic", 0.0, 1e12);
  p.cost_clearance_m = root.get_double("optimization.dynamic_clearance_m", 0.0, 5.0);
  o.dynamic_pair_margin_m = root.get_double("optimization.dynamic_pair_margin_m", 0.0, 10.0);
  o.use_dynamic_cost = root.get<bool>("optimization.use_moving_obstacles");
  o.max_iterations = root.get_int("optimization.max_iterations", 1, 100000);
  o.gradient_tolerance = root.get_double("optimization.gradient_tolerance", 1e-12, 0.5);
  o.cost_tolerance = root.get_double("optimization.cost_tolerance", 0.0, 1.0);
  o.max_rounds = root.get_int("optimization.max_rounds", 1, 100);
  o.weight_growth = root.get_double("optimization.weight_growth", 1.0, 1000.0);
  o.feasibility_tolerance = root.get_double("optimization.feasibility_tolerance", 1.0, 2.0);
  o.anchors.clearance_m = root.get_double("optimization.anchors.clearance_m", 0.0, 2.0);
  o.anchors.search_margin_m = root.get_double("optimization.anchors.search_margin_m", 0.1, 20.0);
  o.anchors.max_expansions = root.get_int("optimization.anchors.max_expansions", 1, 10000000);
  o.anchors.max_anchors_per_point = root.get_int("optimization.anchors.max_per_control_point", 1, 100);
  o.anchors.unknown_is_occupied = unknown_is_occupied;

  auto& c = p.check;
  c.time_step_s = root.get_double("check.time_step_s", 0.001, 0.5);
  c.min_altitude_m = s.min_altitude_m;
  c.max_altitude_m = s.max_altitude_m;
  c.box_min_xy = s.box_min_xy;
  c.box_max_xy = s.box_max_xy;
  c.unknown_is_occupied = unknown_is_occupied;
  c.check_dynamic = root.get<bool>("check.use_moving_obstacles");
  p.check_clearance_m = root.get_double("check.dynamic_clearance_m", 0.0, 5.0);
  p.prediction_horizon_s = root.get_double("check.prediction_horizon_s", 0.1, 60.0);
  p.prediction_growth_mps = root.get_double("check.prediction_growth_mps", 0.0, 10.0);
  p.uncertainty.velocity_sigmas = root.get_double("check.velocity_uncertainty_sigmas", 0.0, 10.0);
  p.uncertainty.sigma_horizon_s = root.get_double("check.velocity_uncertainty_horizon_s", 0.0, 60.0);
  p.uncertainty.max_m = root.get_double("check.uncertainty_growth_max_m", 0.0, 100.0);
  p.hold_check_s = root.get_double("check.hold_s", 0.0, 60.0);

  r.period_s = root.get_double("replan.period_s", 0.01, 10.0);
  r.latency_s = root.get_double("replan.latency_s", 0.0, 0.99);
  r.max_tracking_error_m = root.get_double("replan.max_tracking_error_m", 0.01, 100.0);
  r.no_replan_distance_m = root.get_double("replan.no_replan_distance_m", 0.0, 100.0);
  r.fresh_obstacles_wait_s = root.get_double("replan.fresh_obstacles_wait_s", 0.0, 10.0);
  if (r.fresh_obstacles_wait_s > r.period_s) root.fail("replan.fresh_obstacles_wait_s", "must not exceed replan.period_s");
  r.goal_tolerance_m = root.get_double("goal.tolerance_m", 0.01, 10.0);
  r.goal_speed_tolerance_mps = root.get_double("goal.speed_tolerance_mps", 0.01, 10.0);
  r.local_target_distance_m = root.get_double("local_target.distance_m", 0.5, 100.0);
  if (r.local_target_distance_m > s.horizon_m) root.fail("local_target.distance_m", "must not exceed search.horizon_m");
  r.emergency_timeout_s = root.get_double("emergency.timeout_s", 0.0, 10.0);
  r.brake.deceleration_mps2 = root.get_double("emergency.brake_deceleration_mps2", 0.1, 50.0);
  r.brake.max_control_acceleration_mps2 = root.get_double("emergency.max_control_acceleration_mps2", 0.5, 100.0);
  r.escape_horizon_m = root.get_double("emergency.escape_horizon_m", 0.0, 100.0);
  r.escape_shrink_m = root.get_double("emergency.escape_shrink_m", 0.0, 2.0);
  r.escape_max_expansions = root.get_int("emergency.escape_max_expansions", 1, 10000000);
  r.odometry_timeout_s = root.get_double("odometry.timeout_s", 0.01, 10.0);
  r.obstacles.min_semi_axis_m = root.get_double("obstacles.min_semi_axis_m", 0.01, 10.0);
  r.obstacles.inflation_m = root.get_double("obstacles.inflation_m", 0.0, 5.0);
  r.obstacles.max_speed_mps = root.get_double("obstacles.max_speed_mps", 0.1, 100.0);
  r.obstacles_timeout_s = root.get_double("obstacles.timeout_s", 0.01, 60.0);
  r.yaw.enabled = root.get<bool>("yaw.enabled");
  r.yaw.max_rate_radps = root.get_double("yaw.max_rate_radps", 0.01, 20.0);
  r.yaw.min_speed_mps = root.get_double("yaw.min_speed_mps", 0.0, 10.0);
  r.yaw.turn_first_rad = root.get_double("yaw.turn_first_deg", 0.0, 180.0) * M_PI / 180.0;

  auto& pr = out.process;
  pr.step_rate_hz = root.get_double("process.step_rate_hz", 1.0, 1000.0);
  if (pr.step_rate_hz * r.period_s < 1.0 - 1e-9)
    root.fail("process.step_rate_hz", "must be at least 1 / replan.period_s (the replans ride on the steps)");
  pr.status_rate_hz = root.get_double("process.status_rate_hz", 2.0, 100.0);
  pr.plan_from_setpoints = root.get<bool>("process.plan_from_setpoints");
  pr.obstacles_required = root.get<bool>("process.obstacles_required");
  const std::string source = root.get_choice("process.obstacles_source", {"perception", "sim", "none"});
  pr.obstacles_source = source == "sim"    ? ProcessParameters::ObstaclesSource::kSim
                        : source == "none" ? ProcessParameters::ObstaclesSource::kNone
                                           : ProcessParameters::ObstaclesSource::kPerception;
  if (pr.obstacles_source == ProcessParameters::ObstaclesSource::kNone && pr.obstacles_required)
    root.fail("process.obstacles_source", "none needs process.obstacles_required: false");

  try {
    p.validate();
    r.validate();
  } catch (const std::invalid_argument& e) {
    throw ConfigError(root.source() + ": " + e.what());
  }
  return out;
}

ReplanConfig process_replan_config(const PlannerParameters& p) {
  ReplanConfig r = p.replan;
  r.obstacles_required = p.process.obstacles_required;
  r.period_slack_s = std::min(0.5 / p.process.step_rate_hz, 0.5 * r.period_s);
  return r;
}

}  // namespace kestrel::planning
