// kestrel-mission: flies the simulator's scenario through the stack's own topics with the mission
// sequencer (components/mission: ARM -> TAKEOFF -> START_FOLLOWING -> goal -> LAND, decided from
// vehicle/status and odometry, as a ground station flies a real vehicle), and judges the flight by
// the simulator's ground truth alone (sim/truth), writing the report.
//
//   wait for every required component's health, the flight controller's link and sim/truth
//   -> the sequence -> the flight ends when sim/truth says the goal is reached (or the first
//      collision, with end_at_first_collision), or the plan's hold / goal time runs out
//   -> LAND -> landed and disarmed -> report folder -> exit 0 on success (goal reached, zero collisions).
//
// While it flies it prints one status line per second. A required component that stops
// reporting health aborts the flight (the launch stops the others) and marks it failed.
// Everything runs on the node's loop thread.
#pragma once

#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "kestrel/common/config.hpp"
#include "kestrel/common/parameters.hpp"
#include "kestrel/evaluation/flight_record.hpp"
#include "kestrel/evaluation/perception_score.hpp"
#include "kestrel/evaluation/report.hpp"
#include "kestrel/mission/component_watch.hpp"
#include "kestrel/mission/sequencer.hpp"
#include "kestrel/runtime/node.hpp"
#include "kestrel/runtime/pubsub.hpp"
#include "kestrel/sim/top_down_plot.hpp"
#include "kestrel/sim/world.hpp"
#include "geometry_msgs/msg/PoseStamped.h"
#include "kestrel_msgs/msg/BsplineTrajectory.h"
#include "kestrel_msgs/msg/Health.h"
#include "kestrel_msgs/msg/ObstacleArray.h"
#include "kestrel_msgs/msg/PlannerStatus.h"
#include "kestrel_msgs/msg/SimTruth.h"
#include "kestrel_msgs/msg/VehicleCommand.h"
#include "kestrel_msgs/msg/VehicleCommandAck.h"
#include "kestrel_msgs/msg/VehicleStatus.h"
#include "nav_msgs/msg/Odometry.h"

namespace kestrel::evaluation {

struct MissionParams {
  std::vector<std::string> required_components = {"sim", "perception", "map", "planner", "fc_bridge"};
  double startup_timeout_s = 60.0;
  double takeoff_altitude_m = 0.0;  // 0: the scenario's start altitude
  double goal_timeout_s = 120.0;
  double health_timeout_s = 3.0;
  double perception_gate_m = 1.0;
  // > 0: instead of flying to the goal, hold the start position this long (the planner keeps it
  // safe: the corridor_person dodge test); success is then zero collisions over the hold.
  double hover_s = 0.0;
  // true: a collision ends the flight there (outcome "collided", then LAND), as it would end a
  // real one. Success is unchanged - any collision fails the flight - but a benchmark of dense
  // worlds is not kept flying into people for the rest of goal_timeout_s.
  bool end_at_first_collision = false;
  std::string report_dir = "report";
  mission::SequencerConfig sequencer;  // takeoff_timeout_s, land_timeout_s, command_timeout_s
};

// Every key of config/mission.yaml (parameters.hpp).
void declare_parameters(ParameterDeclarations& d, MissionParams& p);
ParameterDocs mission_parameter_docs();

class MissionProcess {
 public:
  MissionProcess(runtime::Node& node, const Config& config, const std::string& report_dir_flag);

 private:
  void tick();
  void wait_for_components(double now_s);
  void judge_flight();
  void status_line();
  void on_truth(const kestrel_msgs::msg::SimTruth& t);
  void on_obstacles(const kestrel_msgs::msg::ObstacleArray& o, const runtime::SampleMeta& meta);
  void on_trajectory(const kestrel_msgs::msg::BsplineTrajectory& t, const runtime::SampleMeta& meta);
  void on_status(const kestrel_msgs::msg::PlannerStatus& s);
  void on_health(const kestrel_msgs::msg::Health& h);
  void note_first_collision(const kestrel_msgs::msg::SimTruth& t);
  void finish(const std::string& outcome);
  void write_report();
  MissionReport build_report() const;
  std::string draw_flight(const MissionReport& r, const std::string& dir) const;
  std::string recording_in(const std::string& dir) const;
  double now() const;  // the system clock, s: the stamps' clock

  runtime::Node& node_;
  MissionParams params_;
  mission::MissionSequencer sequencer_;
  mission::ComponentWatch watch_;
  bool done_ = false;
  double started_s_ = 0.0;
  // When this process started, on the file system's clock (is a flight.mcap this flight's?).
  std::filesystem::file_time_type started_ = std::filesystem::file_time_type::clock::now();

  // What the stack and the simulator say.
  std::optional<kestrel_msgs::msg::SimTruth> truth_;
  double truth_offset_s_ = 0.0;  // stamp (s since epoch) - sim time
  std::optional<double> agents_offset_s_;  // sim time - the agents' clock, once they walk
  std::unique_ptr<sim::World> world_;
  std::optional<mission::VehicleState> vehicle_;
  std::optional<mission::VehicleOdometry> odometry_;
  std::optional<mission::CommandAck> ack_;
  std::optional<kestrel_msgs::msg::PlannerStatus> planner_;
  struct ComponentSeen {
    kestrel_msgs::msg::Health last;
    double cpu_sum = 0.0;
    int cpu_samples = 0;
    double rss_max = 0.0;
  };
  std::map<std::string, ComponentSeen> components_;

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
  std::optional<double> emergency_stop_since_s_;  // sim time the planner last entered EMERGENCY_STOP
  std::optional<CollisionContext> first_collision_;

  runtime::Publisher<kestrel_msgs::msg::VehicleCommand> command_pub_;
  runtime::Publisher<geometry_msgs::msg::PoseStamped> goal_pub_;
  runtime::Subscriber<kestrel_msgs::msg::VehicleCommandAck> ack_sub_;
  runtime::Subscriber<kestrel_msgs::msg::SimTruth> truth_sub_;
  runtime::Subscriber<kestrel_msgs::msg::VehicleStatus> vehicle_sub_;
  runtime::Subscriber<nav_msgs::msg::Odometry> odometry_sub_;
  runtime::Subscriber<kestrel_msgs::msg::PlannerStatus> planner_sub_;
  runtime::Subscriber<kestrel_msgs::msg::ObstacleArray> obstacles_sub_;
  runtime::Subscriber<kestrel_msgs::msg::BsplineTrajectory> trajectory_sub_;
  runtime::Subscriber<kestrel_msgs::msg::Health> health_sub_;
};

}  // namespace kestrel::evaluation
