// One closed-loop flight of the planner library through a simulated world (Table II harness):
// the replan state machine gets, at every step, odometry from the vehicle following the published
// B-splines (each takes over at its start time, as the fc bridge does) — either the simulator's
// quadrotor (kestrel_sim_vehicle: translational dynamics with attitude/thrust lags and drag,
// flown by the PX4-like position controller from position/velocity/acceleration setpoints
// sampled at 100 Hz, physics at 200 Hz) or a perfect tracker that is the spline — the true agent
// ellipsoids inflated by the vehicle radius and a margin with their true current velocity (the
// paper's "obstacles known", constant-velocity prediction), and a 10 x 10 x 4 m local grid at
// 0.1 m rasterised from the true static world around the vehicle (re-centred as it moves, as
// the map server does). Collisions and clearance are judged against the TRUE agent motion and
// static world with a sphere of the vehicle radius, at truth_hz.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "kestrel/planning/planner_parameters.hpp"
#include "kestrel/sim/world.hpp"

namespace kestrel::bench {

struct LoopOptions {
  enum class Tracker { kQuadrotor, kPerfect };
  Tracker tracker = Tracker::kQuadrotor;
  double step_hz = 30.0;          // planner steps (new obstacle information each step)
  double truth_hz = 300.0;        // clearance / collision judging and path length
  double vehicle_radius_m = 0.2;  // the judged sphere (scenario's vehicle radius when given)
  double inflation_margin_m = 0.15;  // ellipsoids and grid are inflated by radius + this
  Eigen::Vector3d grid_size_m = Eigen::Vector3d(10.0, 10.0, 4.0);
  double grid_resolution_m = 0.1;
  double grid_recenter_m = 0.5;   // re-rasterise when the vehicle is this far from the grid centre
  // The agents' clock when the goal is set (t = 0). kestrel-sim starts the agents when the
  // vehicle enters OFFBOARD, and the mission sends the goal once the climb is done, about 1.6 s
  // later: so in the system benchmark the agents meet the vehicle that much further along their
  // paths than here by default (0). With ~1.6 this harness flies what the system flies.
  double agents_head_start_s = 0.0;
  // > 0: the goal is the start, held this long (kestrel-mission's hover_s, the corridor_person
  // dodge test); success is then no collision over the hold.
  double hold_s = 0.0;
  bool keep_plans = false;        // keep every published trajectory (for pictures)
  bool verbose = false;           // print every failed replan and emergency stop
};

struct LoopResult {
  std::string scenario;
  uint32_t seed = 0;
  bool reached = false;
  int collision_episodes = 0;     // separate stretches of time in collision
  double t_arrive_s = 0.0;        // goal set at t = 0 until GOAL_REACHED
  double l_traj_m = 0.0;
  double v_mean_mps = 0.0;
  double v_max_flown_mps = 0.0;
  double max_tracking_error_m = 0.0;  // vehicle vs the active spline
  double min_clearance_agents_m = 1e9;
  double min_clearance_static_m = 1e9;
  int replans = 0, failures = 0, emergency_stops = 0;
  std::vector<double> search_ms, optimize_ms, check_ms, total_ms;  // per replan attempt (wall clock)
  std::vector<double> step_cpu_ms;  // thread CPU time of each planner step that replanned
  std::vector<Eigen::Vector3d> flown;
  std::vector<double> flown_t;
  std::vector<Eigen::Vector3d> replan_points, collision_points, emergency_points;
  std::vector<std::vector<Eigen::Vector3d>> plans;  // sampled published trajectories (keep_plans)
  std::string end_reason;
  bool success() const { return reached && collision_episodes == 0; }
};

LoopResult run_closed_loop(const sim::World& world, const planning::PlannerParameters& params,
                           const LoopOptions& options);

}  // namespace kestrel::bench
