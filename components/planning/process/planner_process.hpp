// kestrel-planner: the DDS shell around kestrel::planning::ReplanFsm (planner issue, item 4).
//   in:  vehicle/odometry, map/local, perception/obstacles, planner/goal, vehicle/setpoint,
//        vehicle/status (disarmed on the ground, the state machine rests)
//   out: planner/trajectory (each new plan or brake), planner/status (every replan and at
//        process.status_rate_hz), system/health "planner" (timings, counters per failure reason)
//
// The state machine steps on a timer (process.step_rate_hz) and at once on every goal, map and
// obstacle list, so a goal gets its first trajectory and a predicted collision its replan
// without waiting for the timer. Replanning itself is the state machine's: every replan.period_s
// and at once when the current trajectory is predicted to collide.
//
// Threads: every callback and timer runs on the node's loop thread (Subscriber's default
// delivery: Fast DDS threads only queue samples, overflow is counted in health), the only thread
// that touches the state machine and the inputs, so nothing here locks. A replan (p99 a few ms)
// runs on that thread; the queues hold the samples that arrive meanwhile.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "kestrel/common/config.hpp"
#include "kestrel/planning/planner_parameters.hpp"
#include "kestrel/planning/replan_fsm.hpp"
#include "kestrel/runtime/node.hpp"
#include "kestrel/runtime/pubsub.hpp"
#include "planner_messages.hpp"
#include "published_trajectories.hpp"

namespace kestrel::planning {

class PlannerProcess {
 public:
  // Throws ConfigError (naming file and key) for bad parameters.
  PlannerProcess(runtime::Node& node, const Config& config);
  ~PlannerProcess();

 private:
  void on_odometry(const nav_msgs::msg::Odometry& msg);
  void on_map(const kestrel_msgs::msg::LocalMap& msg);
  void on_obstacles(const kestrel_msgs::msg::ObstacleArray& msg);
  void on_goal(const geometry_msgs::msg::PoseStamped& msg, const runtime::SampleMeta& meta);
  void on_setpoint(const kestrel_msgs::msg::PositionSetpoint& msg);
  void on_vehicle_status(const kestrel_msgs::msg::VehicleStatus& msg);
  void step(const char* trigger);
  void after_replan(const StepOutput& out);
  void publish_status(double now_s);
  void update_health();
  void bad_input(const std::string& counter, const std::string& why);

  runtime::Node& node_;
  PlannerParameters params_;
  ReplanConfig replan_;  // process_replan_config(params_)
  ReplanFsm fsm_;

  std::optional<Odometry> odometry_;
  std::shared_ptr<const mapping::LocalGrid> grid_;
  double grid_stamp_s_ = 0.0;
  std::vector<MovingEllipsoid> obstacles_;
  std::optional<double> obstacles_stamp_s_;
  std::optional<msgs::Setpoint> setpoint_;
  std::optional<VehicleState> vehicle_;
  InputAssessment inputs_;  // the state machine's judgement of the last step's inputs (health reads it)
  PublishedTrajectories published_;

  std::optional<int64_t> goal_received_ns_;  // until the goal's first trajectory is out
  std::string last_logged_failure_;
  double last_status_s_ = -1e300;
  uint64_t trajectories_published_ = 0;

  runtime::Publisher<kestrel_msgs::msg::BsplineTrajectory> trajectory_pub_;
  runtime::Publisher<kestrel_msgs::msg::PlannerStatus> status_pub_;
  kestrel_msgs::msg::BsplineTrajectory trajectory_msg_;
  kestrel_msgs::msg::PlannerStatus status_msg_;
  // Last: subscriptions start delivering once everything above exists.
  std::unique_ptr<runtime::Subscriber<nav_msgs::msg::Odometry>> odometry_sub_;
  std::unique_ptr<runtime::Subscriber<kestrel_msgs::msg::LocalMap>> map_sub_;
  std::unique_ptr<runtime::Subscriber<kestrel_msgs::msg::ObstacleArray>> obstacles_sub_;
  std::unique_ptr<runtime::Subscriber<geometry_msgs::msg::PoseStamped>> goal_sub_;
  std::unique_ptr<runtime::Subscriber<kestrel_msgs::msg::PositionSetpoint>> setpoint_sub_;
  std::unique_ptr<runtime::Subscriber<kestrel_msgs::msg::VehicleStatus>> vehicle_status_sub_;
};

}  // namespace kestrel::planning
