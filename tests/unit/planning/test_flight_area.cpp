// The flight area (kestrel-planner --flight-area): a scenario file sets the planner's map bounds
// and can only lower its speed and acceleration limits; a bad file names the key.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "kestrel/common/paths.hpp"
#include "kestrel/planning/flight_area.hpp"
#include "kestrel/planning/planner_parameters.hpp"

namespace kestrel::planning {
namespace {

const std::string kConfigDir = std::string(KESTREL_SOURCE_DIR) + "/config";

Config shipped_planner_config() {
  std::ifstream in(kConfigDir + "/planner.yaml");
  std::stringstream s;
  s << in.rdbuf();
  return Config::from_string(s.str(), "config/planner.yaml");
}

std::string write_temp(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + name;
  std::ofstream(path) << text;
  return path;
}

TEST(FlightArea, CorridorPersonGivesItsCorridorAndItsSlowerSpeed) {
  const FlightArea a = load_flight_area(scenario_path("corridor_person", std::string(kConfigDir) + "/scenarios"));
  EXPECT_EQ(a.bounds_min_m, Eigen::Vector3d(0.0, -1.5, 0.0));  // the scenario file's bounds
  EXPECT_EQ(a.bounds_max_m, Eigen::Vector3d(20.0, 1.5, 3.0));
  EXPECT_EQ(a.max_velocity_mps, 1.5);
  EXPECT_EQ(a.max_acceleration_mps2, 3.0);

  Config c = shipped_planner_config();
  apply_flight_area(a, &c);
  const PlannerParameters p = load_planner_parameters(c);
  EXPECT_NO_THROW(c.finish());
  EXPECT_EQ(p.replan.bounds_min_m, a.bounds_min_m);
  EXPECT_EQ(p.replan.bounds_max_m, a.bounds_max_m);
  EXPECT_EQ(p.planner.search.max_velocity_mps, 1.5);   // lowered from the shipped 2.5
  EXPECT_EQ(p.planner.search.max_acceleration_mps2, 3.0);
  // The search box keeps bounds_margin_m (0.3 m in the shipped file) inside the walls.
  EXPECT_NEAR(p.planner.search.box_min_xy.y(), -1.2, 1e-12);
  EXPECT_NEAR(p.planner.search.box_max_xy.x(), 19.7, 1e-12);
}

TEST(FlightArea, AFasterVehicleDoesNotRaiseThePlannersLimits) {
  const std::string path = write_temp("fast_site.yaml",
                                      "bounds: {min: [-5, -5, 0], max: [5, 5, 4]}\n"
                                      "vehicle: {v_max_mps: 8.0, a_max_mps2: 9.0}\n"
                                      "other_reader: {anything: 1}\n");
  Config c = shipped_planner_config();
  apply_flight_area(load_flight_area(path), &c);
  const PlannerParameters p = load_planner_parameters(c);
  EXPECT_EQ(p.planner.search.max_velocity_mps, 2.5);  // the shipped values stand
  EXPECT_EQ(p.planner.search.max_acceleration_mps2, 3.0);
  EXPECT_EQ(p.replan.bounds_max_m, Eigen::Vector3d(5.0, 5.0, 4.0));
}

void expect_config_error(const std::string& text, const std::string& key) {
  const std::string path = write_temp("bad_site.yaml", text);
  try {
    load_flight_area(path);
    ADD_FAILURE() << "no error for: " << text;
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
  }
}

TEST(FlightArea, ABadFileNamesTheKey) {
  expect_config_error("bounds: {min: [0, 0, 0], max: [1, 1, 1]}\n", "vehicle");
  expect_config_error("bounds: {min: [0, 0], max: [1, 1, 1]}\nvehicle: {v_max_mps: 1, a_max_mps2: 1}\n",
                      "bounds.min");
  expect_config_error("bounds: {min: [0, 2, 0], max: [1, 1, 1]}\nvehicle: {v_max_mps: 1, a_max_mps2: 1}\n",
                      "bounds.min");
  expect_config_error("bounds: {min: [0, 0, 0], max: [1, 1, .nan]}\nvehicle: {v_max_mps: 1, a_max_mps2: 1}\n",
                      "bounds.max");
  expect_config_error("bounds: {min: [0, 0, 0], max: [1, 1, 1]}\nvehicle: {v_max_mps: -1, a_max_mps2: 1}\n",
                      "vehicle.v_max_mps");
  EXPECT_THROW(load_flight_area(::testing::TempDir() + "no_such_site.yaml"), ConfigError);
}

}  // namespace
}  // namespace kestrel::planning
