#include "closed_loop.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <memory>

#include "kestrel/mapping/local_grid.hpp"
#include "kestrel/planning/replan_fsm.hpp"
#include "kestrel/sim/truth.hpp"

namespace kestrel::bench {
namespace {

using Eigen::Vector3d;

// CPU time of this thread: what a replan costs on one core, whatever else the machine runs.
double thread_cpu_ms() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return ts.tv_sec * 1e3 + ts.tv_nsec * 1e-6;
}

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

}  // namespace

LoopResult run_closed_loop(const sim::World& world, const planning::PlannerParameters& params,
                           const LoopOptions& opt) {
  LoopResult r;
  r.scenario = world.spec().name;
  r.seed = world.seed();
  planning::ReplanFsm fsm(params.planner, params.replan);
  fsm.set_goal(world.goal());

  std::vector<planning::Trajectory> published;  // the tracker keeps the latest that has started
  std::size_t active = 0;
  auto position_at = [&](double t, Vector3d* p, Vector3d* v) {
    while (active + 1 < published.size() && published[active + 1].start_time_s <= t + 1e-12) ++active;
    if (published.empty()) return false;
    const planning::UniformBspline s = published[active].position_spline();
    *p = s.position(t);
    *v = s.velocity(t);
    return true;
  };

  Vector3d p = world.start(), v = Vector3d::Zero();
  const double dt = 1.0 / opt.step_hz;
  const int sub = std::max(1, static_cast<int>(std::round(opt.truth_hz / opt.step_hz)));
  const double inflate = opt.vehicle_radius_m + opt.inflation_margin_m;
  std::unique_ptr<mapping::LocalGrid> grid = make_grid(world, p, opt);
  Vector3d grid_center = p;
  bool in_collision = false;
  const double duration = world.spec().duration_s;
  r.flown.push_back(p);
  r.flown_t.push_back(0.0);

  for (int k = 0;; ++k) {
    const double t = k * dt;
    if (t > duration) {
      r.end_reason = "time out";
      break;
    }
    // Judge the motion since the last step against the truth.
    if (k > 0) {
      for (int j = 1; j <= sub; ++j) {
        const double tj = t - dt + dt * j / sub;
        Vector3d pj, vj;
        if (!position_at(tj, &pj, &vj)) continue;
        r.l_traj_m += (pj - p).norm();
        p = pj;
        v = vj;
        r.v_max_flown_mps = std::max(r.v_max_flown_mps, v.norm());
        const sim::SphereClearance c = sim::sphere_clearance(world, p, tj, opt.vehicle_radius_m);
        r.min_clearance_agents_m = std::min(r.min_clearance_agents_m, c.agents_m);
        r.min_clearance_static_m = std::min(r.min_clearance_static_m, c.static_m);
        if (c.in_collision && !in_collision) {
          ++r.collision_episodes;
          r.collision_points.push_back(p);
          if (opt.verbose) {
            const sim::AgentState a = c.agent_index >= 0 ? world.agent(c.agent_index).state(tj) : sim::AgentState{};
            std::printf("    t=%6.2f COLLISION agent %d (clearance %.2f m) vehicle (%.2f %.2f) v=(%.2f %.2f) agent (%.2f %.2f) "
                        "v=(%.2f %.2f)\n",
                        tj, c.agent_index, c.min_m, p.x(), p.y(), v.x(), v.y(), a.position.x(), a.position.y(),
                        a.velocity.x(), a.velocity.y());
          }
        }
        in_collision = c.in_collision;
      }
      r.flown.push_back(p);
      r.flown_t.push_back(t);
      if (opt.verbose && k % 15 == 0)
        std::printf("    t=%6.2f p=(%.2f %.2f %.2f) |v|=%.2f\n", t, p.x(), p.y(), p.z(), v.norm());
    }
    if ((p - grid_center).cwiseAbs().maxCoeff() > opt.grid_recenter_m) {
      grid = make_grid(world, p, opt);
      grid_center = p;
    }
    std::vector<MovingEllipsoid> obstacles;
    for (const sim::AgentState& a : world.agent_states(t)) {
      MovingEllipsoid e = a.moving_ellipsoid(t);
      e.semi_axes.array() += inflate;
      obstacles.push_back(e);
    }
    planning::FsmInputs in;
    in.now_s = t;
    planning::Odometry odom;
    odom.stamp_s = t;
    odom.position = p;
    odom.velocity = v;
    in.odometry = odom;
    in.grid = grid.get();
    in.grid_stamp_s = t;
    in.obstacles = &obstacles;
    const double cpu0 = thread_cpu_ms();
    const planning::StepOutput out = fsm.step(in);
    const double cpu1 = thread_cpu_ms();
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
        const planning::UniformBspline s = out.trajectory->position_spline();
        std::vector<Vector3d> pts;
        for (double ts = s.start_time(); ts <= s.end_time(); ts += 0.05) pts.push_back(s.position(ts));
        r.plans.push_back(std::move(pts));
      }
    }
    if (out.status.state == planning::PlannerState::kGoalReached) {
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
  return r;
}

}  // namespace kestrel::bench
