// The launch's rules between the planner and the bridge, on the shipped files (they hold) and on
// overrides that break each rule (the message names both processes' files and keys).
#include "kestrel/cli/launch_checks.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "kestrel/common/config.hpp"

namespace kestrel::cli {
namespace {

using ::testing::HasSubstr;
const std::string kConfig = std::string(KESTREL_SOURCE_DIR) + "/config";

ProcessSpec process(const std::string& name, std::vector<std::string> command) {
  ProcessSpec p;
  p.name = name;
  p.command = std::move(command);
  return p;
}

LaunchFile launch(std::vector<std::string> planner_args, std::vector<std::string> bridge_args = {}) {
  LaunchFile f;
  f.path = "flight.yaml";
  planner_args.insert(planner_args.begin(), "/somewhere/bin/kestrel-planner");
  bridge_args.insert(bridge_args.begin(), "/somewhere/bin/kestrel-fc-bridge");
  f.processes = {process("sim", {"/somewhere/bin/kestrel-sim"}), process("fc_bridge", bridge_args),
                 process("planner", planner_args)};
  return f;
}

std::string error_of(const LaunchFile& f, const std::string& config_dir = kConfig) {
  try {
    check_cross_process_rules(f, config_dir);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(LaunchChecks, TheShippedFilesAgree) {
  EXPECT_EQ(error_of(launch({"--flight-area", "crossing", "--set", "yaw.min_speed_mps=1.2"})), "");
}

TEST(LaunchChecks, ABrakeTheBridgeWouldRefuseStopsTheLaunch) {
  const std::string e = error_of(launch({"--set", "emergency.max_control_acceleration_mps2=6.5"}));
  EXPECT_THAT(e, HasSubstr("flight.yaml: the planner and the flight-controller bridge disagree"));
  EXPECT_THAT(e, HasSubstr("planner emergency.max_control_acceleration_mps2 (" + kConfig + "/planner.yaml) = 6.5 must be "
                           "below fc_bridge trajectory.max_acceleration_mps2 (" + kConfig + "/fc_bridge.yaml) = 6"));
  // The bridge's side counts too, with its own override form.
  EXPECT_THAT(error_of(launch({}, {"--set=trajectory.max_acceleration_mps2=5.0"})),
              HasSubstr("emergency.max_control_acceleration_mps2 (" + kConfig + "/planner.yaml) = 5.5 must be below"));
}

TEST(LaunchChecks, LimitsTimesTheToleranceMustFitTheBridge) {
  // 2.9 x 1.05 = 3.045 > 3.0
  EXPECT_THAT(error_of(launch({"--set", "limits.max_velocity_mps=2.9"})),
              HasSubstr("planner limits.max_velocity_mps (" + kConfig + "/planner.yaml) x optimization.feasibility_tolerance "
                        "= 3.045 must be at most fc_bridge trajectory.max_velocity_mps (" + kConfig + "/fc_bridge.yaml) = 3"));
  // 3 x 1.05 = 3.15 > 3.1
  EXPECT_THAT(error_of(launch({}, {"--set", "trajectory.max_acceleration_mps2=3.1"})),
              HasSubstr("x optimization.feasibility_tolerance = 3.15 must be at most fc_bridge trajectory.max_acceleration_mps2"));
}

TEST(LaunchChecks, ReadsEachProcesssOwnFile) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::path(::testing::TempDir()) / "launch_checks";
  fs::create_directories(dir);
  fs::copy_file(kConfig + "/fc_bridge.yaml", dir / "fc_bridge.yaml", fs::copy_options::overwrite_existing);
  std::ifstream in(kConfig + "/planner.yaml");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto at = text.find("max_velocity_mps: 2.5");
  ASSERT_NE(at, std::string::npos);
  text.replace(at, 21, "max_velocity_mps: 2.95");
  std::ofstream(dir / "planner.yaml") << text;

  // --config FILE
  EXPECT_THAT(error_of(launch({"--config", (dir / "planner.yaml").string()})), HasSubstr("= 3.0975 must be at most"));
  // The process's KESTREL_CONFIG_DIR
  LaunchFile f = launch({});
  f.processes[2].env["KESTREL_CONFIG_DIR"] = dir.string();
  EXPECT_THAT(error_of(f), HasSubstr("(" + (dir / "planner.yaml").string() + ")"));
  // The launcher's config dir
  EXPECT_THAT(error_of(launch({}), dir.string()), HasSubstr("= 3.0975 must be at most"));
}

TEST(LaunchChecks, NothingToCheckWithoutBothProcesses) {
  LaunchFile f = launch({"--set", "emergency.max_control_acceleration_mps2=9"});
  f.processes.erase(f.processes.begin() + 1);  // no bridge
  EXPECT_EQ(error_of(f), "");
}

}  // namespace
}  // namespace kestrel::cli
