#include "kestrel/common/clock.hpp"
#include "kestrel/planning/bspline_optimizer.hpp"

#include "kestrel/planning/bspline_fit.hpp"

#include <LBFGS.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace kestrel::planning {
namespace {

constexpr int kDegree = 3;  // p_b = 3 (paper §V); the fixed boundary triples assume it

void require(bool ok, const char* field, const char* what) {
  if (!ok) throw std::invalid_argument(std::string("BsplineOptimizerConfig.") + field + ": " + what);
}

struct Objective {
  ControlPoints q;
  ControlPoints grad;
  double dt;
  const BsplineOptimizerConfig& cfg;
  double lambda_static, lambda_dynamic, lambda_feasibility;
  const std::vector<Anchor>& anchors;
  const std::vector<DynamicPair>& pairs;
  int first, last;  // free control points first..last
  double best_f;
  Eigen::VectorXd best_x;
  int evaluations;

  void unpack(const Eigen::VectorXd& x) {
    for (int i = first; i <= last; ++i) q[i] = x.segment<3>(3 * (i - first));
  }
  double operator()(const Eigen::VectorXd& x, Eigen::VectorXd& g) {
    unpack(x);
    for (auto& v : grad) v.setZero();
    const double f = total_cost(q, dt, cfg, lambda_static, lambda_dynamic, lambda_feasibility, anchors, pairs, &grad);
    for (int i = first; i <= last; ++i) g.segment<3>(3 * (i - first)) = grad[i];
    ++evaluations;
    if (f < best_f && std::isfinite(f)) {
      best_f = f;
      best_x = x;
    }
    return f;
  }
};

// The weights of the round, grown between rounds for the term whose limit was broken.
struct Weights {
  double lambda_static, lambda_dynamic, lambda_feasibility;
};

LBFGSpp::LBFGSParam<double> lbfgs_param(const BsplineOptimizerConfig& cfg) {
  LBFGSpp::LBFGSParam<double> param;
  param.m = 6;
  param.max_iterations = cfg.max_iterations;
  param.epsilon_rel = 0.0;
  param.past = cfg.cost_tolerance > 0.0 ? 3 : 0;
  param.delta = cfg.cost_tolerance;
  param.linesearch = LBFGSpp::LBFGS_LINESEARCH_BACKTRACKING_WOLFE;
  param.max_linesearch = 20;
  return param;
}

// The flight box (map bounds, altitude band) is six planes: a control point that left it gets
// an anchor on the plane it crossed (the curve stays in the convex hull of its control points,
// so keeping them inside keeps the curve inside).
void add_box_anchors(const ControlPoints& q, int first, int last, const TrajectoryCheckConfig& box,
                     double clearance_m, std::vector<Anchor>* anchors) {
  const Eigen::Vector3d box_lo(box.box_min_xy.x(), box.box_min_xy.y(), box.min_altitude_m);
  const Eigen::Vector3d box_hi(box.box_max_xy.x(), box.box_max_xy.y(), box.max_altitude_m);
  for (int i = first; i <= last; ++i) {
    for (int k = 0; k < 3; ++k) {
      const bool below = q[i][k] < box_lo[k], above = q[i][k] > box_hi[k];
      if (!below && !above) continue;
      Eigen::Vector3d dir = Eigen::Vector3d::Zero();
      dir[k] = below ? -1.0 : 1.0;
      bool has = false;
      for (const Anchor& a : *anchors) has = has || (a.index == i && a.direction == dir);
      if (has) continue;
      Eigen::Vector3d point = q[i];
      point[k] = below ? box_lo[k] + clearance_m : box_hi[k] - clearance_m;
      anchors->push_back({i, point, dir});
    }
  }
}

// Moving-obstacle pairs near each free control point at its own time.
void collect_dynamic_pairs(const ControlPoints& q, int first, int last, double dt, const OptimizerInput& in,
                           const BsplineOptimizerConfig& cfg, std::vector<DynamicPair>* pairs) {
  pairs->clear();
  if (!cfg.use_dynamic_cost || !in.cost_obstacles) return;
  const PredictedObstacles& obs = *in.cost_obstacles;
  for (int i = first; i <= last; ++i) {
    const double t_i = in.start_time_s + (i - 0.5 * (kDegree - 1)) * dt;  // Greville abscissa
    if (t_i > obs.horizon_end()) continue;
    for (std::size_t j = 0; j < obs.size(); ++j) {
      const Eigen::Vector3d c = obs[j].center_at(t_i);
      const double reach = obs[j].radius_at(t_i) + cfg.dynamic_pair_margin_m;
      if ((q[i] - c).squaredNorm() < reach * reach) pairs->push_back({i, c, obs[j].theta_at(t_i)});
    }
  }
}

// One L-BFGS run over the free control points first..last of *q from where they are; *q ends at
// the best point evaluated (a line search that cannot progress still keeps it).
void minimize_round(ControlPoints* q, double dt, const BsplineOptimizerConfig& cfg, const Weights& w,
                    const std::vector<Anchor>& anchors, const std::vector<DynamicPair>& pairs, int first, int last,
                    LBFGSpp::LBFGSParam<double> param, OptimizerResult* out) {
  const int n = static_cast<int>(q->size());
  Objective obj{*q, ControlPoints(n, Eigen::Vector3d::Zero()), dt, cfg, w.lambda_static, w.lambda_dynamic,
                w.lambda_feasibility, anchors, pairs, first, last, std::numeric_limits<double>::infinity(), Eigen::VectorXd(), 0};
  Eigen::VectorXd x(3 * (last - first + 1));
  for (int i = first; i <= last; ++i) x.segment<3>(3 * (i - first)) = (*q)[i];
  Eigen::VectorXd g(x.size());
  obj(x, g);
  param.epsilon = std::max(1e-9, cfg.gradient_tolerance * g.norm());
  LBFGSpp::LBFGSSolver<double, LBFGSpp::LineSearchBacktracking> solver(param);
  double fx = 0.0;
  try {
    out->iterations += solver.minimize(obj, x, fx);
  } catch (const std::exception&) {
    // A line search that cannot progress (flat or noisy cost) ends the round; keep the best point.
  }
  out->evaluations += obj.evaluations;
  obj.unpack(obj.best_x);
  *q = obj.q;
}

// Too fast for the limits by ratio: give the same path more time (EGO-Planner's time
// reallocation), keeping the start and end states exact by rebuilding the fixed control points.
void reallocate_time(double ratio, ControlPoints* qp, double* dt) {
  ControlPoints& q = *qp;
  const int n = static_cast<int>(q.size());
  BoundaryState start, end;
  start.position = (q[0] + 4.0 * q[1] + q[2]) / 6.0;
  start.velocity = (q[2] - q[0]) / (2.0 * *dt);
  start.acceleration = (q[0] - 2.0 * q[1] + q[2]) / (*dt * *dt);
  end.position = (q[n - 3] + 4.0 * q[n - 2] + q[n - 1]) / 6.0;
  end.velocity = -(q[n - 1] - q[n - 3]) / (2.0 * *dt);  // reversed, as boundary_control_points reads the end
  end.acceleration = (q[n - 3] - 2.0 * q[n - 2] + q[n - 1]) / (*dt * *dt);
  *dt *= std::min(1.5, 1.02 * ratio);
  boundary_control_points(start, *dt, &q[0], &q[1], &q[2]);
  boundary_control_points(end, *dt, &q[n - 1], &q[n - 2], &q[n - 3]);
}

// The result's control points and knot span, its unweighted terms (for the status and the
// tests) and, when it failed, why.
void finish(const BsplineOptimizerConfig& cfg, const ControlPoints& q, double dt, const std::vector<Anchor>& anchors,
            const std::vector<DynamicPair>& pairs, OptimizerResult* out) {
  out->knot_span_s = dt;
  out->control_points = q;
  out->anchors = static_cast<int>(anchors.size());
  out->smoothness = smoothness_cost(q, dt, nullptr);
  out->feasibility = feasibility_cost(q, dt, cfg.max_velocity_mps, cfg.max_acceleration_mps2, nullptr);
  out->static_penalty = static_cost(q, anchors, nullptr);
  out->dynamic_penalty = dynamic_cost(q, pairs, nullptr);
  if (out->success) return;
  if (!out->check.collision_free())
    out->failure = "optimised trajectory collides: " + out->check.describe();
  else
    out->failure = "optimised trajectory exceeds the limits (speed " + std::to_string(out->check.max_speed_mps) +
                   " m/s, acceleration " + std::to_string(out->check.max_acceleration_mps2) + " m/s^2)";
}

}  // namespace

void BsplineOptimizerConfig::validate() const {
  require(max_velocity_mps > 0.0, "max_velocity_mps", "must be positive");
  require(max_acceleration_mps2 > 0.0, "max_acceleration_mps2", "must be positive");
  require(lambda_feasibility >= 0.0, "lambda_feasibility", "must be >= 0");
  require(lambda_static >= 0.0, "lambda_static", "must be >= 0");
  require(lambda_dynamic >= 0.0, "lambda_dynamic", "must be >= 0");
  require(dynamic_pair_margin_m >= 0.0, "dynamic_pair_margin_m", "must be >= 0");
  require(anchors.clearance_m >= 0.0, "anchors.clearance_m", "must be >= 0");
  require(anchors.search_margin_m > 0.0, "anchors.search_margin_m", "must be positive");
  require(anchors.max_expansions > 0, "anchors.max_expansions", "must be positive");
  require(anchors.max_anchors_per_point > 0, "anchors.max_anchors_per_point", "must be positive");
  require(max_iterations > 0, "max_iterations", "must be positive");
  require(gradient_tolerance > 0.0 && gradient_tolerance < 1.0, "gradient_tolerance", "must be in (0, 1)");
  require(cost_tolerance >= 0.0, "cost_tolerance", "must be >= 0");
  require(max_rounds >= 1, "max_rounds", "must be >= 1");
  require(weight_growth >= 1.0, "weight_growth", "must be >= 1");
  require(feasibility_tolerance >= 1.0, "feasibility_tolerance", "must be >= 1");
}

double total_cost(const ControlPoints& q, double dt, const BsplineOptimizerConfig& cfg, double lambda_static,
                  double lambda_dynamic, double lambda_feasibility, const std::vector<Anchor>& anchors,
                  const std::vector<DynamicPair>& pairs, ControlPoints* grad) {
  double f = smoothness_cost(q, dt, grad, 1.0);
  f += feasibility_cost(q, dt, cfg.max_velocity_mps, cfg.max_acceleration_mps2, grad, lambda_feasibility);
  if (!anchors.empty()) f += static_cost(q, anchors, grad, lambda_static);
  if (!pairs.empty()) f += dynamic_cost(q, pairs, grad, lambda_dynamic);
  return f;
}

BsplineOptimizer::BsplineOptimizer(const BsplineOptimizerConfig& config)
    : config_(config), astar_(std::make_unique<GridAstar>()) {
  config_.validate();
}

BsplineOptimizer::~BsplineOptimizer() = default;

OptimizerResult BsplineOptimizer::optimize(const OptimizerInput& in) {
  OptimizerResult out;
  const BsplineOptimizerConfig& cfg = config_;
  const int n = static_cast<int>(in.control_points.size());
  if (n < 2 * kDegree + 1) throw std::invalid_argument("BsplineOptimizer: need at least 7 control points");
  const int first = kDegree, last = n - 1 - kDegree;
  double dt = in.knot_span_s;

  ControlPoints q = in.control_points;
  std::vector<Anchor> anchors;
  std::vector<DynamicPair> pairs;
  Weights w{cfg.lambda_static, cfg.lambda_dynamic, cfg.lambda_feasibility};

  // The limits the result must keep: v_m and a_m with the tolerance, or what the (fixed) start
  // state already has if that is more (e.g. continuing from a brake manoeuvre).
  const double start_speed = ((q[2] - q[0]) / (2.0 * dt)).norm();
  const double start_accel = ((q[0] - 2.0 * q[1] + q[2]) / (dt * dt)).norm();
  const double speed_limit = std::max(cfg.max_velocity_mps, start_speed) * cfg.feasibility_tolerance;
  const double accel_limit = std::max(cfg.max_acceleration_mps2, start_accel) * cfg.feasibility_tolerance;
  const LBFGSpp::LBFGSParam<double> param = lbfgs_param(cfg);

  for (int round = 0; round < cfg.max_rounds; ++round) {
    out.rounds = round + 1;
    auto t0 = SteadyClock::now();
    // Anchors for whatever the control polygon now crosses.
    const std::size_t anchors_before = anchors.size();
    if (in.grid) build_static_anchors(q, kDegree, kDegree, *in.grid, cfg.anchors, astar_.get(), &anchors);
    add_box_anchors(q, first, last, in.check, cfg.anchors.clearance_m, &anchors);
    // The last round hit the map although no new stretch needed anchors: push harder.
    if (round > 0 && (out.check.hit == CheckResult::Hit::kStatic || out.check.hit == CheckResult::Hit::kOutOfBox) &&
        anchors.size() == anchors_before)
      w.lambda_static *= cfg.weight_growth;
    collect_dynamic_pairs(q, first, last, dt, in, cfg, &pairs);
    out.dynamic_pairs = static_cast<int>(pairs.size());
    minimize_round(&q, dt, cfg, w, anchors, pairs, first, last, param, &out);
    out.optimize_ms += ms_since(t0);

    t0 = SteadyClock::now();
    const UniformBspline curve(q, kDegree, dt, in.start_time_s);
    // A trajectory that ends at rest holds its end point: that hold is checked too. One that ends
    // moving (a local target) is replaced long before its end, or braked out of.
    const bool ends_at_rest = curve.velocity(curve.end_time()).norm() < 0.1;
    out.check = check_trajectory(curve, curve.start_time(), curve.end_time() + (ends_at_rest ? in.hold_check_s : 0.0),
                                 in.grid, in.check_obstacles, in.check);
    out.check_ms += ms_since(t0);
    const bool feasible = out.check.max_speed_mps <= speed_limit && out.check.max_acceleration_mps2 <= accel_limit;
    if (out.check.collision_free() && feasible) {
      out.success = true;
      break;
    }
    if (out.check.hit == CheckResult::Hit::kDynamic) w.lambda_dynamic *= cfg.weight_growth;
    if (!feasible) {
      w.lambda_feasibility = std::max(w.lambda_feasibility * cfg.weight_growth, 1e-3);
      const double ratio = std::max(out.check.max_speed_mps / speed_limit,
                                    std::sqrt(out.check.max_acceleration_mps2 / accel_limit));
      if (ratio > 1.0) reallocate_time(ratio, &q, &dt);
    }
  }
  finish(cfg, q, dt, anchors, pairs, &out);
  return out;
}

}  // namespace kestrel::planning
