// config/fc_bridge.yaml loads into the library's structs; bad values stop with one line naming
// the file and the key.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "kestrel/common/parameter_docs.hpp"
#include "kestrel/fc/parameters.hpp"

namespace kestrel::fc {
namespace {

std::string shipped_yaml() {
  std::ifstream f(std::string(KESTREL_SOURCE_DIR) + "/config/fc_bridge.yaml");
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

FcBridgeParameters load_with(const std::vector<std::string>& overrides) {
  Config c = Config::from_string(shipped_yaml(), "fc_bridge.yaml");
  for (const auto& o : overrides) c.apply_override(o);
  FcBridgeParameters p = load_parameters(c);
  c.finish();
  return p;
}

std::string error_of(const std::vector<std::string>& overrides) {
  try {
    load_with(overrides);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(Parameters, ShippedFileLoadsCompletely) {
  const FcBridgeParameters p = load_with({});
  EXPECT_EQ(p.bridge.fc.autopilot, Autopilot::Px4);
  EXPECT_EQ(p.link.kind, LinkKind::Udp);
  EXPECT_EQ(p.link.udp.bind_port, 14540);
  ASSERT_TRUE(p.link.udp.remote);
  EXPECT_EQ(p.link.udp.remote->port, 14580);
  EXPECT_EQ(p.bridge.component_id, 191);
  EXPECT_DOUBLE_EQ(p.loop.rate_hz, 50.0);
  EXPECT_EQ(p.bridge.byte_time_s, 0.0);
  EXPECT_NEAR(p.bridge.setpoints.yaw.max_rate_radps, 60.0 * M_PI / 180.0, 1e-12);
  EXPECT_TRUE(p.bridge.geofence.enabled);
  EXPECT_EQ(p.bridge.ground_link.action, GroundLinkAction::Hold);
}

// The shipped file is the declared defaults: loaded, it describes itself exactly as the defaults
// do (every key), and the values computed from several keys agree.
TEST(Parameters, ShippedFileHoldsTheDeclaredDefaults) {
  auto rendered = [](FcBridgeParameters p) {
    ParameterDeclarations d = ParameterDeclarations::describing("fc_bridge");
    declare_parameters(d, p);
    return render_parameters_yaml(d.finish());
  };
  const FcBridgeParameters loaded = load_with({});
  const FcBridgeParameters defaults = default_parameters();
  EXPECT_EQ(rendered(loaded), rendered(defaults));
  ASSERT_TRUE(defaults.link.udp.remote);
  EXPECT_EQ(defaults.link.udp.remote->host, "127.0.0.1");
  EXPECT_EQ(defaults.link.udp.remote->port, 14580);
  EXPECT_EQ(loaded.link.udp.remote->host, defaults.link.udp.remote->host);
  EXPECT_EQ(defaults.bridge.byte_time_s, 0.0);
  EXPECT_EQ(loaded.bridge.setpoints.yaw.max_rate_radps, defaults.bridge.setpoints.yaw.max_rate_radps);
  EXPECT_NEAR(defaults.bridge.setpoints.yaw.max_rate_radps, 60.0 * M_PI / 180.0, 1e-12);
  EXPECT_TRUE(defaults.bridge.geofence.enabled);
  EXPECT_EQ(defaults.bridge.geofence.min_m, Eigen::Vector3d(-50.0, -50.0, -1.0));
  EXPECT_EQ(defaults.bridge.geofence.max_m, Eigen::Vector3d(50.0, 50.0, 10.0));
  EXPECT_EQ(loaded.bridge.geofence.max_m, defaults.bridge.geofence.max_m);
}

TEST(Parameters, SerialArduPilot) {
  const FcBridgeParameters p =
      load_with({"autopilot=ardupilot", "link.type=serial", "link.serial.device=/dev/ttyUSB0", "link.serial.baud=57600",
                 "failsafe.ground_link.action=land", "yaw.mode=fixed", "yaw.fixed_yaw_deg=90"});
  EXPECT_EQ(p.bridge.fc.autopilot, Autopilot::ArduPilot);
  EXPECT_EQ(p.link.kind, LinkKind::Serial);
  EXPECT_EQ(p.link.serial.baud, 57600);
  EXPECT_NEAR(p.bridge.byte_time_s, 10.0 / 57600.0, 1e-15);
  EXPECT_EQ(p.bridge.ground_link.action, GroundLinkAction::Land);
  EXPECT_EQ(p.bridge.setpoints.yaw.mode, YawMode::Fixed);
  EXPECT_NEAR(p.bridge.setpoints.yaw.fixed_yaw_rad, M_PI_2, 1e-12);
}

TEST(Parameters, ReplyToLastSender) {
  const FcBridgeParameters p = load_with({"link.udp.remote_host=\"\""});
  EXPECT_FALSE(p.link.udp.remote);
}

TEST(Parameters, BadValuesNameTheKey) {
  EXPECT_NE(error_of({"autopilot=betaflight"}).find("autopilot"), std::string::npos);
  EXPECT_NE(error_of({"setpoints.rate_hz=1000"}).find("setpoints.rate_hz"), std::string::npos);
  EXPECT_NE(error_of({"link.serial.baud=12345", "link.type=serial"}).find("link.serial"), std::string::npos);
  EXPECT_NE(error_of({"failsafe.ground_link.action=panic"}).find("failsafe.ground_link.action"), std::string::npos);
  EXPECT_NE(error_of({"geofence.max_m=[1, 1, -5]"}).find("geofence.max_m"), std::string::npos);
  EXPECT_NE(error_of({"mavlink.heartbeat_timeout_s=0.1"}).find("mavlink.heartbeat_timeout_s"), std::string::npos);
  EXPECT_NE(error_of({"link.udp.remote_port=0"})
                .find("key 'link.udp.remote_port': must be 1..65535 when remote_host is set"),
            std::string::npos);
  EXPECT_NE(error_of({"failsafe.ground_link.instance=\"\""})
                .find("key 'failsafe.ground_link.instance': must not be empty when source is health"),
            std::string::npos);
  EXPECT_NE(error_of({"mavlink.component_id=1"}).find("must differ"), std::string::npos);
  EXPECT_NE(error_of({"setpoints.realtime_priority=120"}).find("realtime_priority"), std::string::npos);
}

TEST(Parameters, UnknownKeyIsRefused) {
  Config c = Config::from_string(shipped_yaml() + "\nsurprise: 1\n", "fc_bridge.yaml");
  load_parameters(c);
  EXPECT_THROW(c.finish(), ConfigError);
}

}  // namespace
}  // namespace kestrel::fc
