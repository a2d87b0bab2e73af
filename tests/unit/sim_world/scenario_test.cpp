// Scenario loading: every kind of invalid file stops with one line naming file, key and problem;
// every shipped scenario loads for many seeds.
#include "kestrel/sim/scenario.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "kestrel/common/paths.hpp"
#include "kestrel/sim/world.hpp"
#include "test_worlds.hpp"

using namespace kestrel::sim;
using kestrel::sim::tw::error_of;
using kestrel::sim::tw::yaml_of;
using ::testing::HasSubstr;
using ::testing::StartsWith;

TEST(ScenarioValidation, UnknownKeyAnywhere) {
  EXPECT_EQ(error_of(yaml_of("colour: red\n")), "test.yaml: unknown key 'colour'");
  EXPECT_EQ(error_of(yaml_of("static_obstacles:\n  boxes:\n    - {center: [5, 5, 1], size: [1, 1, 1], colour: red}\n")),
            "test.yaml: unknown key 'static_obstacles.boxes[0].colour'");
}

TEST(ScenarioValidation, MissingOrIllTypedKey) {
  EXPECT_EQ(error_of(yaml_of("").replace(yaml_of("").find("vehicle:"), 8, "vehicles:")),
            "test.yaml: missing key 'vehicle.radius_m' (expected double)");
  EXPECT_EQ(error_of(yaml_of("agents:\n  explicit:\n    - {shape: ellipsoid, size: [0.6, 0.6, 1.8], motion: teleport}\n")),
            "test.yaml: key 'agents.explicit[0].motion': expected one of constant_velocity, waypoints, stop_and_go, "
            "random_acceleration, got 'teleport'");
}

TEST(ScenarioValidation, ObstacleOutsideTheBounds) {
  EXPECT_EQ(error_of(yaml_of("static_obstacles:\n  boxes:\n    - {center: [9.8, 5, 1], size: [1, 1, 1]}\n")),
            "test.yaml: key 'static_obstacles.boxes[0].center': obstacle extends outside the bounds: it spans "
            "[9.3, 4.5, 0.5] to [10.3, 5.5, 1.5], the bounds are [0, 0, 0] to [10, 10, 3]");
  EXPECT_THAT(error_of(yaml_of("static_obstacles:\n  cylinders:\n    - {center: [5, 5], radius_m: 0.5, height_m: 3.5}\n")),
              StartsWith("test.yaml: key 'static_obstacles.cylinders[0].center': obstacle extends outside the bounds"));
}

TEST(ScenarioValidation, NegativeOrZeroSize) {
  EXPECT_EQ(error_of(yaml_of("static_obstacles:\n  boxes:\n    - {center: [5, 5, 1], size: [1, -1, 1]}\n")),
            "test.yaml: key 'static_obstacles.boxes[0].size': must be > 0 in every axis, got [1, -1, 1]");
  EXPECT_EQ(error_of(yaml_of("static_obstacles:\n  cylinders:\n    - {center: [5, 5], radius_m: 0, height_m: 2}\n")),
            "test.yaml: key 'static_obstacles.cylinders[0].radius_m': must be > 0, got 0");
  EXPECT_EQ(error_of(yaml_of("static_obstacles:\n  walls:\n    - {from: [5, 5], to: [5, 5], thickness_m: 0.1, height_m: 2}\n")),
            "test.yaml: key 'static_obstacles.walls[0].to': length must be > 0: the wall's ends coincide");
  EXPECT_EQ(error_of(yaml_of("agents:\n  explicit:\n    - {shape: cylinder, size: [0.6, 0.5, 1.8], motion: constant_velocity, "
                             "start: [5, 5], velocity_mps: [1, 0]}\n")),
            "test.yaml: key 'agents.explicit[0].size': a cylinder's x and y sizes are its diameter and must be equal, got "
            "[0.6, 0.5, 1.8]");
}

TEST(ScenarioValidation, StartOrGoalInsideOrTooCloseToAnObstacle) {
  EXPECT_EQ(error_of(yaml_of("static_obstacles:\n  boxes:\n    - {center: [1, 1, 1], size: [1, 1, 2]}\n")),
            "test.yaml: key 'start': inside static obstacle 'static_obstacles.boxes[0]': clearance -0.5 m, needs >= "
            "vehicle.radius_m + 0.1 = 0.3 m");
  // The goal (9, 9, 1) is 0.2 m from the face x = 9.2.
  EXPECT_EQ(error_of(yaml_of("static_obstacles:\n  boxes:\n    - {center: [9.5, 9, 1], size: [0.6, 0.6, 2]}\n")),
            "test.yaml: key 'goal': too close to static obstacle 'static_obstacles.boxes[0]': clearance 0.2 m, needs >= "
            "vehicle.radius_m + 0.1 = 0.3 m");
  tw::Base outside;
  outside.start = "[0.1, 5, 1]";
  EXPECT_EQ(error_of(yaml_of("", outside)),
            "test.yaml: key 'start': the vehicle (radius vehicle.radius_m) does not fit inside the bounds there");
}

TEST(ScenarioValidation, GoalUnreachable) {
  const std::string wall = "static_obstacles:\n  walls:\n    - {from: [5, 0], to: [5, 10], thickness_m: 0.2, height_m: 3}\n";
  EXPECT_EQ(error_of(yaml_of(wall)),
            "test.yaml: key 'goal': unreachable from the start for a sphere of radius 0.2 m through the static obstacles "
            "(voxel search at 0.2 m, seed 1)");
  // The same wall with a 1 m door is passable; with a 0.3 m slit (narrower than the 0.4 m vehicle) it is not.
  auto split = [](double gap) {
    const double a = 5.0 - gap / 2, b = 5.0 + gap / 2;
    return "static_obstacles:\n  walls:\n    - {from: [5, 0], to: [5, " + std::to_string(a) +
           "], thickness_m: 0.2, height_m: 3}\n    - {from: [5, " + std::to_string(b) +
           "], to: [5, 10], thickness_m: 0.2, height_m: 3}\n";
  };
  EXPECT_EQ(error_of(yaml_of(split(1.0))), "");
  EXPECT_THAT(error_of(yaml_of(split(0.3))), HasSubstr("key 'goal': unreachable"));
  // A wall that leaves 0.8 m above it is passable in 3D.
  EXPECT_EQ(error_of(yaml_of("static_obstacles:\n  walls:\n    - {from: [5, 0], to: [5, 10], thickness_m: 0.2, height_m: 2.2}\n")), "");
}

TEST(ScenarioValidation, AgentsInsideObstaclesAndImpossibleGeneration) {
  const std::string box = "static_obstacles:\n  boxes:\n    - {center: [5, 5, 1], size: [2, 2, 2]}\n";
  EXPECT_EQ(error_of(yaml_of(box + "agents:\n  explicit:\n    - {shape: ellipsoid, size: [0.6, 0.6, 1.8], motion: "
                                   "constant_velocity, start: [5.5, 5], velocity_mps: [1, 0]}\n")),
            "test.yaml: key 'agents.explicit[0].start': the agent starts inside a static obstacle at (5.5, 5)");
  EXPECT_THAT(error_of(yaml_of(box + "agents:\n  explicit:\n    - {shape: ellipsoid, size: [0.6, 0.6, 1.8], motion: waypoints, "
                                     "waypoints: [{xy: [2, 5]}, {xy: [8, 5]}], speed_mps: 1}\n")),
              StartsWith("test.yaml: key 'agents.explicit[0].waypoints': a patrol leg passes through a static obstacle near"));
  EXPECT_EQ(error_of(yaml_of("static_obstacles:\n  random:\n    - {shape: box, count: 500, size_min: [1, 1, 1], "
                             "size_max: [1, 1, 1], min_gap_m: 0.5}\n")),
            "test.yaml: key 'static_obstacles.random[0]': placed only 26 of 500 obstacles in 250000 attempts (seed 1): "
            "lower the count or density, min_gap_m or keep_clear_m");
  EXPECT_EQ(error_of(yaml_of("static_obstacles:\n  random:\n    - {shape: cylinder, count: 3, density_per_m2: 0.1, "
                             "radius_m: [0.2, 0.3], height_m: [1, 2]}\n")),
            "test.yaml: key 'static_obstacles.random[0].count': give exactly one of count and density_per_m2");
}

TEST(Scenarios, EveryShippedScenarioLoadsForManySeeds) {
  const auto names = list_scenarios(kestrel::scenario_dir());
  for (const char* required : {"paper_table1", "paper_table2_n20_v1", "paper_table2_n20_v2", "paper_table2_n50_v1",
                               "corridor_person", "crossing", "dense_env1", "dense_corridor", "accelerating"}) {
    EXPECT_NE(std::find(names.begin(), names.end(), required), names.end()) << required;
  }
  for (const auto& name : names) {
    const ScenarioSpec spec = load_scenario(kestrel::scenario_path(name));
    EXPECT_EQ(spec.name, name);
    for (uint32_t seed = 1; seed <= 8; ++seed) EXPECT_NO_THROW(World(spec, seed)) << name << " seed " << seed;
  }
}

TEST(Scenarios, PaperWorldsHaveThePaperSizes) {
  const World t1 = load_world("paper_table1");
  EXPECT_EQ(t1.bounds().max - t1.bounds().min, Eigen::Vector3d(40, 10, 3));
  EXPECT_GT(t1.static_obstacles().size(), 0u);
  EXPECT_GT(t1.agent_count(), 0u);
  for (const char* name : {"paper_table2_n20_v1", "paper_table2_n20_v2", "paper_table2_n50_v1"}) {
    const World w = load_world(name);
    EXPECT_EQ(w.bounds().max - w.bounds().min, Eigen::Vector3d(20, 20, 3)) << name;
    EXPECT_EQ(w.static_obstacles().size(), 0u);
    EXPECT_DOUBLE_EQ(w.vehicle().v_max_mps, 2.5);
  }
  EXPECT_EQ(load_world("paper_table2_n50_v1").agent_count(), 50u);
  EXPECT_NEAR(load_world("paper_table2_n20_v2").agent(3).state(1.0).velocity.norm(), 2.0, 1e-12);
  const World dense = load_world("dense_env1");
  EXPECT_EQ(dense.static_obstacles().size(), 200u);
  EXPECT_EQ(dense.agent_count(), 100u);
  const World corridor = load_world("corridor_person");
  EXPECT_NEAR(corridor.agent(0).state(0.0).velocity.x(), -1.6, 1e-12);
}
