#include "kestrel/common/clock.hpp"
#include "kestrel/planning/planner.hpp"

#include <chrono>
#include <cstdio>
#include <stdexcept>
#include <string>

#include "kestrel/planning/static_start.hpp"

namespace kestrel::planning {

namespace {

// Where the start is in the map, for a failed search's message: a start in an occupied voxel
// (a mark left by a walker not yet classified dynamic, or a wall seen late) or in the
// inflation, with its distance to the nearest occupied voxel, explains "every primitive hit the map".
std::string start_in_map(const mapping::LocalGrid* grid, const Eigen::Vector3d& start) {
  Eigen::Vector3i idx;
  if (!grid || !grid->index_of(start, &idx)) return "";
  if (grid->occupied(idx)) return "; the start is in an occupied voxel";
  if (!grid->inflated(idx)) return "";
  char buf[96];
  std::snprintf(buf, sizeof buf, "; the start is in the inflation, %.2f m from an occupied voxel",
                occupied_clearance(*grid, start, grid->inflation() + grid->resolution()));
  return buf;
}



void require(bool ok, const char* field, const char* what) {
  if (!ok) throw std::invalid_argument(std::string("PlannerConfig.") + field + ": " + what);
}

// One prediction of the request's ellipsoids (shrunk by obstacle_shrink_m when asked), at three
// clearances: the search's, J_d's and the final check's.
struct Predictions {
  PredictedObstacles search, cost, check;
};

Predictions predict(const PlanRequest& req, const PlannerConfig& config) {
  const double horizon_end = req.now_s + config.prediction_horizon_s;
  static const std::vector<MovingEllipsoid> kNone;
  std::vector<MovingEllipsoid> shrunk;
  if (req.obstacle_shrink_m > 0.0 && req.obstacles) {
    shrunk = *req.obstacles;
    for (MovingEllipsoid& e : shrunk) e.semi_axes = (e.semi_axes.array() - req.obstacle_shrink_m).max(0.05);
  }
  const std::vector<MovingEllipsoid>& ellipsoids =
      req.obstacle_shrink_m > 0.0 && req.obstacles ? shrunk : (req.obstacles ? *req.obstacles : kNone);
  const double g = config.prediction_growth_mps;
  const Eigen::Vector3d& blo = req.prediction_bounds_min;
  const Eigen::Vector3d& bhi = req.prediction_bounds_max;
  const double infl = req.obstacle_inflation_m - req.obstacle_shrink_m;
  const PredictionBounds bounds{blo, bhi, infl, config.bound_growth_max_m, config.bound_reflect};
  auto predicted = [&](double clearance_m) {
    return PredictedObstacles(ellipsoids, clearance_m, horizon_end, g, bounds, config.uncertainty);
  };
  return {predicted(config.search_clearance_m), predicted(config.cost_clearance_m),
          predicted(config.check_clearance_m)};
}

SearchRequest search_request(const PlanRequest& req, const PredictedObstacles* obstacles) {
  SearchRequest sreq;
  sreq.start_time_s = req.start_time_s;
  sreq.start_position = req.start.position;
  sreq.start_velocity = req.start.velocity;
  sreq.start_acceleration = req.start.acceleration;
  sreq.goal_position = req.goal_position;
  sreq.goal_velocity = req.goal_velocity;
  sreq.free_end_velocity = req.free_end_velocity;
  sreq.horizon_m = req.search_horizon_m;
  sreq.max_expansions = req.search_max_expansions;
  sreq.grid = req.grid;
  sreq.obstacles = obstacles;
  return sreq;
}

std::string search_failure(const SearchResult& sres, const PlanRequest& req) {
  return "search found no path (" + std::to_string(sres.expansions) + " expansions, " +
         std::to_string(sres.rejected_static) + " primitives hit the map, " + std::to_string(sres.rejected_dynamic) +
         " a moving obstacle" + start_in_map(req.grid, req.start.position) + ")";
}

OptimizerInput optimizer_input(const FittedBspline& fit, const PlanRequest& req, const PlannerConfig& config,
                               const Predictions& predictions) {
  OptimizerInput oin;
  oin.control_points = fit.control_points;
  oin.knot_span_s = fit.knot_span_s;
  oin.start_time_s = req.start_time_s;
  oin.grid = req.grid;
  oin.cost_obstacles = &predictions.cost;
  oin.check_obstacles = &predictions.check;
  oin.check = config.check;
  oin.hold_check_s = config.hold_check_s;  // a trajectory ending at rest holds there: check the hold too
  return oin;
}

}  // namespace

void PlannerConfig::validate() const {
  search.validate();
  optimizer.validate();
  check.validate();
  require(num_control_points >= 7 && num_control_points <= 200, "num_control_points", "must be in [7, 200]");
  require(min_knot_span_s > 0.0, "min_knot_span_s", "must be positive");
  require(search_clearance_m >= 0.0, "search_clearance_m", "must be >= 0");
  require(cost_clearance_m >= 0.0, "cost_clearance_m", "must be >= 0");
  require(check_clearance_m >= 0.0, "check_clearance_m", "must be >= 0");
  require(prediction_horizon_s > 0.0, "prediction_horizon_s", "must be positive");
  require(prediction_growth_mps >= 0.0, "prediction_growth_mps", "must be >= 0");
  require(hold_check_s >= 0.0, "hold_check_s", "must be >= 0");
  require(bound_growth_max_m >= 0.0, "bound_growth_max_m", "must be >= 0");
  require(uncertainty.velocity_sigmas >= 0.0, "uncertainty.velocity_sigmas", "must be >= 0");
  require(uncertainty.sigma_horizon_s >= 0.0, "uncertainty.sigma_horizon_s", "must be >= 0");
  require(uncertainty.max_m >= 0.0, "uncertainty.max_m", "must be >= 0");
}

Planner::Planner(const PlannerConfig& config)
    : config_(config), search_((config.validate(), config.search)), optimizer_(config.optimizer) {}

PlanResult Planner::plan(const PlanRequest& req) {
  using clock = SteadyClock;
  const auto t_begin = clock::now();
  PlanResult out;
  const Predictions predictions = predict(req, config_);

  const SearchResult sres = search_.search(search_request(req, &predictions.search));
  const auto t_search = clock::now();
  out.search_ms = ms_between(t_begin, t_search);
  out.search_status = sres.status;
  out.search_expansions = sres.expansions;
  if (sres.status == SearchStatus::kNoPath || sres.path.empty()) {
    out.failure = search_failure(sres, req);
    out.total_ms = ms_between(t_begin, clock::now());
    return out;
  }
  if (sres.path.duration() < 1e-3) {
    out.failure = "search path too short";
    out.total_ms = ms_between(t_begin, clock::now());
    return out;
  }

  const FittedBspline fit = fit_path(sres.path, req.start, config_.num_control_points, config_.min_knot_span_s);
  const OptimizerResult ores = optimizer_.optimize(optimizer_input(fit, req, config_, predictions));
  out.optimizer_rounds = ores.rounds;
  out.optimizer_iterations = ores.iterations;
  out.optimizer_evaluations = ores.evaluations;
  out.check = ores.check;
  out.check_ms = ores.check_ms;
  out.optimize_ms = ms_between(t_search, clock::now()) - ores.check_ms;  // fit + anchors + L-BFGS
  out.total_ms = ms_between(t_begin, clock::now());
  if (!ores.success) {
    out.failure = ores.failure;
    return out;
  }
  out.success = true;
  out.trajectory.start_time_s = req.start_time_s;
  out.trajectory.degree = 3;
  out.trajectory.knot_span_s = ores.knot_span_s;
  out.trajectory.control_points = ores.control_points;
  return out;
}

}  // namespace kestrel::planning
