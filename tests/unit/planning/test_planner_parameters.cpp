// config/planner.yaml: it loads strictly, every key is read, and the library's defaults are the
// documented ones (so README, YAML and code cannot drift apart).
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "kestrel/planning/planner_parameters.hpp"

namespace kestrel::planning {
namespace {

std::string planner_yaml() {
  std::ifstream in(std::string(KESTREL_SOURCE_DIR) + "/config/planner.yaml");
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(PlannerParameters, TheShippedFileLoadsAndEveryKeyIsRead) {
  Config cfg = Config::from_string(planner_yaml(), "config/planner.yaml");
  const PlannerParameters p = load_planner_parameters(cfg);
  EXPECT_NO_THROW(cfg.finish());
  EXPECT_EQ(p.planner.num_control_points, 20);  // N_c, paper §V
}

TEST(PlannerParameters, TheShippedValuesAreTheLibraryDefaults) {
  Config cfg = Config::from_string(planner_yaml(), "config/planner.yaml");
  const PlannerParameters p = load_planner_parameters(cfg);
  const PlannerConfig d;
  const ReplanConfig r;
  const auto& s = p.planner.search;
  EXPECT_EQ(s.max_velocity_mps, d.search.max_velocity_mps);
  EXPECT_EQ(s.max_acceleration_mps2, d.search.max_acceleration_mps2);
  EXPECT_EQ(s.acc_samples_per_axis, d.search.acc_samples_per_axis);
  EXPECT_EQ(s.primitive_durations_s, d.search.primitive_durations_s);
  EXPECT_EQ(s.rho, d.search.rho);
  EXPECT_EQ(s.heuristic_weight, d.search.heuristic_weight);
  EXPECT_EQ(s.resolution_m, d.search.resolution_m);
  EXPECT_EQ(s.time_resolution_s, d.search.time_resolution_s);
  EXPECT_EQ(s.horizon_m, d.search.horizon_m);
  EXPECT_EQ(s.goal_tolerance_m, d.search.goal_tolerance_m);
  EXPECT_EQ(s.shot_distance_m, d.search.shot_distance_m);
  EXPECT_EQ(s.shot_refinement_expansions, d.search.shot_refinement_expansions);
  EXPECT_EQ(s.check_step_m, d.search.check_step_m);
  EXPECT_EQ(s.max_expansions, d.search.max_expansions);
  EXPECT_EQ(s.max_nodes, d.search.max_nodes);
  EXPECT_EQ(s.min_altitude_m, d.search.min_altitude_m);
  EXPECT_EQ(s.max_altitude_m, d.search.max_altitude_m);
  EXPECT_EQ(s.check_dynamic, d.search.check_dynamic);
  const auto& o = p.planner.optimizer;
  EXPECT_EQ(o.lambda_feasibility, d.optimizer.lambda_feasibility);
  EXPECT_EQ(o.lambda_static, d.optimizer.lambda_static);
  EXPECT_EQ(o.lambda_dynamic, d.optimizer.lambda_dynamic);
  EXPECT_EQ(o.dynamic_pair_margin_m, d.optimizer.dynamic_pair_margin_m);
  EXPECT_EQ(o.max_iterations, d.optimizer.max_iterations);
  EXPECT_EQ(o.gradient_tolerance, d.optimizer.gradient_tolerance);
  EXPECT_EQ(o.cost_tolerance, d.optimizer.cost_tolerance);
  EXPECT_EQ(o.max_rounds, d.optimizer.max_rounds);
  EXPECT_EQ(o.weight_growth, d.optimizer.weight_growth);
  EXPECT_EQ(o.feasibility_tolerance, d.optimizer.feasibility_tolerance);
  EXPECT_EQ(o.anchors.clearance_m, d.optimizer.anchors.clearance_m);
  EXPECT_EQ(o.anchors.search_margin_m, d.optimizer.anchors.search_margin_m);
  EXPECT_EQ(o.anchors.max_expansions, d.optimizer.anchors.max_expansions);
  EXPECT_EQ(o.anchors.max_anchors_per_point, d.optimizer.anchors.max_anchors_per_point);
  EXPECT_EQ(p.planner.check.time_step_s, d.check.time_step_s);
  EXPECT_EQ(p.planner.num_control_points, d.num_control_points);
  EXPECT_EQ(p.planner.min_knot_span_s, d.min_knot_span_s);
  EXPECT_EQ(p.planner.search_clearance_m, d.search_clearance_m);
  EXPECT_EQ(p.planner.cost_clearance_m, d.cost_clearance_m);
  EXPECT_EQ(p.planner.check_clearance_m, d.check_clearance_m);
  EXPECT_EQ(p.planner.prediction_horizon_s, d.prediction_horizon_s);
  EXPECT_EQ(p.planner.prediction_growth_mps, d.prediction_growth_mps);
  EXPECT_EQ(p.planner.uncertainty.velocity_sigmas, d.uncertainty.velocity_sigmas);
  EXPECT_EQ(p.planner.uncertainty.sigma_horizon_s, d.uncertainty.sigma_horizon_s);
  EXPECT_EQ(p.planner.uncertainty.max_m, d.uncertainty.max_m);
  EXPECT_EQ(p.planner.hold_check_s, d.hold_check_s);
  EXPECT_EQ(p.planner.bound_growth_max_m, d.bound_growth_max_m);
  EXPECT_EQ(p.replan.period_s, r.period_s);
  EXPECT_EQ(p.replan.latency_s, r.latency_s);
  EXPECT_EQ(p.replan.max_tracking_error_m, r.max_tracking_error_m);
  EXPECT_EQ(p.replan.goal_tolerance_m, r.goal_tolerance_m);
  EXPECT_EQ(p.replan.goal_speed_tolerance_mps, r.goal_speed_tolerance_mps);
  EXPECT_EQ(p.replan.no_replan_distance_m, r.no_replan_distance_m);
  EXPECT_EQ(p.replan.local_target_distance_m, r.local_target_distance_m);
  EXPECT_EQ(p.replan.emergency_timeout_s, r.emergency_timeout_s);
  EXPECT_EQ(p.replan.brake.deceleration_mps2, r.brake.deceleration_mps2);
  EXPECT_EQ(p.replan.brake.max_control_acceleration_mps2, r.brake.max_control_acceleration_mps2);
  EXPECT_EQ(p.replan.escape_horizon_m, r.escape_horizon_m);
  EXPECT_EQ(p.replan.escape_shrink_m, r.escape_shrink_m);
  EXPECT_EQ(p.replan.escape_max_expansions, r.escape_max_expansions);
  EXPECT_EQ(p.replan.odometry_timeout_s, r.odometry_timeout_s);
  EXPECT_EQ(p.replan.map_timeout_s, r.map_timeout_s);
  EXPECT_EQ(p.replan.bound_predictions, r.bound_predictions);
  EXPECT_EQ(p.replan.obstacles.inflation_m, r.obstacles.inflation_m);
  EXPECT_EQ(p.replan.obstacles.min_semi_axis_m, r.obstacles.min_semi_axis_m);
  EXPECT_EQ(p.replan.obstacles.max_speed_mps, r.obstacles.max_speed_mps);
  EXPECT_EQ(p.replan.yaw.enabled, r.yaw.enabled);
  EXPECT_EQ(p.replan.yaw.max_rate_radps, r.yaw.max_rate_radps);
  EXPECT_EQ(p.replan.yaw.min_speed_mps, r.yaw.min_speed_mps);
}

TEST(PlannerParameters, ErrorsNameTheKey) {
  const std::string yaml = planner_yaml();
  // Out of range.
  {
    Config cfg = Config::from_string(yaml, "planner.yaml");
    cfg.apply_override("limits.max_velocity_mps=-1");
    try {
      load_planner_parameters(cfg);
      FAIL() << "a negative speed limit must be refused";
    } catch (const ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find("limits.max_velocity_mps"), std::string::npos) << e.what();
    }
  }
  // Inconsistent: the local target beyond the search horizon.
  {
    Config cfg = Config::from_string(yaml, "planner.yaml");
    cfg.apply_override("local_target.distance_m=9.0");
    try {
      load_planner_parameters(cfg);
      FAIL();
    } catch (const ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find("local_target.distance_m"), std::string::npos) << e.what();
    }
  }
  // An even number of acceleration samples.
  {
    Config cfg = Config::from_string(yaml, "planner.yaml");
    cfg.apply_override("search.acc_samples_per_axis=4");
    EXPECT_THROW(load_planner_parameters(cfg), ConfigError);
  }
  // A misspelt key is left unread: finish() names it.
  {
    std::string typo = yaml + "\nreplan_typo: 1\n";
    Config cfg = Config::from_string(typo, "planner.yaml");
    load_planner_parameters(cfg);
    try {
      cfg.finish();
      FAIL();
    } catch (const ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find("replan_typo"), std::string::npos) << e.what();
    }
  }
}

TEST(PlannerProcessParameters, TheShippedFileRequiresObstaclesAndGivesTheTimerSlack) {
  Config cfg = Config::from_string(planner_yaml(), "config/planner.yaml");
  const PlannerParameters p = load_planner_parameters(cfg);
  EXPECT_NO_THROW(cfg.finish());
  EXPECT_EQ(p.process.step_rate_hz, 30.0);
  EXPECT_EQ(p.process.status_rate_hz, 5.0);
  EXPECT_TRUE(p.process.plan_from_setpoints);
  EXPECT_TRUE(p.process.obstacles_required);
  EXPECT_EQ(p.replan.obstacles_timeout_s, 0.3);
  // In-process callers (the Table II harness) keep the library's behaviour ...
  EXPECT_FALSE(p.replan.obstacles_required);
  EXPECT_EQ(p.replan.period_slack_s, 0.0);
  // ... the process's state machine gets the file's requirement and half a 30 Hz step of slack.
  const ReplanConfig r = process_replan_config(p);
  EXPECT_TRUE(r.obstacles_required);
  EXPECT_DOUBLE_EQ(r.period_slack_s, 1.0 / 60.0);
  // Periodic replans wait up to 1.5 camera frames (30 Hz) for a new obstacle list.
  EXPECT_EQ(r.fresh_obstacles_wait_s, 0.05);
  // The flight band keeps the vehicle below the walkers' inflated heads (1.8 m + 0.35 m).
  EXPECT_EQ(p.planner.search.max_altitude_m, 2.0);
  EXPECT_EQ(p.planner.check.max_altitude_m, 2.0);
  EXPECT_EQ(p.planner.search.min_altitude_m, 0.5);
}

TEST(PlannerProcessParameters, BadProcessKeysStopStartUpNamingTheKey) {
  auto fails_naming = [](const std::string& override_kv, const std::string& key) {
    Config cfg = Config::from_string(planner_yaml(), "config/planner.yaml");
    cfg.apply_override(override_kv);
    try {
      load_planner_parameters(cfg);
    } catch (const ConfigError& e) {
      return std::string(e.what()).find(key) != std::string::npos;
    }
    return false;
  };
  EXPECT_TRUE(fails_naming("process.step_rate_hz=5", "process.step_rate_hz"));  // < 1 / 0.1 s
  EXPECT_TRUE(fails_naming("process.status_rate_hz=1", "process.status_rate_hz"));  // < 2 Hz
  EXPECT_TRUE(fails_naming("process.obstacles_required=maybe", "process.obstacles_required"));
  EXPECT_TRUE(fails_naming("process.obstacles_source=lidar", "process.obstacles_source"));
  // Map only, yet obstacles required: it could never plan.
  EXPECT_TRUE(fails_naming("process.obstacles_source=none", "process.obstacles_source"));
  EXPECT_TRUE(fails_naming("obstacles.timeout_s=0", "obstacles.timeout_s"));
  EXPECT_TRUE(fails_naming("replan.fresh_obstacles_wait_s=0.2", "replan.fresh_obstacles_wait_s"));  // > period
}

}  // namespace
}  // namespace kestrel::planning
