#include "kestrel/sim/top_down_plot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

namespace kestrel::sim {

namespace {

cv::Scalar bgr(const Rgb& c) { return cv::Scalar(c.b, c.g, c.r); }

const Rgb kAgentPalette[] = {{31, 119, 180}, {255, 127, 14}, {44, 160, 44},  {214, 39, 40},  {148, 103, 189},
                             {140, 86, 75},  {227, 119, 194}, {188, 189, 34}, {23, 190, 207}, {127, 127, 127}};
const Rgb kStart{0, 160, 60}, kGoal{210, 30, 30}, kText{20, 20, 20}, kCollision{230, 0, 0};

// A perceptually ordered colour map (viridis, by five anchors) for time along the flown path.
Rgb time_color(double s) {
  static const double anchors[5][3] = {{68, 1, 84}, {59, 82, 139}, {33, 145, 140}, {94, 201, 98}, {253, 231, 37}};
  s = std::min(1.0, std::max(0.0, s)) * 4.0;
  const int i = std::min(3, static_cast<int>(s));
  const double f = s - i;
  Rgb c;
  c.r = static_cast<uint8_t>(anchors[i][0] + f * (anchors[i + 1][0] - anchors[i][0]));
  c.g = static_cast<uint8_t>(anchors[i][1] + f * (anchors[i + 1][1] - anchors[i][1]));
  c.b = static_cast<uint8_t>(anchors[i][2] + f * (anchors[i + 1][2] - anchors[i][2]));
  return c;
}

struct Canvas {
  cv::Mat img;
  double ppm = 10.0;
  double x0 = 0, y1 = 0;  // world x at the map's left edge, world y at its top edge
  int left = 0, top = 0;

  cv::Point px(double x, double y) const {
    return {static_cast<int>(std::lround(left + (x - x0) * ppm)), static_cast<int>(std::lround(top + (y1 - y) * ppm))};
  }
  cv::Point px(const Eigen::Vector3d& p) const { return px(p.x(), p.y()); }
  cv::Point2f pxf(double x, double y) const {
    return {static_cast<float>(left + (x - x0) * ppm), static_cast<float>(top + (y1 - y) * ppm)};
  }
  void text(const std::string& s, cv::Point at, double scale = 0.45, const Rgb& c = kText) {
    cv::putText(img, s, at, cv::FONT_HERSHEY_SIMPLEX, scale, bgr(c), 1, cv::LINE_AA);
  }
};

void draw_obstacle(Canvas& cv_, const StaticObstacle& o, double z_top) {
  const Aabb b = o.bounds();
  const double tall = std::min(1.0, (b.max.z() - b.min.z()) / std::max(1e-6, z_top));
  const int level = static_cast<int>(200 - 110 * tall);  // taller is darker
  const cv::Scalar fill(level, level, level), edge(60, 60, 60);
  if (o.kind == StaticObstacle::Kind::kCylinder) {
    const cv::Point c = cv_.px(o.cylinder.center_xy.x(), o.cylinder.center_xy.y());
    const int r = std::max(1, static_cast<int>(std::lround(o.cylinder.radius * cv_.ppm)));
    cv::circle(cv_.img, c, r, fill, cv::FILLED, cv::LINE_AA);
    cv::circle(cv_.img, c, r, edge, 1, cv::LINE_AA);
    return;
  }
  const double c = std::cos(o.box.yaw_rad), s = std::sin(o.box.yaw_rad);
  const double hx = o.box.half_extents.x(), hy = o.box.half_extents.y();
  std::vector<cv::Point> poly;
  const double signs[4][2] = {{1, 1}, {1, -1}, {-1, -1}, {-1, 1}};
  for (const auto& sg : signs) {
    const double lx = sg[0] * hx, ly = sg[1] * hy;
    poly.push_back(cv_.px(o.box.center.x() + c * lx - s * ly, o.box.center.y() + s * lx + c * ly));
  }
  cv::fillConvexPoly(cv_.img, poly, fill, cv::LINE_AA);
  cv::polylines(cv_.img, poly, true, edge, 1, cv::LINE_AA);
}

void draw_agent_body(Canvas& cv_, const AgentState& s, const Rgb& color, bool filled) {
  const cv::Point c = cv_.px(s.position);
  const cv::Size axes(std::max(1, static_cast<int>(std::lround(s.semi_axes.x() * cv_.ppm))),
                      std::max(1, static_cast<int>(std::lround(s.semi_axes.y() * cv_.ppm))));
  if (filled) {
    cv::ellipse(cv_.img, c, axes, 0, 0, 360, bgr(color), cv::FILLED, cv::LINE_AA);
    cv::ellipse(cv_.img, c, axes, 0, 0, 360, cv::Scalar(40, 40, 40), 1, cv::LINE_AA);
  } else {
    cv::ellipse(cv_.img, c, axes, 0, 0, 360, bgr(color), 1, cv::LINE_AA);
  }
}

void draw_marker_triangle(Canvas& cv_, cv::Point p, const cv::Scalar& color, int size) {
  std::vector<cv::Point> tri{{p.x, p.y - size}, {p.x - size, p.y + size}, {p.x + size, p.y + size}};
  cv::fillConvexPoly(cv_.img, tri, color, cv::LINE_AA);
}

void draw_cross(Canvas& cv_, cv::Point p, const cv::Scalar& color, int size, int width) {
  cv::line(cv_.img, {p.x - size, p.y - size}, {p.x + size, p.y + size}, color, width, cv::LINE_AA);
  cv::line(cv_.img, {p.x - size, p.y + size}, {p.x + size, p.y - size}, color, width, cv::LINE_AA);
}

std::string num(double v, const char* f = "%.1f") {
  char buf[32];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

// The picture and its two canvases in the same map coordinates: map draws into a view a few
// pixels larger than the bounds, so anything leaving the bounds (an arrow, a marker) is clipped
// there, not over the legend; page is the whole picture (title, legend, bars).
struct Layout {
  cv::Mat full;
  Canvas map, page;
  int map_w = 0, map_h = 0;
};

Layout lay_out(const Aabb& b, double ppm, bool time_colored) {
  const double ex = b.max.x() - b.min.x(), ey = b.max.y() - b.min.y();
  Layout l;
  l.map.ppm = ppm;
  const int map_left = 50, map_top = 64, pad = 14;
  l.map_w = static_cast<int>(std::ceil(ex * ppm));
  l.map_h = static_cast<int>(std::ceil(ey * ppm));
  const int right = time_colored ? 110 : 30, bottom = 56;
  const int width = std::max(map_left + l.map_w + right, 760);
  l.full = cv::Mat(map_top + l.map_h + bottom, width, CV_8UC3, cv::Scalar(255, 255, 255));
  l.map.img = l.full(cv::Rect(map_left - pad, map_top - pad, l.map_w + 2 * pad, l.map_h + 2 * pad));
  l.map.left = pad;
  l.map.top = pad;
  l.map.x0 = b.min.x();
  l.map.y1 = b.max.y();
  l.page = l.map;
  l.page.img = l.full;
  l.page.left = map_left;
  l.page.top = map_top;
  return l;
}

// Grid: 1 m (when it is at least 8 px) and 5 m lines, labelled every 5 m on the axes; the bounds.
void draw_grid(Canvas& map, Canvas& page, const Aabb& b) {
  const double step_minor = map.ppm >= 8.0 ? 1.0 : 5.0;
  for (double x = std::ceil(b.min.x() / step_minor) * step_minor; x <= b.max.x() + 1e-9; x += step_minor) {
    const bool major = std::fmod(std::abs(x), 5.0) < 1e-9;
    cv::line(map.img, map.px(x, b.min.y()), map.px(x, b.max.y()), major ? cv::Scalar(215, 215, 215) : cv::Scalar(238, 238, 238), 1);
    if (major) page.text(num(x, "%.0f"), page.px(x, b.min.y()) + cv::Point(-8, 16), 0.4);
  }
  for (double y = std::ceil(b.min.y() / step_minor) * step_minor; y <= b.max.y() + 1e-9; y += step_minor) {
    const bool major = std::fmod(std::abs(y), 5.0) < 1e-9;
    cv::line(map.img, map.px(b.min.x(), y), map.px(b.max.x(), y), major ? cv::Scalar(215, 215, 215) : cv::Scalar(238, 238, 238), 1);
    if (major) page.text(num(y, "%.0f"), page.px(b.min.x(), y) + cv::Point(-34, 5), 0.4);
  }
  cv::rectangle(map.img, map.px(b.min.x(), b.max.y()), map.px(b.max.x(), b.min.y()), cv::Scalar(0, 0, 0), 2);
}

// Agents: path over the window, hollow at its start, filled with a 1 s velocity arrow at its end.
void draw_agents(Canvas& map, const World& world, const TopDownOverlays& ov) {
  for (std::size_t i = 0; i < world.agent_count(); ++i) {
    const Agent& a = world.agent(i);
    const Rgb color = kAgentPalette[i % (sizeof kAgentPalette / sizeof kAgentPalette[0])];
    if (ov.agent_paths && ov.window_end_s > ov.window_begin_s) {
      std::vector<cv::Point> pts;
      for (const auto& p : a.path(ov.window_begin_s, ov.window_end_s)) pts.push_back(map.px(p));
      cv::polylines(map.img, pts, false, bgr(color), 1, cv::LINE_AA);
    }
    draw_agent_body(map, a.state(ov.window_begin_s), color, false);
    const AgentState end = a.state(ov.window_end_s);
    draw_agent_body(map, end, color, true);
    const Eigen::Vector3d tip = end.position + end.velocity;
    if (end.velocity.head<2>().norm() > 1e-3)
      cv::arrowedLine(map.img, map.px(end.position), map.px(tip), cv::Scalar(30, 30, 30), 1, cv::LINE_AA, 0, 0.25);
  }
}

// The caller's ellipses and polylines, then the flown path coloured by time over [t_lo, t_hi],
// the replan and collision markers.
void draw_overlays(Canvas& map, const TopDownOverlays& ov, bool time_colored, double t_lo, double t_hi) {
  for (const auto& e : ov.ellipses) {
    const cv::Size axes(std::max(1, static_cast<int>(std::lround(e.semi_axes.x() * map.ppm))),
                        std::max(1, static_cast<int>(std::lround(e.semi_axes.y() * map.ppm))));
    cv::ellipse(map.img, map.px(e.center.x(), e.center.y()), axes, 0, 0, 360, bgr(e.color), 2, cv::LINE_AA);
  }
  for (const auto& pl : ov.polylines) {
    std::vector<cv::Point> pts;
    for (const auto& p : pl.points) pts.push_back(map.px(p));
    cv::polylines(map.img, pts, false, bgr(pl.color), pl.width_px, cv::LINE_AA);
  }
  for (std::size_t i = 1; i < ov.flown_path.size(); ++i) {
    const Rgb c = time_colored ? time_color((ov.flown_stamps_s[i] - t_lo) / (t_hi - t_lo)) : Rgb{20, 20, 20};
    cv::line(map.img, map.px(ov.flown_path[i - 1]), map.px(ov.flown_path[i]), bgr(c), 3, cv::LINE_AA);
  }
  for (const auto& p : ov.replan_markers) draw_marker_triangle(map, map.px(p), cv::Scalar(20, 20, 20), 4);
  for (const auto& p : ov.collision_markers) draw_cross(map, map.px(p), bgr(kCollision), 7, 3);
}

void draw_start_goal(Canvas& map, const World& world) {
  const int mark = std::max(5, static_cast<int>(0.3 * map.ppm));
  cv::circle(map.img, map.px(world.start()), mark, bgr(kStart), cv::FILLED, cv::LINE_AA);
  map.text("S", map.px(world.start()) + cv::Point(mark + 2, -mark), 0.5, kStart);
  draw_cross(map, map.px(world.goal()), bgr(kGoal), mark, 3);
  map.text("G", map.px(world.goal()) + cv::Point(mark + 2, -mark), 0.5, kGoal);
}

// Title and legend above the map.
void draw_title_and_legend(Canvas& page, const World& world, const TopDownOverlays& ov) {
  const Aabb& b = world.bounds();
  const double ex = b.max.x() - b.min.x(), ey = b.max.y() - b.min.y();
  std::string title = ov.title;
  if (title.empty()) {
    title = world.spec().name + "  seed " + std::to_string(world.seed()) + "  " +
            num(ex, "%.0f") + " x " + num(ey, "%.0f") + " m, " + std::to_string(world.static_obstacles().size()) +
            " static, " + std::to_string(world.agent_count()) + " agents, t = " + num(ov.window_begin_s) + " .. " +
            num(ov.window_end_s) + " s";
  }
  page.text(title, {page.left, 22}, 0.55);
  int lx = page.left;
  const int ly = 46;
  auto legend = [&](const std::string& label) {
    page.text(label, {lx + 16, ly + 5}, 0.42);
    int base;
    lx += 16 + cv::getTextSize(label, cv::FONT_HERSHEY_SIMPLEX, 0.42, 1, &base).width + 18;
  };
  cv::rectangle(page.img, {lx, ly - 5}, {lx + 10, ly + 5}, cv::Scalar(140, 140, 140), cv::FILLED);
  legend("static (darker = taller)");
  cv::circle(page.img, {lx + 5, ly}, 5, bgr(kAgentPalette[0]), 1, cv::LINE_AA);
  legend("agent at " + num(ov.window_begin_s) + " s");
  cv::circle(page.img, {lx + 5, ly}, 5, bgr(kAgentPalette[0]), cv::FILLED, cv::LINE_AA);
  legend("at " + num(ov.window_end_s) + " s (arrow: 1 s of velocity)");
  if (!ov.replan_markers.empty()) {
    draw_marker_triangle(page, {lx + 5, ly}, cv::Scalar(20, 20, 20), 4);
    legend("replan");
  }
  if (!ov.collision_markers.empty()) {
    draw_cross(page, {lx + 5, ly}, bgr(kCollision), 5, 2);
    legend("collision");
  }
  for (const auto& pl : ov.polylines) {
    if (pl.label.empty()) continue;
    cv::line(page.img, {lx, ly}, {lx + 12, ly}, bgr(pl.color), pl.width_px, cv::LINE_AA);
    legend(pl.label);
  }
}

// Scale bar below the map, and (when the path is coloured by time) the colour bar beside it.
void draw_bars(Canvas& page, const Layout& l, double ex, bool time_colored, double t_lo, double t_hi) {
  const double ppm = l.map.ppm;
  const double bar_m = ex >= 20.0 ? 5.0 : 1.0;
  const cv::Point bar0(page.left, page.top + l.map_h + 40);
  cv::line(page.img, bar0, bar0 + cv::Point(static_cast<int>(bar_m * ppm), 0), cv::Scalar(0, 0, 0), 3);
  page.text(num(bar_m, "%.0f") + " m", bar0 + cv::Point(static_cast<int>(bar_m * ppm) + 8, 5), 0.45);
  page.text("x [m] right, y [m] up", bar0 + cv::Point(static_cast<int>(bar_m * ppm) + 70, 5), 0.4);
  if (!time_colored) return;
  const int x = page.left + l.map_w + 30, y0 = page.top, h = std::max(60, l.map_h);
  for (int i = 0; i < h; ++i)
    cv::line(page.img, {x, y0 + i}, {x + 16, y0 + i}, bgr(time_color(1.0 - static_cast<double>(i) / (h - 1))), 1);
  page.text(num(t_hi) + " s", {x + 20, y0 + 10}, 0.4);
  page.text(num(t_lo) + " s", {x + 20, y0 + h}, 0.4);
  page.text("time", {x - 4, y0 - 8}, 0.4);
}

}  // namespace

RgbImage draw_top_down(const World& world, const TopDownOverlays& ov, const TopDownStyle& style) {
  const Aabb& b = world.bounds();
  const double ex = b.max.x() - b.min.x(), ey = b.max.y() - b.min.y();
  const double ppm = style.pixels_per_m > 0.0 ? style.pixels_per_m : style.max_side_px / std::max(ex, ey);
  const bool time_colored = !ov.flown_path.empty() && ov.flown_stamps_s.size() == ov.flown_path.size();
  Layout l = lay_out(b, ppm, time_colored);

  draw_grid(l.map, l.page, b);
  for (const auto& o : world.static_obstacles()) draw_obstacle(l.map, o, b.max.z() - b.min.z());
  draw_agents(l.map, world, ov);
  double t_lo = 0.0, t_hi = 1.0;
  if (time_colored) {
    t_lo = *std::min_element(ov.flown_stamps_s.begin(), ov.flown_stamps_s.end());
    t_hi = std::max(t_lo + 1e-9, *std::max_element(ov.flown_stamps_s.begin(), ov.flown_stamps_s.end()));
  }
  draw_overlays(l.map, ov, time_colored, t_lo, t_hi);
  draw_start_goal(l.map, world);
  draw_title_and_legend(l.page, world, ov);
  draw_bars(l.page, l, ex, time_colored, t_lo, t_hi);

  RgbImage out;
  out.width = l.full.cols;
  out.height = l.full.rows;
  cv::Mat rgb;
  cv::cvtColor(l.full, rgb, cv::COLOR_BGR2RGB);
  out.rgb.assign(rgb.data, rgb.data + rgb.total() * rgb.elemSize());
  return out;
}

void write_png(const RgbImage& image, const std::string& path) {
  if (image.width <= 0 || image.height <= 0 || image.rgb.size() != static_cast<std::size_t>(image.width) * image.height * 3)
    throw std::runtime_error("write_png: empty or inconsistent image");
  const cv::Mat rgb(image.height, image.width, CV_8UC3, const_cast<uint8_t*>(image.rgb.data()));
  cv::Mat bgr_img;
  cv::cvtColor(rgb, bgr_img, cv::COLOR_RGB2BGR);
  bool ok = false;
  try {
    ok = cv::imwrite(path, bgr_img);
  } catch (const cv::Exception& e) {
    throw std::runtime_error("write_png: cannot write " + path + ": " + e.what());
  }
  if (!ok) throw std::runtime_error("write_png: cannot write " + path);
}

}  // namespace kestrel::sim
