// The depth camera's parameters (the `camera` section of config/sim.yaml): declared once, loaded
// and checked through the declarations, and validated when a camera is built from a struct.
#include <cmath>
#include <stdexcept>

#include "kestrel/sim/depth_camera.hpp"

namespace kestrel::sim {

namespace {
constexpr double kDeg = M_PI / 180.0;
}  // namespace

Eigen::Isometry3d DepthCameraConfig::mounting(const std::vector<double>& t, double roll_rad, double pitch_rad,
                                              double yaw_rad) {
  return camera_extrinsic(Eigen::Vector3d(t[0], t[1], t[2]), roll_rad, pitch_rad, yaw_rad);
}

// One entry per key, in the file's order: a table, so it stays one function.
void DepthCameraConfig::declare(ParameterDeclarations& d, DepthCameraConfig& k, const std::string& at) {
  const auto key = [&at](const char* name) { return at.empty() ? std::string(name) : at + "." + name; };
  PinholeCamera& in = k.intrinsics;
  if (!at.empty()) d.section(at, "the simulated D455 depth stream (kestrel::sim::DepthCamera)");
  d.integer(key("width"), &in.width, {1, 10000}, "px", "image width");
  d.integer(key("height"), &in.height, {1, 10000}, "px", "image height");
  d.number(key("fx_px"), &in.fx, {1e-3}, "px", "focal length along u");
  d.number(key("fy_px"), &in.fy, {1e-3}, "px", "focal length along v");
  d.number(key("cx_px"), &in.cx, {}, "px", "principal point (pixel centres at integer coordinates), u");
  d.number(key("cy_px"), &in.cy, {}, "px", "principal point, v");
  d.number(key("min_range_m"), &k.min_range_m, {0.0, 65.0}, "m", "nearer returns read 0 (invalid)");
  d.number(key("max_range_m"), &k.max_range_m, {0.0, 65.0}, "m", "farther returns read 0 (invalid)");
  d.rule(key("max_range_m"), [&k] { return k.max_range_m > k.min_range_m; }, "must be greater than min_range_m");
  d.number(key("rate_hz"), &k.rate_hz, {1e-3, 1000.0}, "Hz", "frames per second (the sim process's timer)");

  StereoNoise& n = k.noise;
  d.section(key("noise"), "stereo depth noise and dropouts (the D455's)");
  d.flag(key("noise.enabled"), &n.enabled, "false: exact depths, no dropouts");
  d.number(key("noise.subpixel_disparity_px"), &n.subpixel_disparity_px, {0.0, 10.0}, "px",
           "stereo matching error; sigma(z) = z^2 * this / (fx * baseline)");
  d.number(key("noise.baseline_m"), &n.baseline_m, {1e-3, 10.0}, "m", "D455 stereo baseline");
  d.number(key("noise.dropout_rate"), &n.dropout_rate, {0.0, 0.999}, "",
           "probability that an in-range pixel reads 0 (holes)");
  d.integer_as(key("noise.seed"), &n.seed, {0, 4294967295.0}, "", "noise is a function of (seed, stamp, pixel)");

  d.section(key("extrinsic"), "camera on the body (FLU): forward-looking, 10 cm ahead of the centre");
  d.numbers(key("extrinsic.translation_m"), &k.extrinsic_translation_m, 3, {}, "m", "optical centre in the body frame");
  d.scaled_number(key("extrinsic.roll_deg"), &k.extrinsic_roll_rad, kDeg, {}, "deg",
                  "roll of the camera's forward axis from the body's (about body x)");
  d.scaled_number(key("extrinsic.pitch_deg"), &k.extrinsic_pitch_rad, kDeg, {}, "deg",
                  "pitch (about body y); +pitch looks down");
  d.scaled_number(key("extrinsic.yaw_deg"), &k.extrinsic_yaw_rad, kDeg, {}, "deg", "yaw (about body z)");
  d.derive([&k] {
    k.T_body_camera =
        mounting(k.extrinsic_translation_m, k.extrinsic_roll_rad, k.extrinsic_pitch_rad, k.extrinsic_yaw_rad);
  });
}

DepthCameraConfig DepthCameraConfig::from_config(const Config& c) {
  return load_declared<DepthCameraConfig>(c, [](ParameterDeclarations& d, DepthCameraConfig& k) { declare(d, k, ""); });
}

DepthCameraConfig DepthCameraConfig::load(const std::string& path) {
  const Config c = Config::from_file(path);
  DepthCameraConfig k = from_config(c.child("camera"));
  // The rest of the file is kestrel-sim's, read by the process; here only the camera matters,
  // but a misspelt camera key must still stop us.
  c.child("camera").finish();
  return k;
}

void DepthCameraConfig::validate() const {
  auto bad = [](const std::string& what) { throw std::invalid_argument("DepthCameraConfig: " + what); };
  if (intrinsics.width <= 0 || intrinsics.height <= 0) bad("intrinsics width and height must be > 0");
  if (!(intrinsics.fx > 0.0) || !(intrinsics.fy > 0.0)) bad("intrinsics fx and fy must be > 0");
  if (!(min_range_m >= 0.0) || !(max_range_m > min_range_m)) bad("need 0 <= min_range_m < max_range_m");
  if (max_range_m > 65.0) bad("max_range_m must fit 16-bit millimetres (<= 65 m)");
  if (!(noise.subpixel_disparity_px >= 0.0) || !(noise.baseline_m > 0.0)) bad("noise needs disparity >= 0, baseline > 0");
  if (!(noise.dropout_rate >= 0.0 && noise.dropout_rate < 1.0)) bad("noise.dropout_rate must be in [0, 1)");
}

}  // namespace kestrel::sim
