// ESDF-free B-spline trajectory optimisation (paper §IV-B): minimises
//   J = J_s + λ_f J_f + λ_c J_c + λ_d J_d        (cost_terms.hpp)
// over the free control points of a uniform cubic B-spline with L-BFGS (LBFGSpp), the first and
// last three control points staying fixed (start state and end state). Rounds: build anchors for
// the colliding stretches of the control polygon (anchor_builder.hpp) and the moving-obstacle
// pairs; minimise; check the curve (trajectory_checker.hpp); while it collides, add anchors and
// multiply the weight of the term whose obstacle was hit by weight_growth; while it exceeds the
// limits, strengthen λ_f and stretch the knot span (time reallocation, the boundary states kept
// exact). It reports failure rather than return a colliding trajectory.
//
// Time of a control point in J_d. The paper writes x_ij = Q_i - p_j - i Δt v_j, taking Q_i to
// sit at i Δt after the obstacle's stamp. Two corrections make it exact: Q_i shapes the curve at
// its Greville abscissa t_i = t_start + (i - 1) Δt (cubic), not at i Δt — t_start being the
// trajectory's start time (now + the replan latency), not now; and the obstacle's centre at t_i is
// p_j + (t_i - stamp_j) v_j, stamp_j being when perception measured p_j. So here
// x_ij = Q_i - c_j(t_i) with c_j from PredictedObstacles::Item::center_at.
//
// Not thread safe (reuses the grid A* buffers).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "kestrel/mapping/local_grid.hpp"
#include "kestrel/planning/anchor_builder.hpp"
#include "kestrel/planning/cost_terms.hpp"
#include "kestrel/planning/predicted_obstacles.hpp"
#include "kestrel/planning/trajectory_checker.hpp"

namespace kestrel::planning {

struct BsplineOptimizerConfig {
  double max_velocity_mps = 2.5;        // v_m in J_f
  double max_acceleration_mps2 = 3.0;   // a_m in J_f
  double lambda_feasibility = 1000.0;   // λ_f
  double lambda_static = 1.0e5;         // λ_c
  double lambda_dynamic = 1.0e4;        // λ_d
  double dynamic_pair_margin_m = 1.0;   // (i, j) enters J_d when |Q_i - c_j(t_i)| < radius_j + margin
  AnchorConfig anchors;
  int max_iterations = 100;             // L-BFGS iterations per round
  double gradient_tolerance = 1e-4;     // stop when |∇J| < tolerance * |∇J| at the round's start
  double cost_tolerance = 1e-5;         // ... or J improved by less than this (relative) over 3 iterations
  int max_rounds = 4;
  double weight_growth = 4.0;
  double feasibility_tolerance = 1.05;  // curve speed / acceleration may exceed the limits by this factor
  bool use_dynamic_cost = true;         // false: ablation without J_d
  void validate() const;
};

struct OptimizerInput {
  ControlPoints control_points;  // initial guess; the first and last three are kept
  double knot_span_s = 0.1;
  double start_time_s = 0.0;
  const mapping::LocalGrid* grid = nullptr;
  const PredictedObstacles* cost_obstacles = nullptr;   // with the J_d clearance
  const PredictedObstacles* check_obstacles = nullptr;  // with the checker's clearance
  TrajectoryCheckConfig check;
  double hold_check_s = 0.0;  // ending at rest: the check covers [start, end + hold_check_s] (the end held)
};

struct OptimizerResult {
  bool success = false;
  ControlPoints control_points;
  double knot_span_s = 0.0;   // may be longer than the input's (time reallocation when too fast)
  int rounds = 0;
  int iterations = 0;
  int evaluations = 0;
  int anchors = 0;
  int dynamic_pairs = 0;
  CheckResult check;          // of the returned control points
  std::string failure;        // empty on success
  double smoothness = 0.0, feasibility = 0.0, static_penalty = 0.0, dynamic_penalty = 0.0;  // unweighted
  double optimize_ms = 0.0;   // anchors + L-BFGS
  double check_ms = 0.0;      // curve checks
};

class BsplineOptimizer {
 public:
  explicit BsplineOptimizer(const BsplineOptimizerConfig& config);
  ~BsplineOptimizer();
  OptimizerResult optimize(const OptimizerInput& input);
  const BsplineOptimizerConfig& config() const { return config_; }

 private:
  BsplineOptimizerConfig config_;
  std::unique_ptr<GridAstar> astar_;
};

// J and its gradient with respect to all control points for fixed weights (what the optimiser
// minimises); exposed for the finite-difference test.
double total_cost(const ControlPoints& q, double dt, const BsplineOptimizerConfig& config, double lambda_static,
                  double lambda_dynamic, double lambda_feasibility, const std::vector<Anchor>& anchors,
                  const std::vector<DynamicPair>& pairs, ControlPoints* grad);

}  // namespace kestrel::planning
