// The simulated Intel RealSense D455 depth stream (paper §V: the depth sensor of the real
// flights): what the camera sees of a World at time t from its optical-frame pose, as 16-bit
// millimetre depth, row-major, 0 = invalid, like the real camera's 16UC1 image.
//
// Model. Pixel (column i, row j) looks along the ray through (u, v) = (i, j) (pixel centres at
// integer coordinates, as OpenCV, ROS and librealsense use them), direction ((u-cx)/fx,
// (v-cy)/fy, 1) in the optical frame; its depth is the optical z of the nearest surface (floor,
// static obstacle or agent), not the ray length. Stereo noise: z + N(0, sigma(z)) with
// sigma(z) = z^2 * subpixel_disparity_px / (fx * baseline_m) (0.08 px, 0.095 m by default),
// then a pixel is invalid (0) if the noisy depth is outside [min_range_m, max_range_m] or it
// drops out (probability dropout_rate); the rest round to whole millimetres. Noise is a pure
// function of (noise seed, t, pixel): the same call gives the same image. Not modelled: the
// left-edge occlusion band, speckle, blur, rolling shutter, multi-path.
//
// Speed: static obstacles are culled through the world's BVH against the view frustum (cut
// at max range), agents by their bounding boxes; each survivor is projected to a pixel
// rectangle and drawn front to back into a depth buffer with kernels prepared for the pose
// (one division per pixel for a box). The result equals the brute force over all primitives
// bit for bit, and per-pixel World::raycast to rounding (~1e-15 relative).
//
// Thread safety: render() is const and may run concurrently on distinct DepthFrames. The World
// must outlive the camera.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "kestrel/common/camera.hpp"
#include "kestrel/common/config.hpp"
#include "kestrel/common/parameters.hpp"
#include "kestrel/sim/world.hpp"

namespace kestrel::sim {

// The defaults (here and in DepthCameraConfig) are what config/sim.yaml ships; its `camera`
// section is declared once, with units, ranges and meanings, in DepthCameraConfig::declare.
struct StereoNoise {
  bool enabled = true;
  double subpixel_disparity_px = 0.08;
  double baseline_m = 0.095;
  double dropout_rate = 0.01;  // probability that an in-range pixel reads 0
  uint64_t seed = 1;

  double sigma_m(double depth_m, double fx_px) const {
    return depth_m * depth_m * subpixel_disparity_px / (fx_px * baseline_m);
  }
};

struct DepthCameraConfig {
  PinholeCamera intrinsics = PinholeCamera::d455_848x480();
  double min_range_m = 0.4;
  double max_range_m = 6.0;
  double rate_hz = 30.0;  // for the process that drives the camera; render() ignores it
  StereoNoise noise;
  // The mounting on the body (FLU) as the file writes it: the optical centre, m, and the roll,
  // pitch and yaw of the camera's forward axis from the body's, rad (degrees in the file).
  std::vector<double> extrinsic_translation_m = {0.1, 0.0, 0.0};
  double extrinsic_roll_rad = 0.0;
  double extrinsic_pitch_rad = 0.0;
  double extrinsic_yaw_rad = 0.0;
  // Body FLU <- camera optical frame: computed from the four above (here and when loading); a
  // caller that knows the mounting as a transform may set it directly.
  Eigen::Isometry3d T_body_camera =
      mounting(extrinsic_translation_m, extrinsic_roll_rad, extrinsic_pitch_rad, extrinsic_yaw_rad);

  static Eigen::Isometry3d mounting(const std::vector<double>& translation_m, double roll_rad, double pitch_rad,
                                    double yaw_rad);
  // Every key of the `camera` section, bound to the fields of k (parameters.hpp); `at` is the
  // section's key ("camera" in the whole file, "" when reading a Config view of the section).
  static void declare(ParameterDeclarations& d, DepthCameraConfig& k, const std::string& at);
  // Reads and checks the keys of the `camera` section of config/sim.yaml from c, a view of that
  // section; the caller calls finish(). Throws ConfigError naming the key.
  static DepthCameraConfig from_config(const Config& c);
  // The `camera` section of a kestrel-sim parameter file (config/sim.yaml), checked strictly.
  static DepthCameraConfig load(const std::string& path);
  // Throws std::invalid_argument naming the first bad field.
  void validate() const;
};

enum class RenderMethod {
  kRasterize,   // BVH frustum culling + per-primitive pixel rectangles (the fast path)
  kRayCast,     // World::raycast per pixel (BVH traversal per ray)
  kBruteForce,  // every primitive for every pixel, the same kernels: the reference
};

struct DepthFrame {
  int width = 0, height = 0;
  std::vector<uint16_t> depth_mm;   // row-major; 0 = invalid
  std::vector<float> true_depth_m;  // noise-free optical z, +inf = no surface within range (if asked)
  int static_candidates = 0;        // static obstacles that survived culling (rasterize)
  int agent_candidates = 0;
  std::vector<double> scratch;      // the depth buffer, kept so repeated renders do not allocate
};

class DepthCamera {
 public:
  DepthCamera(const World& world, DepthCameraConfig config);
  const DepthCameraConfig& config() const { return config_; }

  // The view from T_world_camera (optical frame) at time t, into *frame (buffers reused). The
  // agents stand where they are at agents_t when given (the process holds them until the stack
  // flies), else at t; the noise is always keyed on t, so it changes every frame.
  void render(const Eigen::Isometry3d& T_world_camera, double t, DepthFrame* frame, bool keep_true_depth = false,
              RenderMethod method = RenderMethod::kRasterize, std::optional<double> agents_t = std::nullopt) const;
  // The same from the vehicle's pose and the configured extrinsic.
  void render_from_body(const Eigen::Isometry3d& T_world_body, double t, DepthFrame* frame,
                        bool keep_true_depth = false, std::optional<double> agents_t = std::nullopt) const;
  std::vector<uint16_t> render(const Eigen::Isometry3d& T_world_camera, double t) const;

  // Depths beyond this are reported as no surface (+inf) and never return: max range plus five
  // noise sigmas there, so noise cannot bring in anything farther.
  double cutoff_m() const { return cutoff_m_; }

 private:
  void render_true(const Eigen::Isometry3d& T_world_camera, double t, RenderMethod method, DepthFrame* frame) const;
  const World* world_;
  DepthCameraConfig config_;
  double cutoff_m_;
};

}  // namespace kestrel::sim
