// The depth renderer against analytic depths (a wall, the floor, an ellipsoid, a cylinder), and
// its fast path against per-pixel ray casting and brute force, bit for bit.
#include "kestrel/sim/depth_camera.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "test_worlds.hpp"

using namespace kestrel::sim;
using Eigen::Isometry3d;
using Eigen::Vector3d;

namespace {

// The optical frame of a camera at p looking along world +x (level, no roll).
Isometry3d looking_along_x(const Vector3d& p) {
  Isometry3d T = Isometry3d::Identity();
  T.linear() = kestrel::R_body_optical();
  T.translation() = p;
  return T;
}

DepthCameraConfig noiseless() {
  DepthCameraConfig c;
  c.noise.enabled = false;
  return c;
}

tw::Base open_base(bool floor) {
  tw::Base b;
  b.bounds = "{min: [-10, -30, 0], max: [20, 30, 3]}";
  b.start = "[0, 0, 1]";
  b.goal = "[-5, 0, 1]";
  b.floor = floor;
  return b;
}

const char* kWall = "static_obstacles:\n  boxes:\n    - {center: [3.05, 0, 1.5], size: [0.1, 40, 3]}\n";

World one_agent(const std::string& shape, const std::string& size, const std::string& start, const std::string& v) {
  return World(tw::spec_of(tw::yaml_of("agents:\n  explicit:\n    - {shape: " + shape + ", size: " + size +
                                                     ", motion: constant_velocity, start: " + start +
                                                     ", velocity_mps: " + v + "}\n",
                                                 open_base(false))));
}

float at(const DepthFrame& f, int u, int v) { return f.true_depth_m[static_cast<std::size_t>(v) * f.width + u]; }
uint16_t mm_at(const DepthFrame& f, int u, int v) { return f.depth_mm[static_cast<std::size_t>(v) * f.width + u]; }

}  // namespace

TEST(DepthCamera, WallAtKnownDistanceGivesThatDepthInEveryPixelItCovers) {
  const World world(tw::spec_of(tw::yaml_of(kWall, open_base(false))));
  const DepthCamera cam(world, noiseless());
  DepthFrame f;
  cam.render(looking_along_x(Vector3d(0, 0, 1.5)), 0.0, &f, true);
  ASSERT_EQ(f.width, 848);
  ASSERT_EQ(f.height, 480);
  // The wall spans z in [0, 3]; row v sees z = 1.5 - 3 (v - 240) / 426 at x = 3: rows 27..453.
  for (int v = 0; v < 480; ++v)
    for (int u = 0; u < 848; ++u) {
      if (v >= 28 && v <= 452) {
        ASSERT_EQ(at(f, u, v), 3.0f) << u << "," << v;  // depth is optical z, not ray length
        ASSERT_EQ(mm_at(f, u, v), 3000);
      } else if (v < 26 || v > 454) {
        ASSERT_TRUE(std::isinf(at(f, u, v))) << u << "," << v;
        ASSERT_EQ(mm_at(f, u, v), 0);
      }
    }
}

TEST(DepthCamera, FloorDepthIsHeightOverRaySlope) {
  const World world(tw::spec_of(tw::yaml_of("", open_base(true))));
  const DepthCamera cam(world, noiseless());
  DepthFrame f;
  cam.render(looking_along_x(Vector3d(0, 0, 1.0)), 0.0, &f, true);
  for (int v : {260, 312, 400, 479}) {
    const double expected = 1.0 * 426.0 / (v - 240.0);  // z = h fy / (v - cy)
    for (int u : {0, 200, 424, 847}) {
      if (expected > cam.cutoff_m()) {
        EXPECT_TRUE(std::isinf(at(f, u, v)));
      } else {
        EXPECT_NEAR(at(f, u, v), expected, 1e-6) << v;
      }
    }
  }
  EXPECT_TRUE(std::isinf(at(f, 424, 240)));  // the horizon and above: nothing
  EXPECT_EQ(mm_at(f, 100, 380), 3043);         // 426 / 140 = 3.04286 m
}

TEST(DepthCamera, EllipsoidAndCylinderAgentsAtTheirTruePositionAtTimeT) {
  // A person (semi-axes 0.3, 0.3, 0.9) standing at x = 4, seen level from its centre height.
  const World still = one_agent("ellipsoid", "[0.6, 0.6, 1.8]", "[4, 0]", "[0, 0]");
  const DepthCamera cam(still, noiseless());
  DepthFrame f;
  cam.render(looking_along_x(Vector3d(0, 0, 0.9)), 0.0, &f, true);
  EXPECT_NEAR(at(f, 424, 240), 3.7, 1e-6);
  // Off centre, solve ((t - 4) / 0.3)^2 + (a t / 0.3)^2 = 1 for a = (u - cx) / fx ...
  auto off_centre = [](double a, double semi) {
    const double A = 1.0 / 0.09 + a * a / (semi * semi), B = -8.0 / 0.09, C = 16.0 / 0.09 - 1.0;
    return (-B - std::sqrt(B * B - 4 * A * C)) / (2 * A);
  };
  EXPECT_NEAR(at(f, 440, 240), off_centre(16.0 / 426.0, 0.3), 1e-6);
  // ... and vertically, with the 0.9 m semi-axis.
  EXPECT_NEAR(at(f, 424, 300), off_centre(60.0 / 426.0, 0.9), 1e-6);
  // Moving toward the camera at 1 m/s from x = 5: at t = 2 it is at x = 3.
  const World moving = one_agent("ellipsoid", "[0.6, 0.6, 1.8]", "[5, 0]", "[-1, 0]");
  const DepthCamera cam2(moving, noiseless());
  cam2.render(looking_along_x(Vector3d(0, 0, 0.9)), 2.0, &f, true);
  EXPECT_NEAR(at(f, 424, 240), 2.7, 1e-6);
  // A cylinder (radius 0.25) at x = 3: its side at 2.75, flat in height, up to its top at 1.7 m.
  const World post = one_agent("cylinder", "[0.5, 0.5, 1.7]", "[3, 0]", "[0, 0]");
  const DepthCamera cam3(post, noiseless());
  cam3.render(looking_along_x(Vector3d(0, 0, 0.85)), 0.0, &f, true);
  EXPECT_NEAR(at(f, 424, 240), 2.75, 1e-6);
  EXPECT_NEAR(at(f, 424, 300), 2.75, 1e-6);  // z = 0.85 - 2.75 * 60 / 426 = 0.46: still the side
  EXPECT_TRUE(std::isinf(at(f, 424, 100)));  // above its top
}

void expect_same_depth(float ray, float fast, int pose, std::size_t pixel) {
  ASSERT_EQ(std::isinf(ray), std::isinf(fast)) << "pose " << pose << " pixel " << pixel;
  if (std::isfinite(ray)) {  // both are floats of doubles that agree to ~1e-15: one float ulp apart at most
    ASSERT_NEAR(ray, fast, 1e-6 * (1.0 + fast)) << "pose " << pose << " pixel " << pixel;
  }
}

TEST(DepthCamera, RasterizedEqualsBruteForceBitForBitAndRayCastToRounding) {
  // Quarter resolution keeps the brute force (every primitive for every pixel) affordable.
  DepthCameraConfig small;
  small.intrinsics.width = 212;
  small.intrinsics.height = 120;
  small.intrinsics.fx = small.intrinsics.fy = 106.5;
  small.intrinsics.cx = 106.0;
  small.intrinsics.cy = 60.0;
  const World world = load_world("paper_table1");
  const DepthCamera cam(world, small);
  std::mt19937_64 rng(21);
  std::uniform_real_distribution<double> x(0.0, 40.0), y(-5.0, 5.0), z(0.3, 2.8), angle(-M_PI, M_PI), tilt(-0.6, 0.6),
      time(0.0, 30.0);
  int compared = 0, finite = 0;
  for (int k = 0; k < 12; ++k) {
    Isometry3d T_wb = Isometry3d::Identity();
    T_wb.translation() = Vector3d(x(rng), y(rng), z(rng));  // sometimes inside an obstacle
    T_wb.linear() = (Eigen::AngleAxisd(angle(rng), Vector3d::UnitZ()) * Eigen::AngleAxisd(tilt(rng), Vector3d::UnitY()) *
                     Eigen::AngleAxisd(tilt(rng), Vector3d::UnitX()))
                        .toRotationMatrix();
    const Isometry3d T_wc = T_wb * kestrel::camera_extrinsic(Vector3d::Zero(), 0, 0, 0);
    const double t = time(rng);
    DepthFrame fast, ray, brute;
    cam.render(T_wc, t, &fast, true, RenderMethod::kRasterize);
    cam.render(T_wc, t, &ray, true, RenderMethod::kRayCast);
    cam.render(T_wc, t, &brute, true, RenderMethod::kBruteForce);
    for (std::size_t i = 0; i < fast.true_depth_m.size(); ++i) {
      // Culling must not change a single bit: the brute force runs the same kernels everywhere.
      ASSERT_EQ(fast.true_depth_m[i], brute.true_depth_m[i]) << "pose " << k << " pixel " << i;
      // The generic kernels of World::raycast compute the same hits with other rounding.
      expect_same_depth(ray.true_depth_m[i], brute.true_depth_m[i], k, i);
      finite += std::isfinite(brute.true_depth_m[i]);
      ++compared;
    }
    EXPECT_EQ(fast.depth_mm, brute.depth_mm);  // same truth, same noise
  }
  EXPECT_GT(finite, compared / 4);
}

TEST(DepthCamera, FullResolutionRasterizedMatchesRayCastInTheDenseWorld) {
  const World world = load_world("dense_env1");
  const DepthCamera cam(world, DepthCameraConfig{});
  for (const auto& p : {Vector3d(-23, 0, 1.2), Vector3d(0, 0, 1.5), Vector3d(10, -10, 0.5)}) {
    Isometry3d T_wb = Isometry3d::Identity();
    T_wb.translation() = p;
    T_wb.linear() = Eigen::AngleAxisd(0.3, Vector3d::UnitZ()).toRotationMatrix();
    DepthFrame fast, ray;
    cam.render(T_wb * cam.config().T_body_camera, 5.0, &fast, true, RenderMethod::kRasterize);
    cam.render(T_wb * cam.config().T_body_camera, 5.0, &ray, true, RenderMethod::kRayCast);
    for (std::size_t i = 0; i < fast.true_depth_m.size(); ++i) expect_same_depth(ray.true_depth_m[i], fast.true_depth_m[i], 0, i);
    EXPECT_GT(fast.static_candidates, 0);
    EXPECT_LT(fast.static_candidates, 100);  // frustum and range culling leave a fraction of 200
  }
}

TEST(DepthCamera, RenderFromBodyUsesTheExtrinsicAndRepeatsExactly) {
  const World world = load_world("crossing");
  DepthCameraConfig c;
  c.T_body_camera = kestrel::camera_extrinsic(Vector3d(0.12, 0.0, 0.05), 0.0, 0.2, 0.0);
  const DepthCamera cam(world, c);
  Isometry3d T_wb = Isometry3d::Identity();
  T_wb.translation() = Vector3d(1, 0, 1.2);
  DepthFrame a, b;
  cam.render_from_body(T_wb, 1.5, &a);
  cam.render(T_wb * c.T_body_camera, 1.5, &b);
  EXPECT_EQ(a.depth_mm, b.depth_mm);
  cam.render_from_body(T_wb, 1.5, &a);  // the same frame again, buffers reused
  EXPECT_EQ(a.depth_mm, b.depth_mm);
  EXPECT_EQ(cam.render(T_wb * c.T_body_camera, 1.5), b.depth_mm);
  // Looking straight up, nothing is in range.
  Isometry3d up = Isometry3d::Identity();
  up.translation() = Vector3d(1, 0, 1.2);
  up.linear() = Eigen::AngleAxisd(-M_PI / 2, Vector3d::UnitY()).toRotationMatrix();
  cam.render_from_body(up, 0.0, &a);
  EXPECT_EQ(std::count(a.depth_mm.begin(), a.depth_mm.end(), 0), static_cast<long>(a.depth_mm.size()));
}

TEST(DepthCamera, ConfigurationFromTheShippedFile) {
  const auto c = DepthCameraConfig::load(std::string(KESTREL_SOURCE_DIR) + "/config/sim.yaml");
  EXPECT_EQ(c.intrinsics.width, 848);
  EXPECT_EQ(c.intrinsics.height, 480);
  EXPECT_DOUBLE_EQ(c.intrinsics.fx, 426.0);
  EXPECT_DOUBLE_EQ(c.min_range_m, 0.4);
  EXPECT_DOUBLE_EQ(c.max_range_m, 6.0);
  EXPECT_DOUBLE_EQ(c.noise.subpixel_disparity_px, 0.08);
  EXPECT_DOUBLE_EQ(c.noise.baseline_m, 0.095);
  EXPECT_NEAR((c.T_body_camera.translation() - Vector3d(0.1, 0, 0)).norm(), 0.0, 1e-12);
  DepthCameraConfig bad;
  bad.max_range_m = 0.3;
  EXPECT_THROW(bad.validate(), std::invalid_argument);
}
