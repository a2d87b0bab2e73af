// Scenario files (config/scenarios/<name>.yaml): what a simulated world is made of before its
// random parts are drawn — bounds, floor, explicit and random static obstacles, explicit and
// random agents, start, goal and vehicle limits. The format (every key, meaning, unit) is in
// components/sim/README.md. Paper §V: Table I (40x10x3 m) and Table II (20x20x3 m) worlds.
//
// Loading is strict (kestrel::Config): an unknown key, a wrong type, a non-positive size or an
// explicit obstacle outside the bounds throws kestrel::ConfigError with one line naming the file
// and the key. Checks that need the generated world (start/goal clearance, reachability) are
// made by World's constructor with the same kind of message.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "kestrel/common/config.hpp"
#include "kestrel/sim/agents.hpp"
#include "kestrel/sim/primitives.hpp"

namespace kestrel::sim {

struct VehicleLimits {
  double radius_m = 0.2;  // the vehicle as a sphere, for validation and truth
  double v_max_mps = 2.5;
  double a_max_mps2 = 4.0;
};

// `static_obstacles.random[i]`: `count` obstacles drawn uniformly in `region`.
struct RandomObstacles {
  enum class Shape { kBox, kCylinder };
  Shape shape = Shape::kBox;
  int count = 0;  // given, or density_per_m2 x region area rounded
  Eigen::Vector2d region_min = Eigen::Vector2d::Zero(), region_max = Eigen::Vector2d::Zero();
  Eigen::Vector3d size_min = Eigen::Vector3d::Ones(), size_max = Eigen::Vector3d::Ones();  // box extents
  bool random_yaw = false;                                        // box
  double radius_min_m = 0.3, radius_max_m = 0.3;                  // cylinder
  double height_min_m = 3.0, height_max_m = 3.0;                  // cylinder
  double keep_clear_m = 1.0;  // footprint gap to start, goal and explicit agents' paths
  double min_gap_m = 0.0;     // footprint gap to every obstacle placed before it
  std::string key;
};

// `agents.random[i]`: `count` agents placed uniformly in `region`, heading uniformly random.
struct RandomAgents {
  enum class Model { kConstantVelocity, kStopAndGo, kRandomAcceleration };
  Model model = Model::kConstantVelocity;
  int count = 0;
  AgentShape shape = AgentShape::kEllipsoid;
  Eigen::Vector3d size_m = Eigen::Vector3d(0.6, 0.6, 1.8);
  double speed_min_mps = 1.0, speed_max_mps = 1.0;  // initial speed
  double go_min_s = 3.0, go_max_s = 3.0, stop_min_s = 2.0, stop_max_s = 2.0;  // stop_and_go
  RandomAccelerationMotion accel;  // random_acceleration (initial velocity and seed are drawn)
  Eigen::Vector2d region_min = Eigen::Vector2d::Zero(), region_max = Eigen::Vector2d::Zero();
  double keep_clear_m = 1.5;  // gap to start and goal at t = 0
  std::string key;
};

struct ScenarioSpec {
  std::string name;
  std::string description;
  std::string source;  // file name, for messages
  uint32_t seed = 1;   // default seed; World can override it
  double duration_s = 60.0;
  Aabb bounds;
  bool floor = true;  // render and count a ground plane at z = 0
  Eigen::Vector3d start = Eigen::Vector3d::Zero(), goal = Eigen::Vector3d::Zero();
  double start_yaw_rad = 0.0;  // default: facing the goal
  VehicleLimits vehicle;
  std::vector<StaticObstacle> obstacles;  // explicit boxes, cylinders and walls (as boxes)
  std::vector<RandomObstacles> random_obstacles;
  std::vector<AgentSpec> agents;          // explicit; random_acceleration seeds derive from the world seed
  std::vector<RandomAgents> random_agents;
};

ScenarioSpec load_scenario(const std::string& path);
// Reads every key of `root` (and rejects the rest) into a spec.
ScenarioSpec parse_scenario(const Config& root);

// Scenario names ("paper_table1") are resolved by kestrel::scenario_path (common/paths.hpp).
// The names of the scenario files in a directory, sorted.
std::vector<std::string> list_scenarios(const std::string& dir);

// Throws ConfigError "<source>: key '<key>': <what>", as Config::fail does.
[[noreturn]] void scenario_error(const ScenarioSpec& spec, const std::string& key, const std::string& what);

}  // namespace kestrel::sim
