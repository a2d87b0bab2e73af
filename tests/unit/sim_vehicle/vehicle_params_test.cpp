// load_vehicle_params: the sample YAML (the template for the simulator's config) gives exactly
// the built-in defaults, and every kind of mistake is one ConfigError naming file and key.
#include "kestrel/sim/vehicle_params.hpp"

#include <fstream>
#include <sstream>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace kestrel::sim {
namespace {

using ::testing::HasSubstr;

// Its vehicle: section.
const std::string kSample = std::string(KESTREL_SOURCE_DIR) + "/config/sim.yaml";

std::string read_sample() {
  std::ifstream in(kSample);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// The sample with one line's value replaced (the line starting with `key:` after indentation).
std::string with(const std::string& key, const std::string& value) {
  std::string yaml = read_sample();
  const std::size_t at = yaml.find(" " + key + ":");
  if (at == std::string::npos) throw std::runtime_error("no key " + key);
  const std::size_t value_at = at + key.size() + 2;
  const std::size_t end = yaml.find_first_of("#\n", value_at);
  return yaml.substr(0, value_at) + " " + value + " " + yaml.substr(end);
}

std::string load_error(const std::string& yaml) {
  try {
    const Config c = Config::from_string(yaml, "sim.yaml");
    load_vehicle_params(c.child("vehicle"));
    c.child("vehicle").finish();
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(VehicleParams, SampleFileEqualsTheDefaults) {
  const Config c = Config::from_file(kSample);
  const VehicleParams p = load_vehicle_params(c.child("vehicle"));
  EXPECT_NO_THROW(c.child("vehicle").finish());  // every key of the section read
  const VehicleParams d;
  EXPECT_EQ(p.quadrotor.mass_kg, d.quadrotor.mass_kg);
  EXPECT_EQ(p.quadrotor.thrust_to_weight, d.quadrotor.thrust_to_weight);
  EXPECT_EQ(p.quadrotor.thrust_time_constant_s, d.quadrotor.thrust_time_constant_s);
  EXPECT_EQ(p.quadrotor.attitude_time_constant_s, d.quadrotor.attitude_time_constant_s);
  EXPECT_EQ(p.quadrotor.yaw_time_constant_s, d.quadrotor.yaw_time_constant_s);
  EXPECT_EQ(p.quadrotor.max_yaw_rate_dps, d.quadrotor.max_yaw_rate_dps);
  EXPECT_EQ(p.quadrotor.drag_linear_n_per_mps, d.quadrotor.drag_linear_n_per_mps);
  EXPECT_EQ(p.quadrotor.drag_quadratic_n_per_mps2, d.quadrotor.drag_quadratic_n_per_mps2);
  EXPECT_EQ(p.controller.position_p_xy, d.controller.position_p_xy);
  EXPECT_EQ(p.controller.position_p_z, d.controller.position_p_z);
  EXPECT_EQ(p.controller.velocity_p_xy, d.controller.velocity_p_xy);
  EXPECT_EQ(p.controller.velocity_i_xy, d.controller.velocity_i_xy);
  EXPECT_EQ(p.controller.velocity_d_xy, d.controller.velocity_d_xy);
  EXPECT_EQ(p.controller.velocity_p_z, d.controller.velocity_p_z);
  EXPECT_EQ(p.controller.velocity_i_z, d.controller.velocity_i_z);
  EXPECT_EQ(p.controller.velocity_d_z, d.controller.velocity_d_z);
  EXPECT_EQ(p.controller.max_speed_xy_mps, d.controller.max_speed_xy_mps);
  EXPECT_EQ(p.controller.max_speed_up_mps, d.controller.max_speed_up_mps);
  EXPECT_EQ(p.controller.max_speed_down_mps, d.controller.max_speed_down_mps);
  EXPECT_EQ(p.controller.max_accel_xy_mps2, d.controller.max_accel_xy_mps2);
  EXPECT_EQ(p.controller.max_accel_up_mps2, d.controller.max_accel_up_mps2);
  EXPECT_EQ(p.controller.max_accel_down_mps2, d.controller.max_accel_down_mps2);
  EXPECT_EQ(p.controller.max_tilt_rad, d.controller.max_tilt_rad);  // 40°, the same conversion both ways
  EXPECT_EQ(p.controller.thrust_min, d.controller.thrust_min);
  EXPECT_EQ(p.controller.thrust_max, d.controller.thrust_max);
  EXPECT_EQ(p.controller.thrust_xy_margin, d.controller.thrust_xy_margin);
  EXPECT_NEAR(p.controller.hover_thrust, 1.0 / 2.2, 1e-15);
  EXPECT_EQ(p.autopilot.takeoff_altitude_m, d.autopilot.takeoff_altitude_m);
  EXPECT_EQ(p.autopilot.takeoff_min_altitude_m, d.autopilot.takeoff_min_altitude_m);
  EXPECT_EQ(p.autopilot.takeoff_speed_mps, d.autopilot.takeoff_speed_mps);
  EXPECT_EQ(p.autopilot.takeoff_acceptance_m, d.autopilot.takeoff_acceptance_m);
  EXPECT_EQ(p.autopilot.land_speed_mps, d.autopilot.land_speed_mps);
  EXPECT_EQ(p.autopilot.land_detect_time_s, d.autopilot.land_detect_time_s);
  EXPECT_EQ(p.autopilot.disarm_after_land_s, d.autopilot.disarm_after_land_s);
  EXPECT_EQ(p.autopilot.disarm_preflight_s, d.autopilot.disarm_preflight_s);
  EXPECT_EQ(p.autopilot.offboard_loss_timeout_s, d.autopilot.offboard_loss_timeout_s);
  EXPECT_EQ(p.autopilot.offboard_min_setpoints, d.autopilot.offboard_min_setpoints);
  EXPECT_EQ(p.battery.cells, d.battery.cells);
  EXPECT_EQ(p.battery.capacity_mah, d.battery.capacity_mah);
  EXPECT_EQ(p.battery.cell_full_v, d.battery.cell_full_v);
  EXPECT_EQ(p.battery.cell_empty_v, d.battery.cell_empty_v);
  EXPECT_EQ(p.battery.internal_resistance_ohm, d.battery.internal_resistance_ohm);
  EXPECT_EQ(p.battery.hover_current_a, d.battery.hover_current_a);
  EXPECT_EQ(p.battery.idle_current_a, d.battery.idle_current_a);
  EXPECT_EQ(p.battery.initial_remaining, d.battery.initial_remaining);
  EXPECT_EQ(p.battery.low_remaining, d.battery.low_remaining);
  EXPECT_EQ(p.battery.critical_remaining, d.battery.critical_remaining);
  EXPECT_EQ(p.endpoint.system_id, d.endpoint.system_id);
  EXPECT_EQ(p.endpoint.component_id, d.endpoint.component_id);
  EXPECT_EQ(p.endpoint.state_rate_hz, d.endpoint.state_rate_hz);
  EXPECT_EQ(p.endpoint.heartbeat_rate_hz, d.endpoint.heartbeat_rate_hz);
  EXPECT_EQ(p.endpoint.sys_status_rate_hz, d.endpoint.sys_status_rate_hz);
  EXPECT_EQ(p.endpoint.extended_sys_state_rate_hz, d.endpoint.extended_sys_state_rate_hz);
  EXPECT_EQ(p.endpoint.local_origin_at_spawn, d.endpoint.local_origin_at_spawn);
  EXPECT_EQ(p.endpoint.home_altitude_amsl_m, d.endpoint.home_altitude_amsl_m);
  EXPECT_NO_THROW(d.validate());
}

TEST(VehicleParams, ValuesAreRead) {
  const Config c = Config::from_string(with("mass_kg", "0.9"), "sim.yaml");
  EXPECT_EQ(load_vehicle_params(c.child("vehicle")).quadrotor.mass_kg, 0.9);
  const Config t = Config::from_string(with("max_tilt_deg", "30"), "sim.yaml");
  EXPECT_NEAR(load_vehicle_params(t.child("vehicle")).controller.max_tilt_rad, 30.0 * 3.14159265358979323846 / 180.0,
              1e-15);
}

TEST(VehicleParams, OutOfRangeNamesFileKeyAndRange) {
  EXPECT_THAT(load_error(with("thrust_to_weight", "0.8")),
              HasSubstr("sim.yaml: key 'vehicle.quadrotor.thrust_to_weight'"));
  EXPECT_THAT(load_error(with("max_tilt_deg", "85")), HasSubstr("'vehicle.controller.max_tilt_deg'"));
  EXPECT_THAT(load_error(with("offboard_min_setpoints", "0")), HasSubstr("'vehicle.autopilot.offboard_min_setpoints'"));
  EXPECT_THAT(load_error(with("state_rate_hz", "1000")), HasSubstr("'vehicle.mavlink.state_rate_hz'"));
  EXPECT_THAT(load_error(with("cells", "2.5")), HasSubstr("'vehicle.battery.cells'"));
}

TEST(VehicleParams, CrossFieldChecksNameTheSection) {
  // thrust_min 0.5 is above the hover thrust 1 / 2.2 = 0.4545.
  const std::string e = load_error(with("thrust_min", "0.5"));
  EXPECT_THAT(e, HasSubstr("sim.yaml: key 'vehicle.controller'"));
  EXPECT_THAT(e, HasSubstr("hover_thrust"));
  EXPECT_THAT(load_error(with("cell_empty_v", "4.2")), HasSubstr("'vehicle.battery'"));
  EXPECT_THAT(load_error(with("takeoff_min_altitude_m", "3.0")), HasSubstr("'vehicle.autopilot'"));
}

TEST(VehicleParams, MissingIllTypedAndUnknownKeys) {
  std::string yaml = read_sample();
  const std::size_t at = yaml.find("    land_speed_mps");
  const std::string missing = yaml.substr(0, at) + yaml.substr(yaml.find('\n', at) + 1);
  EXPECT_THAT(load_error(missing), HasSubstr("missing key 'vehicle.autopilot.land_speed_mps'"));
  EXPECT_THAT(load_error(with("local_origin_at_spawn", "maybe")), HasSubstr("'vehicle.mavlink.local_origin_at_spawn'"));
  const std::string unknown = read_sample() + "    max_speed_mps: 3.0\n";  // appended under mavlink:
  EXPECT_THAT(load_error(unknown), HasSubstr("unknown key 'vehicle.mavlink.max_speed_mps'"));
}

TEST(VehicleParams, ValidateCatchesAHoverThrustThatDisagreesWithTheAirframe) {
  VehicleParams p;
  p.quadrotor.thrust_to_weight = 3.0;  // hover 0.333, but the controller still assumes 0.4545
  EXPECT_THROW(p.validate(), std::invalid_argument);
  p.controller.hover_thrust = p.quadrotor.hover_thrust();
  EXPECT_NO_THROW(p.validate());
}

}  // namespace
}  // namespace kestrel::sim
