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
#include "kestrel/planning/trajectory.hpp"
#include "kestrel/planning/trajectory_checker.hpp"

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
  void validate() const;              // throws std::invalid_argument naming the field
};

struct PlanRequest {
  double now_s = 0.0;         // when the inputs were current (start of the prediction horizon)
  double start_time_s = 0.0;  // time of the start state (now + latency); the trajectory starts here
  BoundaryState start;
  Eigen::Vector3d goal_position = Eigen::Vector3d::Zero();
  Eigen::Vector3d goal_velocity = Eigen::Vector3d::Zero();
  const mapping::LocalGrid* grid = nullptr;
  const std::vector<MovingEllipsoid>* obstacles = nullptr;  // sanitised (input_checks.hpp)
};

struct PlanResult {
  bool success = false;
  std::string failure;  // empty on success
  Trajectory trajectory;  // valid when success (trajectory_id left 0 for the caller)
  SearchStatus search_status = SearchStatus::kNoPath;
  int search_expansions = 0;
  int optimizer_rounds = 0;
  int optimizer_iterations = 0;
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
