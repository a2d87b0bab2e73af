// kestrel-mission: flies one scenario through the stack's own topics, as a ground station
// would, and judges it by the simulator's ground truth (closed-loop issue, "the demo").
//
//   wait for every required component's health, the flight controller's link and sim/truth
//   -> ARM -> TAKEOFF to the scenario's start altitude -> START_FOLLOWING -> goal on planner/goal
//   -> fly until sim/truth says the goal is reached (or the time runs out)
//   -> LAND -> write the report folder -> exit 0 on success (goal reached, zero collisions).
//
// While it flies it prints one status line per second. A required component that stops
// reporting health aborts the flight (the launch stops the others) and marks it failed.
// Everything runs on the node's loop thread.
#pragma once

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "geometry_msgs/msg/PoseStamped.h"
#include "kestrel/common/config.hpp"
#include "kestrel/mission/flight_record.hpp"
#include "kestrel/mission/perception_score.hpp"
#include "kestrel/mission/report.hpp"
#include "kestrel/runtime/node.hpp"
#include "kestrel/runtime/pubsub.hpp"
#include "kestrel/sim/top_down_plot.hpp"
#include "kestrel/sim/world.hpp"
#include "kestrel_msgs/msg/BsplineTrajectory.h"
#include "kestrel_msgs/msg/Health.h"
#include "kestrel_msgs/msg/ObstacleArray.h"
#include "kestrel_msgs/msg/PlannerStatus.h"
#include "kestrel_msgs/msg/SimTruth.h"
#include "kestrel_msgs/msg/VehicleCommand.h"
#include "kestrel_msgs/msg/VehicleCommandAck.h"
#include "kestrel_msgs/msg/VehicleStatus.h"

namespace kestrel::mission {

struct MissionParams {
  std::vector<std::string> required_components;
  double startup_timeout_s = 60.0;
  double takeoff_altitude_m = 0.0;  // 0: the scenario's start altitude
  double takeoff_timeout_s = 30.0;
  double goal_timeout_s = 120.0;
  double land_timeout_s = 30.0;
  double command_timeout_s = 10.0;
  double health_timeout_s = 3.0;
  double perception_gate_m = 1.0;
  // > 0: instead of flying to the goal, hold the start position this long (the planner keeps it
  // safe: the corridor_person dodge test); success is then zero collisions over the hold.
  double hover_s = 0.0;
  // true: a collision ends the flight there (outcome "collided", then LAND), as it would end a
  // real one. Success is unchanged - any collision fails the flight - but a benchmark of dense
  // worlds is not kept flying into people for the rest of goal_timeout_s.
  bool end_at_first_collision = false;
  std::string report_dir;
  static MissionParams from_config(const Config& c, const std::string& report_dir_flag);
};

class MissionProcess {
 public:
  MissionProcess(runtime::Node& node, const Config& config, const std::string& report_dir_flag);

 private:
  enum class Phase { WaitComponents, Arm, Takeoff, Follow, Fly, Land, Done };
  void tick();
  void status_line();
  void on_truth(const kestrel_msgs::msg::SimTruth& t);
  void on_obstacles(const kestrel_msgs::msg::ObstacleArray& o, const runtime::SampleMeta& meta);
  void on_trajectory(const kestrel_msgs::msg::BsplineTrajectory& t, const runtime::SampleMeta& meta);
  void on_status(const kestrel_msgs::msg::PlannerStatus& s);
  void on_health(const kestrel_msgs::msg::Health& h);
  void note_first_collision(const kestrel_msgs::msg::SimTruth& t);
  void send(uint8_t command, float altitude_m = 0.0f);
  bool command_done(bool* accepted);
  void finish(const std::string& outcome);
  void write_report();
  double now() const;  // seconds since start (steady)
  std::string missing_components() const;

  runtime::Node& node_;
  MissionParams params_;
  Phase phase_ = Phase::WaitComponents;
  double phase_since_ = 0.0;
  double start_steady_ = 0.0;

  // What the stack and the simulator say.
  std::optional<kestrel_msgs::msg::SimTruth> truth_;
  double truth_offset_s_ = 0.0;  // stamp (s since epoch) - sim time
  std::optional<double> agents_offset_s_;  // sim time - the agents' clock, once they walk
  std::unique_ptr<sim::World> world_;
  std::optional<kestrel_msgs::msg::VehicleStatus> vehicle_;
  std::optional<kestrel_msgs::msg::PlannerStatus> planner_;
  struct ComponentSeen {
    kestrel_msgs::msg::Health last;
    double received = 0.0;
    double cpu_sum = 0.0;
    int cpu_samples = 0;
    double rss_max = 0.0;
    bool during_flight = false;
  };
  std::map<std::string, ComponentSeen> components_;
  uint32_t request_id_ = 0;
  uint8_t pending_command_ = 0;
  double command_sent_ = 0.0;
  std::optional<kestrel_msgs::msg::VehicleCommandAck> ack_;

  // The judge.
  FlightRecord record_;
  PerceptionScore perception_;
  std::vector<double> replan_ms_, search_ms_, optimize_ms_, check_ms_;
  std::vector<double> depth_to_obstacles_ms_, depth_to_trajectory_ms_;
  std::vector<double> perception_p50_ms_, perception_p99_ms_;
  uint32_t last_replans_ = 0;
  std::vector<Eigen::Vector3d> replan_points_;
  std::vector<sim::PlotEllipse> seen_obstacles_;
  double last_ellipse_s_ = -1.0;
  std::string outcome_;
  bool failed_abort_ = false;
  std::optional<double> emergency_stop_since_s_;  // sim time the planner last entered EMERGENCY_STOP
  std::optional<CollisionContext> first_collision_;

  runtime::Publisher<kestrel_msgs::msg::VehicleCommand> command_pub_;
  runtime::Publisher<geometry_msgs::msg::PoseStamped> goal_pub_;
  runtime::Subscriber<kestrel_msgs::msg::VehicleCommandAck> ack_sub_;
  runtime::Subscriber<kestrel_msgs::msg::SimTruth> truth_sub_;
  runtime::Subscriber<kestrel_msgs::msg::VehicleStatus> vehicle_sub_;
  runtime::Subscriber<kestrel_msgs::msg::PlannerStatus> planner_sub_;
  runtime::Subscriber<kestrel_msgs::msg::ObstacleArray> obstacles_sub_;
  runtime::Subscriber<kestrel_msgs::msg::BsplineTrajectory> trajectory_sub_;
  runtime::Subscriber<kestrel_msgs::msg::Health> health_sub_;
};

}  // namespace kestrel::mission
