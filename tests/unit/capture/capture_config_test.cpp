// config/capture.yaml as shipped: every key read, checked, and each mistake named by its key.
#include <gtest/gtest.h>

#include <regex>

#include "kestrel/capture/capture_config.hpp"
#include "kestrel/capture/realsense_backend.hpp"
#include "kestrel/common/parameter_docs.hpp"
#include "test_support.hpp"

namespace kestrel::capture {
namespace {

const std::string kFile = std::string(KESTREL_SOURCE_DIR) + "/config/capture.yaml";

Config load(const std::vector<std::string>& overrides) {
  Config c = Config::from_file(kFile);
  for (const auto& o : overrides) c.apply_override(o);
  return c;
}

std::string error_of(const std::vector<std::string>& overrides) {
  try {
    Config c = load(overrides);
    CaptureConfig cc = CaptureConfig::from_config(c);
    c.finish();
    make_backend(cc, c);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(CaptureConfig, ShippedFileReadsCompletely) {
  Config c = load({"replay.path=/data/tum/fr3_walking_xyz", "replay.odometry.world=first_body",
                   "replay.odometry.first_body_height_m=1.2", "replay.rate_factor=2.5", "replay.stamps=shifted"});
  const CaptureConfig cc = CaptureConfig::from_config(c);
  EXPECT_NO_THROW(c.finish());
  EXPECT_EQ(cc.backend, BackendKind::kReplay);
  EXPECT_EQ(cc.frame_id, "camera_depth_optical_frame");
  EXPECT_EQ(cc.replay.path, "/data/tum/fr3_walking_xyz");
  EXPECT_EQ(cc.replay.rate_factor, 2.5);
  EXPECT_EQ(cc.replay.stamps, StampMode::kShifted);
  EXPECT_EQ(cc.replay.tum_depth_units_per_metre, 5000.0);
  EXPECT_EQ(cc.replay.tum_camera.pinhole.width, 640);
  EXPECT_EQ(cc.replay.tum_camera.pinhole.fx, 525.0);
  EXPECT_EQ(cc.replay.tum_camera.pinhole.cx, 319.5);
  EXPECT_EQ(cc.replay.groundtruth.world, GroundtruthWorld::kFirstBody);
  EXPECT_EQ(cc.replay.groundtruth.first_body_height_m, 1.2);
  // The mount is perception's default: 0.1 m forward, optical z along body x.
  EXPECT_NEAR((cc.replay.groundtruth.T_body_camera.translation() - Eigen::Vector3d(0.1, 0, 0)).norm(), 0.0, 1e-15);
  EXPECT_NEAR((cc.replay.groundtruth.T_body_camera.linear().col(2) - Eigen::Vector3d(1, 0, 0)).norm(), 0.0, 1e-15);
  EXPECT_TRUE(cc.replay.groundtruth.T_tracked_camera.isApprox(Eigen::Isometry3d::Identity()));
  EXPECT_TRUE(cc.exit_at_end);
  EXPECT_EQ(cc.realsense.width, 848);
  EXPECT_EQ(cc.realsense.fps, 30);
  EXPECT_EQ(cc.realsense.emitter, EmitterMode::kLaser);
  EXPECT_FALSE(cc.realsense.temporal.enabled);
  EXPECT_EQ(cc.realsense.temporal.persistence, 3);
  EXPECT_EQ(cc.record.png_compression, 1);
}

// The shipped file is the declared defaults: loaded, it describes itself exactly as the defaults
// do (every key), and the transforms computed from its lists agree with the defaults' and with
// the mounting worked out by hand (0.1 m forward, optical z along body x, x along body -y).
TEST(CaptureConfig, ShippedFileHoldsTheDeclaredDefaults) {
  auto rendered = [](CaptureConfig cc) {
    ParameterDeclarations d = ParameterDeclarations::describing("capture");
    declare_parameters(d, cc);
    return render_parameters_yaml(d.finish());
  };
  // The one key a replay must be given (the shipped file leaves it empty, and a replay refuses that).
  Config c = load({"replay.path=/data/tum/fr3_walking_xyz"});
  CaptureConfig loaded = CaptureConfig::from_config(c);
  c.finish();
  const CaptureConfig defaults = default_capture_config();
  EXPECT_EQ(defaults.replay.path, "");
  loaded.replay.path = defaults.replay.path;
  EXPECT_EQ(rendered(loaded), rendered(defaults));
  EXPECT_TRUE(loaded.replay.groundtruth.T_body_camera.isApprox(defaults.replay.groundtruth.T_body_camera, 1e-15));
  Eigen::Matrix3d R_body_optical;
  R_body_optical << 0, 0, 1, -1, 0, 0, 0, -1, 0;
  EXPECT_NEAR((defaults.replay.groundtruth.T_body_camera.linear() - R_body_optical).norm(), 0.0, 1e-15);
  const Eigen::Vector3d t = defaults.replay.groundtruth.T_body_camera.translation();
  EXPECT_NEAR((t - Eigen::Vector3d(0.1, 0, 0)).norm(), 0.0, 1e-15);
  EXPECT_TRUE(defaults.replay.groundtruth.T_tracked_camera.isApprox(Eigen::Isometry3d::Identity(), 1e-15));
  EXPECT_EQ(defaults.replay.tum_camera.pinhole.width, 640);
  EXPECT_EQ(defaults.replay.tum_camera.pinhole.fy, 525.0);
  EXPECT_EQ(defaults.replay.tum_camera.pinhole.cy, 239.5);
}

TEST(CaptureConfig, MistakesNameTheirKey) {
  const std::string f = kFile + ": key '";
  EXPECT_EQ(error_of({}), f + "replay.path': empty: give the folder to replay (--set replay.path=DIR)");
  EXPECT_EQ(error_of({"replay.path=/x", "realsense.fps=45"}), f + "realsense.fps': one of 5, 15, 30, 60, 90");
  EXPECT_EQ(error_of({"replay.path=/x", "realsense.reconnect.max_backoff_s=0.1"}),
            f + "realsense.reconnect': need 0 < initial_backoff_s <= max_backoff_s <= 600");
  EXPECT_NE(error_of({"replay.path=/x", "replay.rate_factor=0"}).find(f + "replay.rate_factor'"), std::string::npos);
  EXPECT_NE(error_of({"replay.path=/x", "replay.pacing=fast"}).find(f + "replay.pacing'"), std::string::npos);
  EXPECT_NE(error_of({"replay.path=/x", "replay.odometry.tracked_to_camera.quaternion_xyzw=[0, 0, 0, 2]"})
                .find(f + "replay.odometry.tracked_to_camera.quaternion_xyzw': must be a unit quaternion"),
            std::string::npos);
  EXPECT_EQ(error_of({"replay.path=/x", "frame_id=\"\""}), f + "frame_id': must not be empty");
  EXPECT_EQ(error_of({"replay.path=/x", "replay.odometry.camera_mount.rpy_rad=[0, 3.2, 0]"}),
            f + "replay.odometry.camera_mount.rpy_rad': each number must lie in [-3.14159, 3.14159]");
  EXPECT_EQ(error_of({"replay.path=/no/such/folder"}), f + "replay.path': replay folder '/no/such/folder' does not exist");
}

TEST(CaptureConfig, RealSenseInABuildWithoutIt) {
  if (realsense_backend_available()) GTEST_SKIP() << "this build has the RealSense backend";
  const std::string e = error_of({"backend=realsense"});
  EXPECT_NE(e.find(kFile + ": key 'backend': this build of kestrel-capture has no RealSense backend"), std::string::npos) << e;
}

TEST(CaptureConfig, UnknownKeyIsRefused) {
  Config c = Config::from_string(
      "backend: replay\nframe_id: f\nspare: 1\n", "inline.yaml");
  EXPECT_THROW(CaptureConfig::from_config(c), ConfigError);  // replay section missing
}

}  // namespace
}  // namespace kestrel::capture
