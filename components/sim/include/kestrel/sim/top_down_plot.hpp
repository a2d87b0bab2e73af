// Top-down pictures of a world for people: bounds, static obstacles (shaded by height), agents
// with their paths over a time window (hollow at the start of the window, filled with a 1 s
// velocity arrow at its end), start, goal, and optional overlays from other tools — a flown
// path coloured by time (with a colour bar), planned polylines, ellipses (e.g. perceived
// obstacles), replan and collision markers. Drawn with OpenCV, which stays out of this header.
// Pure functions of their inputs; thread safe.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "kestrel/sim/world.hpp"

namespace kestrel::sim {

struct Rgb {
  uint8_t r = 0, g = 0, b = 0;
};

struct PlotPolyline {
  std::vector<Eigen::Vector3d> points;  // world; z is ignored
  Rgb color{30, 90, 200};
  int width_px = 2;
  std::string label;  // shown in the legend when not empty
};

struct PlotEllipse {
  Eigen::Vector2d center = Eigen::Vector2d::Zero();
  Eigen::Vector2d semi_axes = Eigen::Vector2d::Ones();  // along world x and y
  Rgb color{200, 40, 160};
};

struct TopDownOverlays {
  double window_begin_s = 0.0;  // agents are drawn from here ...
  double window_end_s = 10.0;   // ... to here
  bool agent_paths = true;
  std::vector<Eigen::Vector3d> flown_path;  // the vehicle's path, coloured by flown_stamps_s
  std::vector<double> flown_stamps_s;       // same length as flown_path, or empty (one colour)
  std::vector<PlotPolyline> polylines;
  std::vector<PlotEllipse> ellipses;
  std::vector<Eigen::Vector3d> replan_markers;
  std::vector<Eigen::Vector3d> collision_markers;
  std::string title;  // default: scenario name, seed and window
};

struct TopDownStyle {
  double pixels_per_m = 0.0;  // 0: fit the longer side of the bounds into max_side_px
  int max_side_px = 1400;
};

struct RgbImage {
  int width = 0, height = 0;
  std::vector<uint8_t> rgb;  // row-major, 3 bytes per pixel
};

RgbImage draw_top_down(const World& world, const TopDownOverlays& overlays, const TopDownStyle& style = {});
// Throws std::runtime_error when the file cannot be written.
void write_png(const RgbImage& image, const std::string& path);

}  // namespace kestrel::sim
