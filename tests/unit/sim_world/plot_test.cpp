// The top-down picture: its layout and what is drawn where.
#include "kestrel/sim/top_down_plot.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>

#include "test_worlds.hpp"

using namespace kestrel::sim;
using Eigen::Vector3d;

namespace {

std::array<int, 3> pixel(const RgbImage& im, int x, int y) {
  const std::size_t i = 3 * (static_cast<std::size_t>(y) * im.width + x);
  return {im.rgb[i], im.rgb[i + 1], im.rgb[i + 2]};
}

}  // namespace

TEST(TopDownPlot, DrawsTheWorldToScaleWithOverlays) {
  // 10 x 10 m at 40 px/m: the map is 400 x 400 px, from x = 50 px and y = 64 px.
  const World w(tw::spec_of(tw::yaml_of(
      "static_obstacles:\n  boxes:\n    - {center: [5, 5, 1.5], size: [2, 2, 3]}\n"
      "agents:\n  explicit:\n    - {shape: ellipsoid, size: [0.6, 0.6, 1.8], motion: constant_velocity, start: [2, 8], "
      "velocity_mps: [1, 0]}\n")));
  TopDownOverlays ov;
  ov.window_end_s = 4.0;
  ov.flown_path = {Vector3d(1, 1, 1), Vector3d(3, 2, 1), Vector3d(8, 2, 1)};
  ov.flown_stamps_s = {0.0, 2.0, 5.0};
  ov.collision_markers = {Vector3d(8, 2, 1)};
  TopDownStyle style;
  style.pixels_per_m = 40.0;
  const RgbImage im = draw_top_down(w, ov, style);
  EXPECT_EQ(im.width, 760);  // 50 + 400 + 110 for the colour bar, widened to the legend's 760
  EXPECT_EQ(im.height, 64 + 400 + 56);
  auto px = [&](double x, double y) { return pixel(im, static_cast<int>(50 + x * 40), static_cast<int>(64 + (10 - y) * 40)); };
  const auto obstacle = px(5.0, 5.0);  // full height: the darkest grey
  EXPECT_EQ(obstacle[0], 90);
  EXPECT_EQ(obstacle[0], obstacle[1]);
  const auto start = px(1.0, 1.0);  // filled green disc
  EXPECT_LT(start[0], 60);
  EXPECT_GT(start[1], 120);
  const auto walker = px(6.0, 8.0);  // filled at its position at the end of the window (t = 4)
  EXPECT_NE(walker, (std::array<int, 3>{255, 255, 255}));
  const auto empty = px(8.5, 6.5);
  EXPECT_EQ(empty, (std::array<int, 3>{255, 255, 255}));
  const auto collision = px(8.0, 2.0);
  EXPECT_GT(collision[0], 200);
  EXPECT_LT(collision[1], 60);
  const std::string path = std::string(KESTREL_BINARY_DIR) + "/test_top_down.png";
  write_png(im, path);
  std::ifstream f(path, std::ios::binary);
  char sig[8] = {};
  f.read(sig, 8);
  EXPECT_EQ(std::string(sig + 1, 3), "PNG");
  std::remove(path.c_str());
  EXPECT_THROW(write_png(im, "/nonexistent-dir/x.png"), std::runtime_error);
}
