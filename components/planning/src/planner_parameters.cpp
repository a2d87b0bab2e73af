#include "kestrel/planning/planner_parameters.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace kestrel::planning {

namespace {

constexpr double kDeg = M_PI / 180.0;

void declare_limits(ParameterDeclarations& d, SharedLimits& l) {
  d.section("limits", "");
  d.number("limits.max_velocity_mps", &l.max_velocity_mps, {0.1, 20.0}, "m/s", "v_m: speed limit of search, J_f and checks");
  d.number("limits.max_acceleration_mps2", &l.max_acceleration_mps2, {0.1, 30.0}, "m/s^2",
           "a_m: acceleration limit, same users");
  d.number("limits.min_altitude_m", &l.min_altitude_m, {-100.0, 100.0}, "m",
           "flight band in world z (search, checks, goal validation)");
  d.number("limits.max_altitude_m", &l.max_altitude_m, {-100.0, 100.0}, "m",
           "above min_altitude_m; a 1.8 m walker inflated by 0.35 m reaches 2.15 m, so no plan passes over people");
  d.rule("limits.min_altitude_m", [&l] { return l.min_altitude_m < l.max_altitude_m; }, "must be below limits.max_altitude_m");
}

void declare_search(ParameterDeclarations& d, PlannerConfig& p) {
  KinodynamicSearchConfig& s = p.search;
  d.section("search", "§IV-A dynamic-obstacle kinodynamic A*");
  d.integer("search.acc_samples_per_axis", &s.acc_samples_per_axis, {3, 11}, "",
            "accelerations per axis in [-a_m, a_m] (|a| <= a_m kept); odd");
  d.rule("search.acc_samples_per_axis", [&s] { return s.acc_samples_per_axis % 2 == 1; }, "must be odd");
  d.numbers("search.primitive_durations_s", &s.primitive_durations_s, 0, {1e-9, 5.0}, "s",
            "durations of every motion primitive; each in (0, 5]", 1);
  d.number("search.rho", &s.rho, {1e-3, 1e6}, "m^2/s^4 per s", "ρ, weight of time in ∫|u|^2 + ρT");
  d.number("search.heuristic_weight", &s.heuristic_weight, {1.0, 100.0}, "",
           "multiplies the OBVP heuristic (> 1: faster, less optimal)");
  d.number("search.resolution_m", &s.resolution_m, {0.01, 5.0}, "m", "voxel that merges search nodes");
  d.number("search.time_resolution_s", &s.time_resolution_s, {0.0, 10.0}, "s",
           "time slot that merges search nodes (0: merge across time; > 0 multiplies the nodes)");
  d.number("search.horizon_m", &s.horizon_m, {0.5, 100.0}, "m", "a node this far from the start ends the search");
  d.number("search.goal_tolerance_m", &s.goal_tolerance_m, {0.01, 5.0}, "m", "a node this close to a local target ends the search");
  d.number("search.shot_distance_m", &s.shot_distance_m, {0.01, 100.0}, "m",
           "to the final goal (at rest) the analytic expansion is tried from nodes this close (default: from every "
           "node; the refinement below finds cruise-then-brake paths)");
  d.integer("search.shot_refinement_expansions", &s.shot_refinement_expansions, {0, 1000000}, "",
            "after the first complete path, expand this many more nodes and keep the cheapest");
  d.number("search.check_step_m", &s.check_step_m, {0.01, 1.0}, "m", "spacing of collision samples along a primitive");
  d.integer("search.max_expansions", &s.max_expansions, {1, 10000000}, "",
            "nodes expanded before giving up (bounds a failing search's time)");
  d.integer("search.max_nodes", &s.max_nodes, {2, 10000000}, "", "node pool size");
  d.number("search.dynamic_clearance_m", &p.search_clearance_m, {0.0, 5.0}, "m",
           "added to every ellipsoid semi-axis in the search (paper: 0)");
  d.flag("search.use_moving_obstacles", &s.check_dynamic, "false: ablation without ellipsoid checks in the search");
}

void declare_map(ParameterDeclarations& d, SharedLimits& l, PlannerConfig& p, ReplanConfig& r) {
  d.section("map", "");
  d.flag("map.unknown_is_occupied", &l.unknown_is_occupied, "treat never-observed voxels as obstacles (search, anchors, checks)");
  d.number("map.timeout_s", &r.map_timeout_s, {0.01, 60.0}, "s",
           "a local map older than this stops planning (brake if moving)");
  d.numbers_as("map.bounds_min_m", &r.bounds_min_m, {}, "m",
            "the map (room) in world coordinates: goals outside are refused, the flight box lies inside, predictions "
            "stop at it");
  d.numbers_as("map.bounds_max_m", &r.bounds_max_m, {}, "m", "see map.bounds_min_m");
  d.rule("map.bounds_min_m", [&r] { return (r.bounds_min_m.array() < r.bounds_max_m.array()).all(); },
         "must be below map.bounds_max_m on every axis");
  d.number("map.bounds_margin_m", &l.bounds_margin_m, {0.0, 100.0}, "m",
           "the vehicle keeps this far inside the bounds horizontally (walkers turn at the walls); goals beyond are "
           "refused");
  d.flag("map.bound_predictions", &r.bound_predictions,
         "moving obstacles are predicted to stop at these bounds (the room's walls), not walk through");
  d.number("map.bound_prediction_growth_max_m", &p.bound_growth_max_m, {0.0, 100.0}, "m",
           "... and may then turn any way: the prediction grows at the walker's speed, up to this much (unlimited, "
           "one walker fills a corridor's end or a corner)");
  d.flag("map.bound_prediction_reflect", &p.bound_reflect,
         "... or turn back there (x, y), along the mirror image of their line, as the simulator's walkers do");
}

void declare_optimization(ParameterDeclarations& d, PlannerConfig& p) {
  BsplineOptimizerConfig& o = p.optimizer;
  d.section("optimization", "§IV-B ESDF-free B-spline optimisation, J = J_s + λ_f J_f + λ_c J_c + λ_d J_d");
  d.integer("optimization.control_points", &p.num_control_points, {7, 200}, "", "N_c (paper: 20)");
  d.number("optimization.min_knot_span_s", &p.min_knot_span_s, {0.005, 1.0}, "s",
           "short paths get fewer control points instead of a smaller Δt");
  d.number("optimization.lambda_feasibility", &o.lambda_feasibility, {0.0, 1e12}, "", "λ_f");
  d.number("optimization.lambda_static", &o.lambda_static, {0.0, 1e12}, "", "λ_c (anchor penalty)");
  d.number("optimization.lambda_dynamic", &o.lambda_dynamic, {0.0, 1e12}, "", "λ_d (moving-ellipsoid penalty)");
  d.number("optimization.dynamic_clearance_m", &p.cost_clearance_m, {0.0, 5.0}, "m",
           "added to every semi-axis in J_d (only control points are penalised)");
  d.number("optimization.dynamic_pair_margin_m", &o.dynamic_pair_margin_m, {0.0, 10.0}, "m",
           "a control point enters J_d for an ellipsoid within its radius + this");
  d.flag("optimization.use_moving_obstacles", &o.use_dynamic_cost, "false: ablation without J_d");
  d.integer("optimization.max_iterations", &o.max_iterations, {1, 100000}, "", "L-BFGS iterations per round");
  d.number("optimization.gradient_tolerance", &o.gradient_tolerance, {1e-12, 0.5}, "",
           "stop when |∇J| falls below this fraction of its value at the round's start");
  d.number("optimization.cost_tolerance", &o.cost_tolerance, {0.0, 1.0}, "",
           "... or J improves by less than this fraction over 3 iterations");
  d.integer("optimization.max_rounds", &o.max_rounds, {1, 100}, "",
            "rounds of (anchors, L-BFGS, check) before reporting failure");
  d.number("optimization.weight_growth", &o.weight_growth, {1.0, 1000.0}, "",
           "factor on λ of the term whose obstacle the check still hits");
  d.number("optimization.feasibility_tolerance", &o.feasibility_tolerance, {1.0, 2.0}, "",
           "the curve may exceed v_m and a_m by this factor");
  d.section("optimization.anchors", "EGO-Planner-style static anchors from a grid A* around colliding stretches");
  d.number("optimization.anchors.clearance_m", &o.anchors.clearance_m, {0.0, 2.0}, "m",
           "anchor plane this far beyond the inflated surface");
  d.number("optimization.anchors.search_margin_m", &o.anchors.search_margin_m, {0.1, 20.0}, "m",
           "grid A* box around the stretch's ends");
  d.integer("optimization.anchors.max_expansions", &o.anchors.max_expansions, {1, 10000000}, "",
            "grid A* budget per stretch");
  d.integer("optimization.anchors.max_per_control_point", &o.anchors.max_anchors_per_point, {1, 100}, "",
            "anchor pairs one control point may collect");
}

void declare_check(ParameterDeclarations& d, PlannerConfig& p) {
  d.section("check", "final collision check (§V \"with enough clearance\")");
  d.number("check.time_step_s", &p.check.time_step_s, {0.001, 0.5}, "s",
           "sample spacing in time (chords between samples are traversed exactly)");
  d.number("check.dynamic_clearance_m", &p.check_clearance_m, {0.0, 5.0}, "m", "added to every semi-axis for the check");
  d.number("check.prediction_horizon_s", &p.prediction_horizon_s, {0.1, 60.0}, "s",
           "constant-velocity predictions are used this far ahead of now (search, J_d, check)");
  d.number("check.hold_s", &p.hold_check_s, {0.0, 60.0}, "s",
           "a trajectory ending at rest holds its end point: the hold is checked this long after the end");
  d.number("check.prediction_growth_mps", &p.prediction_growth_mps, {0.0, 10.0}, "m/s",
           "every semi-axis grows this much per second after the obstacle's stamp (prediction uncertainty; paper: 0)");
  d.number("check.velocity_uncertainty_sigmas", &p.uncertainty.velocity_sigmas, {0.0, 10.0}, "",
           "off: each setting measured so far cost corridor_person or the hover dodge (tools/bench/planning/results); "
           "... and this many of the obstacle's velocity sigmas (perception's velocity_covariance: ~1 m/s for a new "
           "track, ~0.3 m/s for a walker tracked a second; 0 for the simulator's truth) per second; 0: off");
  d.number("check.velocity_uncertainty_horizon_s", &p.uncertainty.sigma_horizon_s, {0.0, 60.0}, "s",
           "... for at most this long: a prediction grows by at most sigmas x its own sigma x this (1 s: a well "
           "tracked walker ~0.3 m, a new track up to the cap; 60: no limit within the prediction horizon)");
  d.number("check.uncertainty_growth_max_m", &p.uncertainty.max_m, {0.0, 100.0}, "m",
           "those two growths together reach at most this (crossing wants more, the corridor hover dodge less)");
  d.flag("check.use_moving_obstacles", &p.check.check_dynamic, "false: the check ignores moving ellipsoids (diagnostics only)");
}

void declare_replanning(ParameterDeclarations& d, ReplanConfig& r) {
  d.section("replan", "");
  d.number("replan.period_s", &r.period_s, {0.01, 10.0}, "s", "periodic replanning (10 Hz)");
  d.number("replan.latency_s", &r.latency_s, {0.0, 0.99}, "s", "a plan starts from the trajectory state this far ahead of now");
  d.number("replan.max_tracking_error_m", &r.max_tracking_error_m, {0.01, 100.0}, "m",
           "odometry farther than this from the trajectory: replan from odometry");
  d.number("replan.no_replan_distance_m", &r.no_replan_distance_m, {0.0, 100.0}, "m",
           "no periodic replans this close to the goal while the trajectory is safe");
  d.number("replan.fresh_obstacles_wait_s", &r.fresh_obstacles_wait_s, {0.0, 10.0}, "s",
           "with process.obstacles_required, a periodic replan due between two obstacle lists waits up to this long for "
           "the next one (plans on the newest perception; 30 Hz lists: at most one frame); 0: replan when due; at most "
           "replan.period_s");
  d.rule("replan.fresh_obstacles_wait_s", [&r] { return r.fresh_obstacles_wait_s <= r.period_s; },
         "must not exceed replan.period_s");

  d.section("goal", "");
  d.number("goal.tolerance_m", &r.goal_tolerance_m, {0.01, 10.0}, "m", "goal reached within this distance ...");
  d.number("goal.speed_tolerance_mps", &r.goal_speed_tolerance_mps, {0.01, 10.0}, "m/s", "... and below this speed");

  d.section("local_target", "");
  d.number("local_target.distance_m", &r.local_target_distance_m, {0.5, 100.0}, "m",
           "farther goals are approached through a local target this far ahead, reached at any velocity (<= "
           "search.horizon_m)");

  d.section("emergency", "");
  d.number("emergency.timeout_s", &r.emergency_timeout_s, {0.0, 10.0}, "s",
           "trajectory predicted to collide and no safe plan for this long: brake");
  d.number("emergency.brake_deceleration_mps2", &r.brake.deceleration_mps2, {0.1, 50.0}, "m/s^2",
           "deceleration of the brake trajectory");
  d.number("emergency.max_control_acceleration_mps2", &r.brake.max_control_acceleration_mps2, {0.5, 100.0}, "m/s^2",
           "a brake's B-spline acceleration control points stay within this (the turn from the current acceleration is "
           "ramped as little as that allows); below kestrel-fc-bridge's trajectory.max_acceleration_mps2, which refuses "
           "anything above (kestrel launch checks it)");
  d.number("emergency.escape_horizon_m", &r.escape_horizon_m, {0.0, 100.0}, "m",
           "unsafe and no plan reaches the (local) goal: try one that only gets this far away (0 disables)");
  d.number("emergency.escape_shrink_m", &r.escape_shrink_m, {0.0, 2.0}, "m",
           "... then one that also makes every semi-axis this much thinner, before braking (<= perception's margin; 0 "
           "disables)");
  d.integer("emergency.escape_max_expansions", &r.escape_max_expansions, {1, 10000000}, "",
            "search budget of each escape attempt (bounds a bad step's time)");
}

void declare_inputs(ParameterDeclarations& d, ReplanConfig& r) {
  d.section("odometry", "");
  d.number("odometry.timeout_s", &r.odometry_timeout_s, {0.01, 10.0}, "s",
           "odometry (its stamp) older than this stops planning (brake if moving); also the age limit of "
           "vehicle/setpoint");

  d.section("vehicle", "the bridge's vehicle/status: on the ground or landing, the planner rests");
  d.number("vehicle.status_timeout_s", &r.vehicle_status_timeout_s, {0.1, 60.0}, "s",
           "a vehicle/status older than this is unknown (the bridge sends one at least every 0.5 s): the planner then "
           "plans as without it");

  d.section("obstacles", "the moving ellipsoids (perception/obstacles)");
  d.number("obstacles.timeout_s", &r.obstacles_timeout_s, {0.01, 60.0}, "s",
           "an obstacle list whose depth stamp is older than this is stale (not used; with process.obstacles_required "
           "it stops planning)");
  d.number("obstacles.inflation_m", &r.obstacles.inflation_m, {0.0, 5.0}, "m",
           "every semi-axis is inflated by this (vehicle radius + margin), or by the message's inflation_m when larger; "
           "a centre keeps (semi-axis - this) from the map bounds");
  d.number("obstacles.min_semi_axis_m", &r.obstacles.min_semi_axis_m, {0.01, 10.0}, "m",
           "zero, negative or tiny semi-axes become this");
  d.number("obstacles.max_speed_mps", &r.obstacles.max_speed_mps, {0.1, 100.0}, "m/s",
           "faster (or non-finite) velocities are taken as unknown (held still)");

  d.section("yaw", "");
  d.flag("yaw.enabled", &r.yaw.enabled, "publish yaw control points facing the direction of travel");
  d.number("yaw.max_rate_radps", &r.yaw.max_rate_radps, {0.01, 20.0}, "rad/s", "yaw rate limit between control points");
  d.number("yaw.min_speed_mps", &r.yaw.min_speed_mps, {0.0, 10.0}, "m/s", "below this horizontal speed the heading is kept");
  d.scaled_number("yaw.turn_first_deg", &r.yaw.turn_first_rad, kDeg, {0.0, 180.0}, "deg",
                  "at rest, a (local) goal farther off the heading than this is faced first, turning in place (the "
                  "D455 sees +-43 deg); 0: off");
}

void declare_process(ParameterDeclarations& d, ProcessParameters& pr, const ReplanConfig& r) {
  d.section("process", "kestrel-planner's loop");
  d.number("process.step_rate_hz", &pr.step_rate_hz, {1.0, 1000.0}, "Hz",
           "the state machine runs this often (checks the current trajectory, replans when due), and on every map, "
           "obstacle list and goal; >= 1 / replan.period_s");
  d.rule("process.step_rate_hz", [&pr, &r] { return pr.step_rate_hz * r.period_s >= 1.0 - 1e-9; },
         "must be at least 1 / replan.period_s (the replans ride on the steps)");
  d.number("process.status_rate_hz", &pr.status_rate_hz, {2.0, 100.0}, "Hz",
           "planner/status at least this often, and on every replan");
  d.flag("process.plan_from_setpoints", &pr.plan_from_setpoints,
         "read vehicle/setpoint: while the bridge holds, takes off or brakes on its own, plans start from what it "
         "commands (no jump when it switches to them)");
  d.flag("process.obstacles_required", &pr.obstacles_required,
         "a missing or stale perception/obstacles list stops planning (brake if moving); false only where nothing "
         "publishes obstacles (tests without perception)");
  using Source = ProcessParameters::ObstaclesSource;
  d.choice("process.obstacles_source", &pr.obstacles_source,
           {{"perception", Source::kPerception}, {"sim", Source::kSim}, {"none", Source::kNone}},
           "perception (perception/obstacles), sim (kestrel-sim's true agents on sim/obstacles: the benchmark's upper "
           "bound) or none (map only: the ablation; needs obstacles_required false)");
  d.rule("process.obstacles_source", [&pr] { return !(pr.obstacles_source == Source::kNone && pr.obstacles_required); },
         "none needs process.obstacles_required: false");
}

// The keys that feed several stages go to each of them, so the stages cannot disagree; the flight
// box is the map bounds less a margin horizontally (walkers turn at the walls), the altitude band
// within them vertically.
void derive_shared(PlannerParameters& out) {
  const SharedLimits& l = out.limits;
  PlannerConfig& p = out.planner;
  const ReplanConfig& r = out.replan;
  auto& s = p.search;
  s.max_velocity_mps = p.optimizer.max_velocity_mps = l.max_velocity_mps;
  s.max_acceleration_mps2 = p.optimizer.max_acceleration_mps2 = l.max_acceleration_mps2;
  s.unknown_is_occupied = p.optimizer.anchors.unknown_is_occupied = p.check.unknown_is_occupied = l.unknown_is_occupied;
  s.box_min_xy = r.bounds_min_m.head<2>().array() + l.bounds_margin_m;
  s.box_max_xy = r.bounds_max_m.head<2>().array() - l.bounds_margin_m;
  s.min_altitude_m = std::max(l.min_altitude_m, r.bounds_min_m.z());
  s.max_altitude_m = std::min(l.max_altitude_m, r.bounds_max_m.z());
  p.check.min_altitude_m = s.min_altitude_m;
  p.check.max_altitude_m = s.max_altitude_m;
  p.check.box_min_xy = s.box_min_xy;
  p.check.box_max_xy = s.box_max_xy;
}

}  // namespace

void declare_parameters(ParameterDeclarations& d, PlannerParameters& out) {
  d.title("kestrel-planner parameters (components/planning/README.md explains the algorithm).",
          {"SI units. Paper values (§V) where the paper gives them: p_b = 3 (fixed), N_c = 20, Δt ≈ 0.1 s (follows",
           "from N_c and the searched path's duration)."});
  declare_limits(d, out.limits);
  declare_search(d, out.planner);
  declare_map(d, out.limits, out.planner, out.replan);
  declare_optimization(d, out.planner);
  declare_check(d, out.planner);
  declare_replanning(d, out.replan);
  declare_inputs(d, out.replan);
  declare_process(d, out.process, out.replan);
  d.derive([&out] { derive_shared(out); });
  const KinodynamicSearchConfig& s = out.planner.search;
  d.rule("map.bounds_margin_m", [&s] { return (s.box_min_xy.array() < s.box_max_xy.array()).all(); },
         "leaves no room inside the bounds");
  d.rule("limits.min_altitude_m", [&s] { return s.min_altitude_m < s.max_altitude_m; },
         "the altitude band does not overlap map.bounds_min_m/bounds_max_m in z");
  d.rule("local_target.distance_m", [&out] { return out.replan.local_target_distance_m <= out.planner.search.horizon_m; },
         "must not exceed search.horizon_m");
}

PlannerParameters load_planner_parameters(const Config& root) {
  PlannerParameters out = load_declared<PlannerParameters>(root, declare_parameters);
  try {
    out.planner.validate();
    out.replan.validate();
  } catch (const std::invalid_argument& e) {
    throw ConfigError(root.source() + ": " + e.what());
  }
  return out;
}

PlannerParameters default_planner_parameters() {
  return declared_defaults<PlannerParameters>("planner", declare_parameters);
}

ParameterDocs planner_parameter_docs() { return declared_docs<PlannerParameters>("planner", declare_parameters); }

ReplanConfig process_replan_config(const PlannerParameters& p) {
  ReplanConfig r = p.replan;
  r.obstacles_required = p.process.obstacles_required;
  r.period_slack_s = std::min(0.5 / p.process.step_rate_hz, 0.5 * r.period_s);
  return r;
}

}  // namespace kestrel::planning
