#include "planner_process.hpp"

#include <chrono>
#include <cmath>

#include <spdlog/spdlog.h>

#include "kestrel/common/clock.hpp"
#include "kestrel/runtime/convert.hpp"
#include "kestrel/runtime/topics.hpp"

namespace kestrel::planning {
namespace {

constexpr std::size_t kMaxMapVoxels = 64u << 20;  // LocalGrid's own limit

// The health counter of a failed plan, by the stage that gave up.
const char* failure_counter(const PlanResult& r) {
  if (r.search_status == SearchStatus::kNoPath || r.optimizer_rounds == 0) return "plan_failures_search";
  if (!r.check.collision_free()) return "plan_failures_collides";
  return "plan_failures_limits";
}

// What degrades health, from the state machine's judgement of the last step's inputs: a stale
// stream whether or not a goal is being flown, except while the vehicle is on the ground or
// landing (the camera sees the floor; the state machine rests).
std::string input_problem(const InputAssessment& a) {
  if (a.vehicle_rests()) return "";
  const auto old = [](double age_s) { return " (" + std::to_string(age_s) + " s old)"; };
  if (!a.odometry_ok()) {
    if (!a.odometry_present) return "no vehicle/odometry yet";
    return a.odometry_finite ? "vehicle/odometry stale" + old(a.odometry_age_s) : "vehicle/odometry not finite";
  }
  if (!a.map_fresh) return a.map_present ? "map/local stale" + old(a.map_age_s) : "no map/local yet";
  if (!a.obstacles_ok())
    return a.obstacles_stamped ? "perception/obstacles stale" + old(a.obstacles_age_s) : "no perception/obstacles yet";
  return "";
}

}  // namespace

PlannerProcess::PlannerProcess(runtime::Node& node, const Config& config)
    : node_(node),
      params_(load_planner_parameters(config)),
      replan_(process_replan_config(params_)),
      fsm_(params_.planner, replan_),
      trajectory_pub_(node, topics::planner_trajectory),
      status_pub_(node, topics::planner_status) {
  const ProcessParameters& p = params_.process;
  node_.every(std::chrono::duration<double>(1.0 / p.step_rate_hz), [this] { step("timer"); });
  node_.every(std::chrono::duration<double>(1.0 / p.status_rate_hz), [this] {
    const double now = runtime::now_s();
    // Replans publish their own status; the timer fills the gaps.
    if (now - last_status_s_ >= 0.5 / params_.process.status_rate_hz) publish_status(now);
  });
  node_.every(std::chrono::seconds(1), [this] { update_health(); });

  odometry_sub_ = std::make_unique<runtime::Subscriber<nav_msgs::msg::Odometry>>(
      node, topics::odometry, [this](const nav_msgs::msg::Odometry& m) { on_odometry(m); });
  map_sub_ = std::make_unique<runtime::Subscriber<kestrel_msgs::msg::LocalMap>>(
      node, topics::local_map, [this](const kestrel_msgs::msg::LocalMap& m) { on_map(m); });
  using Source = ProcessParameters::ObstaclesSource;
  if (p.obstacles_source != Source::kNone) {
    obstacles_sub_ = std::make_unique<runtime::Subscriber<kestrel_msgs::msg::ObstacleArray>>(
        node, p.obstacles_source == Source::kSim ? topics::sim_obstacles : topics::perception_obstacles,
        [this](const kestrel_msgs::msg::ObstacleArray& m) { on_obstacles(m); });
  }
  goal_sub_ = std::make_unique<runtime::Subscriber<geometry_msgs::msg::PoseStamped>>(
      node, topics::planner_goal,
      runtime::Subscriber<geometry_msgs::msg::PoseStamped>::Callback(
          [this](const geometry_msgs::msg::PoseStamped& m, const runtime::SampleMeta& meta) { on_goal(m, meta); }));
  vehicle_status_sub_ = std::make_unique<runtime::Subscriber<kestrel_msgs::msg::VehicleStatus>>(
      node, topics::vehicle_status, [this](const kestrel_msgs::msg::VehicleStatus& m) { on_vehicle_status(m); });
  if (p.plan_from_setpoints) {
    setpoint_sub_ = std::make_unique<runtime::Subscriber<kestrel_msgs::msg::PositionSetpoint>>(
        node, topics::vehicle_setpoint, [this](const kestrel_msgs::msg::PositionSetpoint& m) { on_setpoint(m); });
  }

  const auto& s = params_.planner.search;
  spdlog::info("replans every {} s (steps at {} Hz), v_max {} m/s, a_max {} m/s^2, flight box x [{}, {}] y [{}, {}] "
               "z [{}, {}] m; obstacles {} from {} (timeout {} s); plans {}",
               replan_.period_s, p.step_rate_hz, s.max_velocity_mps, s.max_acceleration_mps2,
               s.box_min_xy.x(), s.box_max_xy.x(), s.box_min_xy.y(), s.box_max_xy.y(), s.min_altitude_m,
               s.max_altitude_m, replan_.obstacles_required ? "required" : "optional",
               p.obstacles_source == Source::kSim    ? "sim/obstacles (true agents)"
               : p.obstacles_source == Source::kNone ? "nowhere (map only)"
                                                     : "perception/obstacles",
               replan_.obstacles_timeout_s,
               p.plan_from_setpoints ? "join vehicle/setpoint" : "join their own trajectories");
}

PlannerProcess::~PlannerProcess() {
  odometry_sub_.reset();
  map_sub_.reset();
  obstacles_sub_.reset();
  goal_sub_.reset();
  setpoint_sub_.reset();
  vehicle_status_sub_.reset();
}

void PlannerProcess::bad_input(const std::string& counter, const std::string& why) {
  // A stream of bad messages (100 Hz odometry) is counted in full but reported once a second.
  node_.health().data_error(counter, why, steady_s());
}

void PlannerProcess::on_odometry(const nav_msgs::msg::Odometry& msg) {
  Odometry o;
  const std::string why = msgs::from_msg(msg, &o);
  if (!why.empty()) return bad_input("odometry_malformed", why);
  odometry_ = o;
}

void PlannerProcess::on_map(const kestrel_msgs::msg::LocalMap& msg) {
  std::shared_ptr<const mapping::LocalGrid> grid;
  double stamp = 0.0;
  const std::string why = msgs::from_msg(msg, kMaxMapVoxels, &grid, &stamp);
  if (!why.empty()) return bad_input("maps_malformed", why);
  grid_ = std::move(grid);
  grid_stamp_s_ = stamp;
  step("map");
}

void PlannerProcess::on_obstacles(const kestrel_msgs::msg::ObstacleArray& msg) {
  msgs::ObstacleList list;
  const std::string why = msgs::from_msg(msg, replan_.obstacles.inflation_m, &list);
  if (!why.empty()) return bad_input("obstacle_lists_malformed", why);
  obstacles_ = std::move(list.ellipsoids);
  obstacles_stamp_s_ = list.stamp_s;
  step("obstacles");
}

void PlannerProcess::on_goal(const geometry_msgs::msg::PoseStamped& msg, const runtime::SampleMeta& meta) {
  Eigen::Vector3d goal;
  const std::string why = msgs::from_msg(msg, &goal);
  if (!why.empty()) return bad_input("goals_malformed", why);
  spdlog::info("goal ({:.2f}, {:.2f}, {:.2f})", goal.x(), goal.y(), goal.z());
  goal_received_ns_ = meta.reception_stamp_ns > 0 ? meta.reception_stamp_ns : runtime::now_ns();
  fsm_.set_goal(goal);
  node_.health().count("goals");
  step("goal");
}

void PlannerProcess::on_setpoint(const kestrel_msgs::msg::PositionSetpoint& msg) {
  msgs::Setpoint s;
  const std::string why = msgs::from_msg(msg, &s);
  if (!why.empty()) return bad_input("setpoints_malformed", why);
  setpoint_ = s;
}

void PlannerProcess::on_vehicle_status(const kestrel_msgs::msg::VehicleStatus& msg) {
  VehicleState v;
  const std::string why = msgs::from_msg(msg, &v);
  if (!why.empty()) return bad_input("vehicle_status_malformed", why);
  vehicle_ = v;
}

void PlannerProcess::step(const char* trigger) {
  const double now = runtime::now_s();
  const auto t0 = SteadyClock::now();
  FsmInputs in;
  in.now_s = now;
  in.odometry = odometry_;
  in.grid = grid_.get();
  in.grid_stamp_s = grid_stamp_s_;
  // The state machine judges the list's age: a stale one is not used (when obstacles are required
  // it stops planning, else it plans without them).
  in.obstacles = &obstacles_;
  in.obstacles_stamp_s = obstacles_stamp_s_;
  in.vehicle = vehicle_;
  if (setpoint_) {
    CommandedState c = setpoint_->state;
    c.from_planner = published_.flies_ours(setpoint_->from_trajectory, setpoint_->trajectory_id, c.stamp_s);
    in.commanded = c;
  }

  const StepOutput out = fsm_.step(in);
  inputs_ = out.inputs;
  runtime::Health& h = node_.health();
  h.record_ms("step", ms_since(t0));

  if (out.trajectory) {
    msgs::to_msg(*out.trajectory, out.inputs.obstacles_fresh ? *obstacles_stamp_s_ : 0.0, &trajectory_msg_);
    trajectory_pub_.publish(trajectory_msg_);
    published_.add(out.trajectory->trajectory_id, out.trajectory->start_time_s);
    spdlog::debug("trajectory {} ({}; {}; joins {})", out.trajectory->trajectory_id, out.reason.empty() ? "brake" : out.reason,
                  to_string(out.status.state),
                  !in.commanded ? "own trajectory / odometry"
                  : in.commanded->from_planner ? "own trajectory (the bridge flies it)"
                                               : "the bridge's command");
    ++trajectories_published_;
    // The goal's first plan or turn toward it (not a brake made because the goal was refused or
    // the inputs are bad).
    if (goal_received_ns_ &&
        (out.status.state == PlannerState::kExecuting || out.status.state == PlannerState::kPlanning)) {
      const double ms = 1e-6 * static_cast<double>(runtime::now_ns() - *goal_received_ns_);
      h.record_ms("goal_to_trajectory", ms);
      spdlog::info("first trajectory {} for the goal {:.1f} ms after it arrived", out.trajectory->trajectory_id, ms);
      goal_received_ns_.reset();
    }
  }
  if (out.replanned) after_replan(out);

  const PlannerStatusReport& s = out.status;
  if (s.state == PlannerState::kFailed || s.state == PlannerState::kGoalReached) goal_received_ns_.reset();
  for (const StateTransition& t : out.transitions) {
    if (t.to == PlannerState::kEmergencyStop || t.to == PlannerState::kFailed) {
      spdlog::warn("{} -> {} ({}): {}", to_string(t.from), to_string(t.to), trigger, t.why);
    } else {
      spdlog::info("{} -> {} ({}): {}", to_string(t.from), to_string(t.to), trigger, t.why);
    }
  }
  if (!s.last_failure.empty() && s.last_failure != last_logged_failure_) {
    spdlog::debug("{}", s.last_failure);
    last_logged_failure_ = s.last_failure;
  }
  if (out.replanned || out.trajectory || !out.transitions.empty()) publish_status(now);
}

void PlannerProcess::after_replan(const StepOutput& out) {
  runtime::Health& h = node_.health();
  h.count("replans");
  if (!out.plan) return;
  const PlanResult& r = *out.plan;
  h.record_ms("search", r.search_ms);
  h.record_ms("optimize", r.optimize_ms);
  h.record_ms("check", r.check_ms);
  h.record_ms("total", r.total_ms);
  if (!r.success) {
    h.count("plan_failures");
    h.count(failure_counter(r));
    spdlog::debug("replan ({}) failed: {}", out.reason, r.failure);
  }
}

void PlannerProcess::publish_status(double now_s) {
  msgs::to_msg(fsm_.status(), now_s, &status_msg_);
  status_pub_.publish(status_msg_);
  last_status_s_ = now_s;
}

void PlannerProcess::update_health() {
  runtime::Health& h = node_.health();
  const PlannerStatusReport& s = fsm_.status();
  h.set_counter("trajectories_published", trajectories_published_);
  h.set_counter("plan_attempts", s.replans);
  h.set_counter("failures", s.failures);
  h.set_counter("bad_odometry", s.bad_odometry);
  h.set_counter("stale_map", s.stale_map);
  h.set_counter("stale_obstacles", s.stale_obstacles);
  h.set_counter("repaired_obstacles", s.repaired_obstacles);
  h.set_counter("rejected_goals", s.rejected_goals);
  h.set_counter("emergency_stops", s.emergency_stops);
  h.set_counter("escapes", s.escapes);
  h.set_counter("state_transitions", s.transitions);

  std::string problem = input_problem(inputs_);
  if (problem.empty() && s.state == PlannerState::kEmergencyStop) problem = "emergency stop: " + s.last_failure;
  if (!problem.empty()) {
    h.report_error(problem);
  } else {
    h.clear_data_error_if_quiet(steady_s());  // Running again after 10 s without input problems
  }
}

}  // namespace kestrel::planning
