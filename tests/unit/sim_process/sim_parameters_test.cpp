// config/sim.yaml loads back to the structs' initializers (the declared defaults), every key of
// it is read, the command line's --scenario and --seed win over it, and bad values name the key.
#include "sim_parameters.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "kestrel/common/parameter_docs.hpp"
#include "kestrel/sim/depth_camera.hpp"
#include "kestrel/sim/vehicle_params.hpp"

namespace kestrel::sim {
namespace {

using ::testing::HasSubstr;

const std::string kFile = std::string(KESTREL_SOURCE_DIR) + "/config/sim.yaml";

TEST(SimParameters, ShippedFileLoadsBackToTheDeclaredDefaults) {
  const Config c = Config::from_file(kFile);
  const SimProcessParams p = SimProcessParams::from_config(c, "", "");
  const DepthCameraConfig k = DepthCameraConfig::from_config(c.child("camera"));
  load_vehicle_params(c.child("vehicle"));  // field by field in vehicle_params_test
  EXPECT_NO_THROW(c.finish());             // every key of the file read, none unknown

  const SimProcessParams dp;
  EXPECT_EQ(p.scenario, dp.scenario);
  EXPECT_EQ(p.scenario, "crossing");
  EXPECT_EQ(p.seed, dp.seed);
  EXPECT_EQ(p.seed, 0u);
  EXPECT_EQ(p.physics_rate_hz, dp.physics_rate_hz);
  EXPECT_EQ(p.physics_rate_hz, 500.0);
  EXPECT_EQ(p.truth_rate_hz, dp.truth_rate_hz);
  EXPECT_EQ(p.vehicle_radius_m, dp.vehicle_radius_m);
  EXPECT_EQ(p.goal_tolerance_m, dp.goal_tolerance_m);
  EXPECT_EQ(p.agents_start, SimProcessParams::AgentsStart::kOffboard);
  EXPECT_EQ(p.link.bind_address, "0.0.0.0");
  EXPECT_EQ(p.link.bind_port, 14580);
  ASSERT_TRUE(p.link.remote.has_value());
  EXPECT_EQ(p.link.remote->host, "127.0.0.1");
  EXPECT_EQ(p.link.remote->port, 14540);

  const DepthCameraConfig dk;
  EXPECT_EQ(k.intrinsics.width, dk.intrinsics.width);
  EXPECT_EQ(k.intrinsics.height, dk.intrinsics.height);
  EXPECT_EQ(k.intrinsics.fx, dk.intrinsics.fx);
  EXPECT_EQ(k.intrinsics.fy, dk.intrinsics.fy);
  EXPECT_EQ(k.intrinsics.cx, dk.intrinsics.cx);
  EXPECT_EQ(k.intrinsics.cy, dk.intrinsics.cy);
  EXPECT_EQ(k.min_range_m, dk.min_range_m);
  EXPECT_EQ(k.max_range_m, dk.max_range_m);
  EXPECT_EQ(k.rate_hz, dk.rate_hz);
  EXPECT_EQ(k.noise.enabled, dk.noise.enabled);
  EXPECT_EQ(k.noise.subpixel_disparity_px, dk.noise.subpixel_disparity_px);
  EXPECT_EQ(k.noise.baseline_m, dk.noise.baseline_m);
  EXPECT_EQ(k.noise.dropout_rate, dk.noise.dropout_rate);
  EXPECT_EQ(k.noise.dropout_rate, 0.01);  // what the file ships, and so the struct's default
  EXPECT_EQ(k.noise.seed, dk.noise.seed);
  EXPECT_EQ(k.extrinsic_translation_m, dk.extrinsic_translation_m);
  EXPECT_EQ(k.extrinsic_roll_rad, dk.extrinsic_roll_rad);
  EXPECT_EQ(k.extrinsic_pitch_rad, dk.extrinsic_pitch_rad);
  EXPECT_EQ(k.extrinsic_yaw_rad, dk.extrinsic_yaw_rad);
  EXPECT_TRUE(k.T_body_camera.isApprox(dk.T_body_camera, 1e-15));
  // Forward-looking, 10 cm ahead: the optical z axis is the body's x.
  EXPECT_NEAR((k.T_body_camera.translation() - Eigen::Vector3d(0.1, 0.0, 0.0)).norm(), 0.0, 1e-15);
  EXPECT_NEAR((k.T_body_camera.linear().col(2) - Eigen::Vector3d::UnitX()).norm(), 0.0, 1e-15);
}

TEST(SimParameters, TheMountingIsReadInDegrees) {
  Config c = Config::from_file(kFile);
  c.apply_override("camera.extrinsic.pitch_deg=30");
  const DepthCameraConfig k = DepthCameraConfig::from_config(c.child("camera"));
  EXPECT_NEAR(k.extrinsic_pitch_rad, M_PI / 6, 1e-15);
  // +pitch looks down: the optical axis is the body's x turned 30° towards -z.
  EXPECT_NEAR((k.T_body_camera.linear().col(2) - Eigen::Vector3d(std::cos(M_PI / 6), 0.0, -0.5)).norm(), 0.0, 1e-12);
}

TEST(SimParameters, TheCommandLineWinsOverTheFile) {
  const Config c = Config::from_file(kFile);
  const SimProcessParams p = SimProcessParams::from_config(c, "corridor_person", "7");
  EXPECT_EQ(p.scenario, "corridor_person");
  EXPECT_EQ(p.seed, 7u);
  EXPECT_EQ(SimProcessParams::from_config(c, "", "4294967295").seed, 4294967295u);
  const auto error = [&c](const std::string& seed_flag) {
    try {
      SimProcessParams::from_config(c, "", seed_flag);
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(error("seven"), "--seed seven: expected a non-negative integer");
  EXPECT_EQ(error("7x"), "--seed 7x: expected a non-negative integer");
  EXPECT_EQ(error("-1"), "--seed -1: expected an integer in [0, 4294967295]");
  EXPECT_EQ(error("4294967296"), "--seed 4294967296: expected an integer in [0, 4294967295]");
}

TEST(SimParameters, BadValuesNameFileAndKey) {
  const auto error = [](const std::string& override_kv) {
    try {
      Config c = Config::from_file(kFile);
      c.apply_override(override_kv);
      SimProcessParams::from_config(c, "", "");
      DepthCameraConfig::from_config(c.child("camera"));
      load_vehicle_params(c.child("vehicle"));
      c.finish();
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_THAT(error("seed=4294967296"), HasSubstr("sim.yaml: key 'seed': expected an integer in [0, 4294967295]"));
  EXPECT_THAT(error("physics_rate_hz=100"), HasSubstr("key 'physics_rate_hz'"));
  EXPECT_THAT(error("agents_start=later"), HasSubstr("key 'agents_start': expected one of at_start, offboard"));
  EXPECT_THAT(error("link.bind_port=0"), HasSubstr("key 'link.bind_port'"));
  EXPECT_THAT(error("link.remote_port=65536"), HasSubstr("key 'link.remote_port'"));
  EXPECT_THAT(error("camera.width=0"), HasSubstr("key 'camera.width'"));
  EXPECT_THAT(error("camera.max_range_m=0.3"), HasSubstr("key 'camera.max_range_m': must be greater than min_range_m"));
  EXPECT_THAT(error("camera.noise.dropout_rate=1"), HasSubstr("key 'camera.noise.dropout_rate'"));
  EXPECT_THAT(error("camera.noise.seed=-1"), HasSubstr("key 'camera.noise.seed'"));
  EXPECT_THAT(error("camera.extrinsic.translation_m=[0.1, 0]"), HasSubstr("key 'camera.extrinsic.translation_m'"));
  EXPECT_THAT(error("vehicle.battery.critical_remaining=0.2"),
              HasSubstr("key 'vehicle.battery': critical_remaining must be below low_remaining"));
}

// Every key of the file is declared once, in one of the three declarations, and the rendered
// file is a file the three loaders read completely.
TEST(SimParameters, TheRenderedFileIsWhatTheLoadersRead) {
  const std::string yaml = render_parameters_yaml(sim_parameter_docs());
  const Config c = Config::from_string(yaml, "rendered.yaml");
  SimProcessParams::from_config(c, "", "");
  DepthCameraConfig::from_config(c.child("camera"));
  load_vehicle_params(c.child("vehicle"));
  EXPECT_NO_THROW(c.finish());
}

}  // namespace
}  // namespace kestrel::sim
