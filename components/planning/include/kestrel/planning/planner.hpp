// One replan (paper §IV): kinodynamic search from the start state to the (local) goal avoiding
// the grid and the moving ellipsoids (§IV-A), reparameterisation as a uniform cubic B-spline with
// num_control_points control points, L-BFGS optimisation of J_s + λ_f J_f + λ_c J_c + λ_d J_d
// with rounds until the final check passes (§IV-B, §V). A trajectory is returned only when it
// passed the final check; otherwise `failure` says which stage gave up.
//
// Three views of the same moving ellipsoids, each with its own extra clearance on the semi-axes:
// the search's (paper: none), J_d's (a little more, since only control points are penalised)
// and the final checker's. All trust the constant-velocity prediction up to
// now + prediction_horizon_s and ignore it beyond.
//
// Not thread safe (owns the search's and optimiser's buffers).
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "kestrel/common/ellipsoid.hpp"
#include "kestrel/mapping/local_grid.hpp"
#include "kestrel/planning/bspline_fit.hpp"
#include "kestrel/planning/bspline_optimizer.hpp"
#include "kestrel/planning/kinodynamic_search.hpp"
#include "kestrel/planning/predicted_obstacles.hpp"
#include "kestrel/planning/trajectory_checker.hpp"
#include "kestrel/planning/trajectory_types.hpp"

namespace kestrel::planning {

struct PlannerConfig {
  KinodynamicSearchConfig search;
  BsplineOptimizerConfig optimizer;
  TrajectoryCheckConfig check;
  int num_control_points = 20;        // N_c (paper §V)
  double min_knot_span_s = 0.05;      // fewer control points on short paths rather than a tinier Δt
  double search_clearance_m = 0.0;    // added to the ellipsoids' semi-axes in the search
  double cost_clearance_m = 0.15;     // ... in J_d
  double check_clearance_m = 0.05;    // ... in the final check
  double prediction_horizon_s = 3.0;  // moving-obstacle predictions are used this far ahead of now
  double prediction_growth_mps = 0.0;  // semi-axes grow this much per second of prediction ...
  // ... plus this many velocity sigmas per second (off: 0), for at most 60 s, the two up to 0.3 m
  // (predicted_obstacles.hpp; the planning README has the measurements behind it).
  UncertaintyGrowth uncertainty{0.0, 60.0, 0.3};
  double hold_check_s = 1.0;           // the end point, held, is checked this long after the end
  double bound_growth_max_m = 1.0;     // growth of a prediction stopped at the bounds, at most (predicted_obstacles.hpp)
  bool bound_reflect = false;          // predictions turn back at the bounds instead of stopping (predicted_obstacles.hpp)
  void validate() const;              // throws std::invalid_argument naming the field
};

struct PlanRequest {
  double now_s = 0.0;         // when the inputs were current (start of the prediction horizon)
  double start_time_s = 0.0;  // time of the start state (now + latency); the trajectory starts here
  BoundaryState start;
  Eigen::Vector3d goal_position = Eigen::Vector3d::Zero();
  Eigen::Vector3d goal_velocity = Eigen::Vector3d::Zero();
  bool free_end_velocity = false;  // a local target: any arrival velocity
  const mapping::LocalGrid* grid = nullptr;
  const std::vector<MovingEllipsoid>* obstacles = nullptr;  // sanitised (input_checks.hpp)
  // Subtracted from every semi-axis before the clearances are added (an escape plan that gives
  // up part of perception's safety margin); semi-axes never drop below 0.05 m.
  double obstacle_shrink_m = 0.0;
  // > 0: the search may end at any node this far from the start (an escape out of the way when
  // the goal cannot be reached now), instead of the configured horizon.
  double search_horizon_m = 0.0;
  int search_max_expansions = 0;  // > 0: a smaller search budget (escapes)
  // Predicted obstacle centres stay inside this box (prediction_bounds_min.x <= max.x to enable).
  Eigen::Vector3d prediction_bounds_min = Eigen::Vector3d::Constant(-1e300);
  Eigen::Vector3d prediction_bounds_max = Eigen::Vector3d::Constant(1e300);
  double obstacle_inflation_m = 0.0;  // what perception added to the semi-axes (for the wall inset)
};

struct PlanResult {
  bool success = false;
  std::string failure;  // empty on success
  Trajectory trajectory;  // valid when success (trajectory_id left 0 for the caller)
  SearchStatus search_status = SearchStatus::kNoPath;
  int search_expansions = 0;
  int optimizer_rounds = 0;
  int optimizer_iterations = 0;
  int optimizer_evaluations = 0;  // cost evaluations (L-BFGS line searches included)
  CheckResult check;
  double search_ms = 0.0, optimize_ms = 0.0, check_ms = 0.0, total_ms = 0.0;
};

class Planner {
 public:
  explicit Planner(const PlannerConfig& config);
  PlanResult plan(const PlanRequest& request);
  const PlannerConfig& config() const { return config_; }

 private:
  PlannerConfig config_;
  KinodynamicSearch search_;
  BsplineOptimizer optimizer_;
};

}  // namespace kestrel::planning
