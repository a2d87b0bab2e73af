#include "closed_loop.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <memory>

#include "kestrel/common/clock.hpp"
#include "kestrel/mapping/local_grid.hpp"
#include "kestrel/planning/replan_fsm.hpp"
#include "kestrel/sim/position_controller.hpp"
#include "kestrel/sim/quadrotor.hpp"
#include "kestrel/sim/truth.hpp"
#include "kestrel/sim/vehicle_loop.hpp"

namespace kestrel::bench {
namespace {

using Eigen::Vector3d;

// The local grid around `center`, rasterised from the world's static obstacles.
std::unique_ptr<mapping::LocalGrid> make_grid(const sim::World& world, const Vector3d& center,
                                              const LoopOptions& opt) {
  const double res = opt.grid_resolution_m;
  const Eigen::Vector3i size = (opt.grid_size_m / res).array().round().cast<int>();
  // Origin snapped to the voxel lattice so that successive grids agree voxel for voxel.
  Vector3d origin = center - 0.5 * opt.grid_size_m;
  origin = (origin / res).array().floor() * res;
  origin.z() = std::max(origin.z(), world.bounds().min.z() - res);
  // Everything is known (the truth); occupancy comes from the rasterisation below.
  const std::size_t bytes = (static_cast<std::size_t>(size.prod()) + 7) / 8;
  auto grid = std::make_unique<mapping::LocalGrid>(mapping::LocalGrid::from_bits(
      origin, res, size, opt.vehicle_radius_m + opt.inflation_margin_m, std::vector<uint8_t>(bytes, 0),
      std::vector<uint8_t>(bytes, 0), std::vector<uint8_t>(bytes, 0)));
  mapping::rasterize(grid.get(), [&](const Vector3d& lo, const Vector3d& hi) {
    sim::Aabb box;
    box.min = lo;
    box.max = hi;
    return world.static_occupied_box(box);
  });
  return grid;
}

// The vehicle: the quadrotor behind the position controller, or the spline itself.
class Vehicle {
 public:
  Vehicle(const sim::World& world, const LoopOptions& opt) : opt_(opt) {
    if (opt.tracker == LoopOptions::Tracker::kQuadrotor) {
      sim::QuadrotorParams qp;
      sim::PositionControllerParams cp;
      cp.hover_thrust = qp.hover_thrust();
      quad_ = std::make_unique<sim::Quadrotor>(qp, world.start(), world.spec().start_yaw_rad);
      ctrl_ = std::make_unique<sim::PositionController>(cp);
      sim::QuadrotorCommand hover;  // airborne at the start: hold it there until a plan comes
      hover.thrust = qp.hover_thrust();
      hover.yaw_rad = world.spec().start_yaw_rad;
      quad_->set_command(hover);
      hold_ = world.start();
    }
    p_ = world.start();
  }
  // Advances to t following `spline` (nullptr: hold the start).
  void advance_to(double t, const trajectory::Trajectory* traj) {
    if (!quad_) {
      if (traj) {
        const trajectory::UniformBspline s = traj->position_spline();
        p_ = s.position(t);
        v_ = s.velocity(t);
      }
      t_ = t;
      return;
    }
    while (t_ + 1e-9 < t) {
      const double dt = std::min(kPhysicsDt, t - t_);
      if (sample_due_ <= t_ + 1e-9) {  // 100 Hz setpoints, as the fc bridge sends them
        setpoint_ = sim::TrajectorySetpoint{};
        if (traj) {
          const trajectory::UniformBspline s = traj->position_spline();
          setpoint_.position_m = s.position(t_);
          setpoint_.velocity_mps = s.velocity(t_);
          setpoint_.acceleration_mps2 = s.acceleration(t_);
          if (const auto yaw = traj->yaw_spline()) {
            setpoint_.yaw_rad = yaw->evaluate(t_);
            setpoint_.yaw_rate_radps = yaw->evaluate(t_, 1);
          }
          tracking_error_ = std::max(tracking_error_, (s.position(t_) - quad_->state().position_m).norm());
        } else {
          setpoint_.position_m = hold_;
        }
        sample_due_ += kSetpointDt;
      }
      sim::ControllerOutput out;
      if (ctrl_->update(sim::controller_input(quad_->state()), setpoint_, dt, out)) {
        quad_->set_command(sim::quadrotor_command(out));
      }
      quad_->step(dt);
      t_ += dt;
      substeps_.push_back({t_, quad_->state().position_m, quad_->state().velocity_mps});
    }
    p_ = quad_->state().position_m;
    v_ = quad_->state().velocity_mps;
  }
  const Vector3d& position() const { return p_; }
  const Vector3d& velocity() const { return v_; }
  double yaw() const { return quad_ ? quad_->state().yaw_rad : 0.0; }
  double tracking_error() const { return tracking_error_; }
  struct Sample {
    double t;
    Vector3d p, v;
  };
  std::vector<Sample> take_substeps() { return std::move(substeps_); }

 private:
  static constexpr double kPhysicsDt = 0.005;
  static constexpr double kSetpointDt = 0.01;
  LoopOptions opt_;
  std::unique_ptr<sim::Quadrotor> quad_;
  std::unique_ptr<sim::PositionController> ctrl_;
  sim::TrajectorySetpoint setpoint_;
  Vector3d hold_ = Vector3d::Zero();
  double t_ = 0.0, sample_due_ = 0.0, tracking_error_ = 0.0;
  Vector3d p_ = Vector3d::Zero(), v_ = Vector3d::Zero();
  std::vector<Sample> substeps_;
};

}  // namespace

LoopResult run_closed_loop(const sim::World& world, const planning::PlannerParameters& params,
                           const LoopOptions& opt) {
  LoopResult r;
  r.scenario = world.spec().name;
  r.seed = world.seed();
  planning::ReplanFsm fsm(params.planner, params.replan);
  fsm.set_goal(opt.hold_s > 0 ? world.start() : world.goal());

  std::vector<trajectory::Trajectory> published;  // the vehicle follows the latest that has started
  std::size_t active = 0;
  auto active_at = [&](double t) -> const trajectory::Trajectory* {
    while (active + 1 < published.size() && published[active + 1].start_time_s <= t + 1e-12) ++active;
    return published.empty() ? nullptr : &published[active];
  };

  Vehicle vehicle(world, opt);
  Vector3d p = world.start(), v = Vector3d::Zero();
  const double dt = 1.0 / opt.step_hz;
  const int sub = std::max(1, static_cast<int>(std::round(opt.truth_hz / opt.step_hz)));
  const double inflate = opt.vehicle_radius_m + opt.inflation_margin_m;
  const double head_start = opt.agents_head_start_s;
  // The moving ellipsoids as kestrel-planner inflates a perception message's: by the larger of
  // the harness's inflation and the planner's obstacles.inflation_m (planner_messages.cpp).
  const double inflate_moving = std::max(inflate, params.replan.obstacles.inflation_m);
  std::unique_ptr<mapping::LocalGrid> grid = make_grid(world, p, opt);
  Vector3d grid_center = p;
  bool in_collision = false;
  const double duration = world.spec().duration_s;
  r.flown.push_back(p);
  r.flown_t.push_back(0.0);
  auto judge = [&](double tj, const Vector3d& pj, const Vector3d& vj) {
    r.l_traj_m += (pj - p).norm();
    p = pj;
    v = vj;
    r.v_max_flown_mps = std::max(r.v_max_flown_mps, v.norm());
    const sim::SphereClearance c = sim::sphere_clearance(world, p, tj + head_start, opt.vehicle_radius_m);
    r.min_clearance_agents_m = std::min(r.min_clearance_agents_m, c.agents_m);
    r.min_clearance_static_m = std::min(r.min_clearance_static_m, c.static_m);
    if (c.in_collision && !in_collision) {
      ++r.collision_episodes;
      r.collision_points.push_back(p);
      if (opt.verbose) {
        const sim::AgentState a = c.agent_index >= 0 ? world.agent(c.agent_index).state(tj + head_start) : sim::AgentState{};
        std::printf("    t=%6.2f COLLISION agent %d (clearance %.2f m) vehicle (%.2f %.2f) v=(%.2f %.2f) agent (%.2f %.2f) "
                    "v=(%.2f %.2f)\n",
                    tj, c.agent_index, c.min_m, p.x(), p.y(), v.x(), v.y(), a.position.x(), a.position.y(),
                    a.velocity.x(), a.velocity.y());
      }
    }
    in_collision = c.in_collision;
  };

  for (int k = 0;; ++k) {
    const double t = k * dt;
    if (opt.hold_s > 0 && t >= opt.hold_s) {
      r.reached = true;
      r.t_arrive_s = t;
      r.end_reason = "held";
      break;
    }
    if (t > duration) {
      r.end_reason = "time out";
      break;
    }
    // Fly from the last step to this one and judge the motion against the truth.
    if (k > 0) {
      if (opt.tracker == LoopOptions::Tracker::kPerfect) {
        for (int j = 1; j <= sub; ++j) {
          const double tj = t - dt + dt * j / sub;
          vehicle.advance_to(tj, active_at(tj));
          if (!published.empty()) judge(tj, vehicle.position(), vehicle.velocity());
        }
      } else {
        // The setpoints come from whichever trajectory is active at each physics step.
        for (int j = 1; j <= sub; ++j) {
          const double tj = t - dt + dt * j / sub;
          vehicle.advance_to(tj, active_at(tj));
        }
        for (const Vehicle::Sample& s : vehicle.take_substeps()) judge(s.t, s.p, s.v);
      }
      r.flown.push_back(p);
      r.flown_t.push_back(t);
      if (opt.verbose && k % 15 == 0) {
        const sim::SphereClearance c = sim::sphere_clearance(world, p, t + head_start, opt.vehicle_radius_m);
        std::printf("    t=%6.2f p=(%.2f %.2f %.2f) |v|=%.2f", t, p.x(), p.y(), p.z(), v.norm());
        if (c.agent_index >= 0) {
          const sim::AgentState a = world.agent(c.agent_index).state(t + head_start);
          std::printf("  nearest agent %d at %.2f m: (%.2f %.2f) v=(%.2f %.2f)", c.agent_index, c.agents_m,
                      a.position.x(), a.position.y(), a.velocity.x(), a.velocity.y());
        }
        std::printf("\n");
      }
    }
    if ((p - grid_center).cwiseAbs().maxCoeff() > opt.grid_recenter_m) {
      grid = make_grid(world, p, opt);
      grid_center = p;
    }
    std::vector<MovingEllipsoid> obstacles;
    for (const sim::AgentState& a : world.agent_states(t + head_start)) {
      MovingEllipsoid e = a.moving_ellipsoid(t);  // where the agent is on its clock, stamped with ours
      e.semi_axes.array() += inflate_moving;
      obstacles.push_back(e);
    }
    planning::FsmInputs in;
    in.now_s = t;
    planning::Odometry odom;
    odom.stamp_s = t;
    odom.position = p;
    odom.velocity = v;
    odom.yaw_rad = vehicle.yaw();
    in.odometry = odom;
    in.grid = grid.get();
    in.grid_stamp_s = t;
    in.obstacles = &obstacles;
    const double cpu0 = thread_cpu_ms();
    const planning::StepOutput out = fsm.step(in);
    const double cpu1 = thread_cpu_ms();
    if (opt.verbose && out.replanned)
      std::printf("    t=%6.2f replan (%s) toward (%.2f %.2f %.2f): %s%s, now %s\n", t, out.reason.c_str(),
                  out.status.local_target.x(), out.status.local_target.y(), out.status.local_target.z(),
                  out.plan ? (out.plan->success ? "planned" : "no plan") : "no plan run",
                  out.trajectory ? ", published" : "", planning::to_string(out.status.state));
    if (out.plan) {
      r.search_ms.push_back(out.plan->search_ms);
      r.optimize_ms.push_back(out.plan->optimize_ms);
      r.check_ms.push_back(out.plan->check_ms);
      r.total_ms.push_back(out.plan->total_ms);
      r.step_cpu_ms.push_back(cpu1 - cpu0);
      r.replan_points.push_back(p);
      if (opt.verbose && out.plan->total_ms > 4.0)
        std::printf("    t=%6.2f SLOW replan %.2f ms: search %.2f (%d exp, %s) opt %.2f (%d rounds, %d it, %d ev) check %.2f %s\n", t,
                    out.plan->total_ms, out.plan->search_ms, out.plan->search_expansions,
                    planning::to_string(out.plan->search_status), out.plan->optimize_ms, out.plan->optimizer_rounds,
                    out.plan->optimizer_iterations, out.plan->optimizer_evaluations, out.plan->check_ms, out.reason.substr(0, 40).c_str());
      if (opt.verbose && !out.plan->success)
        std::printf("    t=%6.2f p=(%.2f %.2f %.2f) |v|=%.2f %s: %s\n", t, p.x(), p.y(), p.z(), v.norm(), out.reason.c_str(),
                    out.plan->failure.c_str());
    }
    if (opt.verbose && out.trajectory && out.status.state == planning::PlannerState::kEmergencyStop)
      std::printf("    t=%6.2f EMERGENCY STOP: %s\n", t, out.status.last_failure.c_str());
    if (out.trajectory) {
      published.push_back(*out.trajectory);
      if (out.status.state == planning::PlannerState::kEmergencyStop) r.emergency_points.push_back(p);
      if (opt.keep_plans) {
        const trajectory::UniformBspline s = out.trajectory->position_spline();
        std::vector<Vector3d> pts;
        for (double ts = s.start_time(); ts <= s.end_time(); ts += 0.05) pts.push_back(s.position(ts));
        r.plans.push_back(std::move(pts));
      }
    }
    if (out.status.state == planning::PlannerState::kGoalReached && opt.hold_s <= 0) {
      r.reached = true;
      r.t_arrive_s = t;
      r.end_reason = "goal reached";
      break;
    }
    if (out.status.state == planning::PlannerState::kFailed) {
      r.end_reason = "failed: " + out.status.last_failure;
      break;
    }
  }
  const planning::PlannerStatusReport& st = fsm.status();
  r.replans = static_cast<int>(st.replans);
  r.failures = static_cast<int>(st.failures);
  r.emergency_stops = static_cast<int>(st.emergency_stops);
  if (r.reached && r.t_arrive_s > 0.0) r.v_mean_mps = r.l_traj_m / r.t_arrive_s;
  r.max_tracking_error_m = vehicle.tracking_error();
  return r;
}

}  // namespace kestrel::bench
