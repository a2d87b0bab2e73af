#include "kestrel/capture/capture_config.hpp"

#include <cmath>

#include "kestrel/capture/realsense_backend.hpp"

namespace kestrel::capture {
namespace {

constexpr double kPi = 3.14159265358979323846;

// The declarations are tables, one entry per key in the file's order, split by the file's maps.

void declare_replay(ParameterDeclarations& d, CaptureConfig& c) {
  ReplayConfig& r = c.replay;
  d.section("replay", "");
  d.text("replay.path", &r.path,
         "what to play: an MCAP recording (kestrel record, a flight's flight.mcap), a TUM RGB-D / Bonn folder, or a "
         "folder written by --record-dir");
  d.rule("replay.path", [&c] { return c.backend != BackendKind::kReplay || !c.replay.path.empty(); },
         "empty: give the folder to replay (--set replay.path=DIR)");
  d.choice("replay.format", &r.format,
           {{"auto", ReplayFormat::kAuto},
            {"tum", ReplayFormat::kTum},
            {"kestrel", ReplayFormat::kKestrel},
            {"mcap", ReplayFormat::kMcap}},
           "the layout; auto: an MCAP file -> mcap, depth.txt -> tum, kestrel_depth.yaml -> kestrel");
  d.choice("replay.pacing", &r.pacing, {{"recorded", ReplayPacing::kRecorded}, {"stepped", ReplayPacing::kStepped}},
           "recorded: at the recorded pace times rate_factor; stepped: one frame per line on stdin");
  d.number("replay.rate_factor", &r.rate_factor, {0.01, 100.0}, "", "2 plays twice as fast");
  d.flag("replay.loop", &r.loop, "start again after the last frame");
  d.choice("replay.stamps", &r.stamps, {{"recorded", StampMode::kRecorded}, {"shifted", StampMode::kShifted}},
           "recorded: the file's stamps, exactly (a loop repeats them); shifted: now + recorded offset / rate_factor");
  d.choice("replay.at_end", &c.exit_at_end, {{"exit", true}, {"idle", false}},
           "exit (0.5 s after the last frame, exit 0) or idle (keeps running, publishing nothing)");
  d.number("replay.wait_for_subscriber_s", &c.wait_for_subscriber_s, {0.0, 600.0}, "s",
           "hold playback until every published topic (image, camera_info, odometry) has a subscriber (then 0.5 s "
           "for them to match back), at most this long; 0: start at once");

  PinholeCamera& cam = r.tum_camera.pinhole;
  d.section("replay.tum", "");
  d.number("replay.tum.depth_units_per_metre", &r.tum_depth_units_per_metre, {1.0, 1e6}, "",
           "TUM RGB-D and Bonn store 5000 per metre; converted to mm");
  d.section("replay.tum.camera",
            "TUM folders carry no intrinsics. Defaults: TUM's \"ROS default\" set for its pre-registered depth "
            "(fx = fy = 525, cx = 319.5, cy = 239.5). Another dataset: its own numbers");
  d.integer("replay.tum.camera.width", &cam.width, {1, 10000}, "px", "image width; must match the PNGs");
  d.integer("replay.tum.camera.height", &cam.height, {1, 10000}, "px", "image height; must match the PNGs");
  d.number("replay.tum.camera.fx", &cam.fx, {1e-3, 1e6}, "px", "focal length along x");
  d.number("replay.tum.camera.fy", &cam.fy, {1e-3, 1e6}, "px", "focal length along y");
  d.number("replay.tum.camera.cx", &cam.cx, {-1e5, 1e5}, "px", "principal point, x");
  d.number("replay.tum.camera.cy", &cam.cy, {-1e5, 1e5}, "px", "principal point, y");
  d.numbers_as("replay.tum.camera.distortion", &r.tum_camera.distortion, {}, "",
               "plumb_bob k1 k2 t1 t2 k3, carried into camera_info");

  GroundtruthConfig& g = r.groundtruth;
  d.section("replay.odometry", "");
  d.flag("replay.odometry.publish", &r.publish_odometry,
         "publish the trajectory (tum: groundtruth.txt, kestrel: odometry.csv, mcap: vehicle/odometry) as "
         "vehicle/odometry");
  d.number("replay.odometry.lead_s", &r.odometry_lead_s, {0.0, 1.0}, "s",
           "each pose goes out this long before its due time, so a frame's pose bracket is there when it arrives");
  d.choice("replay.odometry.world", &g.world,
           {{"dataset", GroundtruthWorld::kDataset}, {"first_body", GroundtruthWorld::kFirstBody}},
           "tum: dataset (world = the motion-capture frame) or first_body (world = body frame of the first pose, "
           "lifted by first_body_height_m)");
  d.number("replay.odometry.first_body_height_m", &g.first_body_height_m, {-100.0, 100.0}, "m",
           "height of the first pose above the world origin (first_body only)");
  d.section("replay.odometry.camera_mount",
            "tum: T_body_camera, the SAME numbers as config/perception.yaml camera: (body FLU -> camera optical)");
  d.numbers("replay.odometry.camera_mount.translation_m", &g.camera_mount_translation_m, 3, {-10.0, 10.0}, "m",
            "optical centre in the body frame");
  d.numbers("replay.odometry.camera_mount.rpy_rad", &g.camera_mount_rpy_rad, 3, {-kPi, kPi}, "rad",
            "roll, pitch, yaw of the camera's forward axis from the body's");
  d.section("replay.odometry.tracked_to_camera",
            "tum: the depth camera's optical frame in the tracked frame; TUM tracks the camera itself: identity. A "
            "dataset that tracks a marker body gives the marker -> camera transform here");
  d.numbers("replay.odometry.tracked_to_camera.translation_m", &g.tracked_to_camera_translation_m, 3, {}, "m",
            "the camera's position in the tracked frame");
  d.numbers("replay.odometry.tracked_to_camera.quaternion_xyzw", &g.tracked_to_camera_quaternion_xyzw, 4, {}, "",
            "the camera's orientation in the tracked frame, x, y, z, w");
  d.rule("replay.odometry.tracked_to_camera.quaternion_xyzw",
         [&g] {
           const std::vector<double>& q = g.tracked_to_camera_quaternion_xyzw;
           return std::abs(std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]) - 1.0) < 1e-3;
         },
         "must be a unit quaternion (x, y, z, w)");
  d.derive([&g] {
    g.T_body_camera = camera_mount_transform(g.camera_mount_translation_m, g.camera_mount_rpy_rad);
    g.T_tracked_camera = rigid_transform(g.tracked_to_camera_translation_m, g.tracked_to_camera_quaternion_xyzw);
  });
}

void declare_filters(ParameterDeclarations& d, RealSenseConfig& rs) {
  d.section("realsense.filters",
            "Intel's order: decimation -> depth-to-disparity -> spatial -> temporal -> disparity-to-depth -> hole "
            "filling");
  d.section("realsense.filters.decimation", "");
  d.flag("realsense.filters.decimation.enabled", &rs.decimation.enabled, "shrink the image (below)");
  d.integer("realsense.filters.decimation.magnitude", &rs.decimation.magnitude, {2, 8}, "",
            "the image shrinks by this factor per axis (median of each block); intrinsics follow");
  d.section("realsense.filters.disparity_transform", "");
  d.flag("realsense.filters.disparity_transform.enabled", &rs.disparity.enabled,
         "run spatial/temporal in disparity (only when one of them is on)");
  d.section("realsense.filters.spatial", "");
  d.flag("realsense.filters.spatial.enabled", &rs.spatial.enabled, "Intel's edge-preserving spatial smoothing");
  d.integer("realsense.filters.spatial.magnitude", &rs.spatial.magnitude, {1, 5}, "", "iterations");
  d.number("realsense.filters.spatial.smooth_alpha", &rs.spatial.smooth_alpha, {0.25, 1.0}, "",
           "alpha of the smoothing (1: none)");
  d.number("realsense.filters.spatial.smooth_delta", &rs.spatial.smooth_delta, {1.0, 50.0}, "",
           "disparity steps: an edge above this is kept");
  d.integer("realsense.filters.spatial.hole_fill", &rs.spatial.hole_fill, {0, 5}, "",
            "0 none, 1 2 px, 2 4 px, 3 8 px, 4 16 px, 5 unlimited");
  d.section("realsense.filters.temporal", "");
  d.flag("realsense.filters.temporal.enabled", &rs.temporal.enabled,
         "smooths over frames: it also smears moving people (README, \"Recommended settings\")");
  d.number("realsense.filters.temporal.smooth_alpha", &rs.temporal.smooth_alpha, {0.0, 1.0}, "",
           "alpha of the average over frames (1: none)");
  d.number("realsense.filters.temporal.smooth_delta", &rs.temporal.smooth_delta, {1.0, 100.0}, "",
           "disparity steps: a change above this is an edge, not smoothed");
  d.integer("realsense.filters.temporal.persistence", &rs.temporal.persistence, {0, 8}, "",
            "which missing pixels keep their last value: 3 = valid in 2 of the last 4 frames");
  d.section("realsense.filters.hole_filling", "");
  d.flag("realsense.filters.hole_filling.enabled", &rs.hole_filling.enabled, "fill the holes left");
  d.integer("realsense.filters.hole_filling.mode", &rs.hole_filling.mode, {0, 2}, "",
            "0 fill from left, 1 farthest from around, 2 nearest from around");
}

void declare_realsense(ParameterDeclarations& d, RealSenseConfig& rs) {
  d.section("realsense", "");
  d.text("realsense.serial", &rs.serial,
         "the camera's serial number (rs-enumerate-devices); empty: the first D400 found");
  d.integer("realsense.width", &rs.width, {1, 4096}, "px", "Z16 stream; 848x480 is the D455's best depth resolution");
  d.integer("realsense.height", &rs.height, {1, 4096}, "px", "Z16 stream");
  d.integer("realsense.fps", &rs.fps, {1, 300}, "", "frames per second: 5, 15, 30, 60 or 90");
  d.rule("realsense.fps", [&rs] { return is_depth_stream_fps(rs.fps); }, "one of 5, 15, 30, 60, 90");
  d.number("realsense.frame_timeout_s", &rs.frame_timeout_s, {0.05, 60.0}, "s",
           "without a frame this long the stream has stalled -> reconnect");
  d.section("realsense.reconnect", "");
  d.number("realsense.reconnect.initial_backoff_s", &rs.reconnect_initial_s, {0.01, 600.0}, "s",
           "first wait before reconnecting; doubles per failed attempt");
  d.number("realsense.reconnect.max_backoff_s", &rs.reconnect_max_s, {0.01, 600.0}, "s",
           "longest wait, >= initial_backoff_s");
  d.rule("realsense.reconnect", [&rs] { return rs.reconnect_max_s >= rs.reconnect_initial_s; },
         "need 0 < initial_backoff_s <= max_backoff_s <= 600");
  d.flag("realsense.global_time", &rs.global_time,
         "librealsense maps the device clock onto the system clock (RS2_OPTION_GLOBAL_TIME_ENABLED)");
  d.section("realsense.emitter", "");
  d.choice("realsense.emitter.mode", &rs.emitter,
           {{"off", EmitterMode::kOff}, {"laser", EmitterMode::kLaser}, {"laser_auto", EmitterMode::kLaserAuto}},
           "the IR projector (texture for stereo on plain walls)");
  d.number("realsense.emitter.laser_power_mw", &rs.laser_power_mw, {0.0, 360.0}, "mW", "laser power");
  d.section("realsense.exposure", "");
  d.flag("realsense.exposure.auto", &rs.auto_exposure, "auto exposure; false uses exposure_us and gain");
  d.number("realsense.exposure.exposure_us", &rs.exposure_us, {1.0, 200000.0}, "µs",
           "manual exposure: short exposures blur less at speed");
  d.number("realsense.exposure.gain", &rs.gain, {16.0, 248.0}, "", "manual gain");
  declare_filters(d, rs);
}

}  // namespace

void declare_parameters(ParameterDeclarations& d, CaptureConfig& c) {
  d.title("kestrel-capture: depth for the stack, from a RealSense D455 or from a recorded folder.",
          {"Units: metres, seconds, millimetres for depth, pixels for intrinsics.",
           "components/capture/README.md explains each part; --record-dir DIR (a flag, not a key) records."});
  d.choice("backend", &c.backend, {{"replay", BackendKind::kReplay}, {"realsense", BackendKind::kRealSense}},
           "where depth comes from (realsense needs a build with librealsense2)");
  d.text("frame_id", &c.frame_id, "header.frame_id of the image and camera_info (the optical frame)");
  d.rule("frame_id", [&c] { return !c.frame_id.empty(); }, "must not be empty");
  declare_replay(d, c);
  declare_realsense(d, c.realsense);
  d.section("record", "how --record-dir DIR records");
  d.integer("record.png_compression", &c.record.png_compression, {0, 9}, "",
            "0 fastest/largest, 9 smallest/slowest (lossless either way)");
  d.integer("record.queue_frames", &c.record.queue_frames, {1, 1000}, "",
            "frames waiting for the writer; a full queue drops (counted) instead of delaying the stream");
}

CaptureConfig CaptureConfig::from_config(const Config& config) {
  return load_declared<CaptureConfig>(config, declare_parameters);
}

CaptureConfig default_capture_config() { return declared_defaults<CaptureConfig>("capture", declare_parameters); }

ParameterDocs capture_parameter_docs() { return declared_docs<CaptureConfig>("capture", declare_parameters); }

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
