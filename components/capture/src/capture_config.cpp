#include "kestrel/capture/capture_config.hpp"

#include <cmath>

#include "kestrel/capture/realsense_backend.hpp"

namespace kestrel::capture {
namespace {

constexpr double kPi = 3.14159265358979323846;

CameraModel read_camera(const Config& c) {
  CameraModel m;
  m.pinhole.width = c.get_int("width", 1, 10000);
  m.pinhole.height = c.get_int("height", 1, 10000);
  m.pinhole.fx = c.get_double("fx", 1e-3, 1e6);
  m.pinhole.fy = c.get_double("fy", 1e-3, 1e6);
  m.pinhole.cx = c.get_double("cx", -1e5, 1e5);
  m.pinhole.cy = c.get_double("cy", -1e5, 1e5);
  const std::vector<double> d = c.get_doubles("distortion", 5);
  for (int i = 0; i < 5; ++i) m.distortion[i] = d[i];
  m.distortion_model = "plumb_bob";
  return m;
}

Eigen::Isometry3d read_mount(const Config& c) {
  const std::vector<double> t = c.get_doubles("translation_m", 3);
  const std::vector<double> rpy = c.get_doubles("rpy_rad", 3);
  for (int i = 0; i < 3; ++i) {
    if (!std::isfinite(t[i]) || std::abs(t[i]) > 10.0) c.fail("translation_m", "each in [-10, 10] m");
    if (!(std::abs(rpy[i]) <= kPi)) c.fail("rpy_rad", "each in [-pi, pi]");
  }
  return camera_extrinsic(Eigen::Vector3d(t[0], t[1], t[2]), rpy[0], rpy[1], rpy[2]);
}

Eigen::Isometry3d read_rigid(const Config& c) {
  const std::vector<double> t = c.get_doubles("translation_m", 3);
  const std::vector<double> q = c.get_doubles("quaternion_xyzw", 4);
  const Eigen::Quaterniond quat(q[3], q[0], q[1], q[2]);
  if (!(std::abs(quat.norm() - 1.0) < 1e-3)) c.fail("quaternion_xyzw", "must be a unit quaternion (x, y, z, w)");
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = quat.normalized().toRotationMatrix();
  T.translation() = Eigen::Vector3d(t[0], t[1], t[2]);
  return T;
}

template <class F>
void checked(const Config& c, const std::string& key_prefix, F&& validate) {
  try {
    validate();
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    const auto colon = what.find(':');
    const std::string field = colon == std::string::npos ? "" : what.substr(0, colon);
    c.fail(key_prefix + (field.empty() ? "" : "." + field), colon == std::string::npos ? what : what.substr(colon + 2));
  }
}

}  // namespace

CaptureConfig CaptureConfig::from_config(const Config& c) {
  CaptureConfig out;
  out.backend = c.get_choice("backend", {"replay", "realsense"}) == "realsense" ? BackendKind::kRealSense
                                                                                : BackendKind::kReplay;
  out.frame_id = c.get<std::string>("frame_id");
  if (out.frame_id.empty()) c.fail("frame_id", "must not be empty");

  const Config r = c.child("replay");
  ReplayConfig& rp = out.replay;
  rp.path = r.get<std::string>("path");
  const std::string format = r.get_choice("format", {"auto", "tum", "kestrel"});
  rp.format = format == "tum" ? ReplayFormat::kTum : format == "kestrel" ? ReplayFormat::kKestrel : ReplayFormat::kAuto;
  rp.pacing = r.get_choice("pacing", {"recorded", "stepped"}) == "stepped" ? ReplayPacing::kStepped
                                                                          : ReplayPacing::kRecorded;
  rp.rate_factor = r.get_double("rate_factor", 0.01, 100.0);
  rp.loop = r.get<bool>("loop");
  rp.stamps = r.get_choice("stamps", {"recorded", "shifted"}) == "shifted" ? StampMode::kShifted : StampMode::kRecorded;
  out.exit_at_end = r.get_choice("at_end", {"exit", "idle"}) == "exit";
  out.wait_for_subscriber_s = r.get_double("wait_for_subscriber_s", 0.0, 600.0);
  const Config tum = r.child("tum");
  rp.tum_depth_units_per_metre = tum.get_double("depth_units_per_metre", 1.0, 1e6);
  rp.tum_camera = read_camera(tum.child("camera"));
  const Config odom = r.child("odometry");
  rp.publish_odometry = odom.get<bool>("publish");
  rp.odometry_lead_s = odom.get_double("lead_s", 0.0, 1.0);
  rp.groundtruth.world = odom.get_choice("world", {"dataset", "first_body"}) == "first_body"
                             ? GroundtruthWorld::kFirstBody
                             : GroundtruthWorld::kDataset;
  rp.groundtruth.first_body_height_m = odom.get_double("first_body_height_m", -100.0, 100.0);
  rp.groundtruth.T_body_camera = read_mount(odom.child("camera_mount"));
  rp.groundtruth.T_tracked_camera = read_rigid(odom.child("tracked_to_camera"));
  if (out.backend == BackendKind::kReplay && rp.path.empty()) {
    r.fail("path", "empty: give the folder to replay (--set replay.path=DIR)");
  }
  if (out.backend == BackendKind::kReplay) checked(c, "replay", [&] { rp.validate(); });

  const Config s = c.child("realsense");
  RealSenseConfig& rs = out.realsense;
  rs.serial = s.get<std::string>("serial");
  rs.width = s.get_int("width", 1, 4096);
  rs.height = s.get_int("height", 1, 4096);
  rs.fps = s.get_int("fps", 1, 300);
  rs.frame_timeout_s = s.get_double("frame_timeout_s", 0.05, 60.0);
  rs.reconnect_initial_s = s.get_double("reconnect.initial_backoff_s", 0.01, 600.0);
  rs.reconnect_max_s = s.get_double("reconnect.max_backoff_s", 0.01, 600.0);
  rs.global_time = s.get<bool>("global_time");
  const std::string emitter = s.get_choice("emitter.mode", {"off", "laser", "laser_auto"});
  rs.emitter = emitter == "off" ? EmitterMode::kOff : emitter == "laser" ? EmitterMode::kLaser : EmitterMode::kLaserAuto;
  rs.laser_power_mw = s.get_double("emitter.laser_power_mw", 0.0, 360.0);
  rs.auto_exposure = s.get<bool>("exposure.auto");
  rs.exposure_us = s.get_double("exposure.exposure_us", 1.0, 200000.0);
  rs.gain = s.get_double("exposure.gain", 16.0, 248.0);
  const Config f = s.child("filters");
  rs.decimation.enabled = f.get<bool>("decimation.enabled");
  rs.decimation.magnitude = f.get_int("decimation.magnitude", 2, 8);
  rs.disparity.enabled = f.get<bool>("disparity_transform.enabled");
  rs.spatial.enabled = f.get<bool>("spatial.enabled");
  rs.spatial.magnitude = f.get_int("spatial.magnitude", 1, 5);
  rs.spatial.smooth_alpha = f.get_double("spatial.smooth_alpha", 0.25, 1.0);
  rs.spatial.smooth_delta = f.get_double("spatial.smooth_delta", 1.0, 50.0);
  rs.spatial.hole_fill = f.get_int("spatial.hole_fill", 0, 5);
  rs.temporal.enabled = f.get<bool>("temporal.enabled");
  rs.temporal.smooth_alpha = f.get_double("temporal.smooth_alpha", 0.0, 1.0);
  rs.temporal.smooth_delta = f.get_double("temporal.smooth_delta", 1.0, 100.0);
  rs.temporal.persistence = f.get_int("temporal.persistence", 0, 8);
  rs.hole_filling.enabled = f.get<bool>("hole_filling.enabled");
  rs.hole_filling.mode = f.get_int("hole_filling.mode", 0, 2);
  checked(c, "realsense", [&] { rs.validate(); });

  const Config rec = c.child("record");
  out.record.png_compression = rec.get_int("png_compression", 0, 9);
  out.record.queue_frames = rec.get_int("queue_frames", 1, 1000);
  return out;
}

std::unique_ptr<DepthBackend> make_backend(const CaptureConfig& config, const Config& source) {
  if (config.backend == BackendKind::kRealSense) {
    try {
      return make_realsense_backend(config.realsense);
    } catch (const std::runtime_error& e) {
      source.fail("backend", e.what());
    }
  }
  try {
    return std::make_unique<ReplayBackend>(config.replay);
  } catch (const ReplayError& e) {
    source.fail("replay.path", e.what());
  }
}

}  // namespace kestrel::capture
