#include "kestrel/sim/scenario.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <sstream>

namespace kestrel::sim {

namespace {

constexpr double kDeg = M_PI / 180.0;

std::string fmt(const Eigen::VectorXd& v) {
  std::ostringstream os;
  os << "[";
  for (int i = 0; i < v.size(); ++i) os << (i ? ", " : "") << v[i];
  os << "]";
  return os.str();
}

Eigen::Vector2d vec2(const Config& c, const std::string& key) {
  const auto v = c.get_doubles(key, 2);
  return {v[0], v[1]};
}

Eigen::Vector3d vec3(const Config& c, const std::string& key) {
  const auto v = c.get_doubles(key, 3);
  return {v[0], v[1], v[2]};
}

double positive(const Config& c, const std::string& key) {
  const double v = c.get<double>(key);
  if (!(v > 0.0)) {
    std::ostringstream os;
    os << "must be > 0, got " << v;
    c.fail(key, os.str());
  }
  return v;
}

double non_negative(const Config& c, const std::string& key) {
  const double v = c.get<double>(key);
  if (v < 0.0) {
    std::ostringstream os;
    os << "must be >= 0, got " << v;
    c.fail(key, os.str());
  }
  return v;
}

Eigen::Vector3d positive3(const Config& c, const std::string& key) {
  const Eigen::Vector3d v = vec3(c, key);
  if (!(v.array() > 0.0).all()) c.fail(key, "must be > 0 in every axis, got " + fmt(v));
  return v;
}

// [min, max] with min <= max (and min > 0 when sizes).
void range(const Config& c, const std::string& key, bool is_size, double* lo, double* hi) {
  const auto v = c.get_doubles(key, 2);
  if (v[0] > v[1]) c.fail(key, "expected [min, max] with min <= max, got " + fmt(Eigen::Vector2d(v[0], v[1])));
  if (is_size && !(v[0] > 0.0)) c.fail(key, "must be > 0, got " + fmt(Eigen::Vector2d(v[0], v[1])));
  if (!is_size && v[0] < 0.0) c.fail(key, "must be >= 0, got " + fmt(Eigen::Vector2d(v[0], v[1])));
  *lo = v[0];
  *hi = v[1];
}

double optional_double(const Config& c, const std::string& key, double fallback) {
  return c.has(key) ? c.get<double>(key) : fallback;
}

void check_inside_bounds(const Config& c, const std::string& key, const Aabb& box, const Aabb& bounds) {
  const double tol = 1e-9;
  if ((box.min.array() < bounds.min.array() - tol).any() || (box.max.array() > bounds.max.array() + tol).any()) {
    c.fail(key, "obstacle extends outside the bounds: it spans " + fmt(box.min) + " to " + fmt(box.max) +
                    ", the bounds are " + fmt(bounds.min) + " to " + fmt(bounds.max));
  }
}

void region(const Config& c, const Aabb& bounds, Eigen::Vector2d* lo, Eigen::Vector2d* hi) {
  if (!c.has("region")) {
    *lo = bounds.min.head<2>();
    *hi = bounds.max.head<2>();
    return;
  }
  *lo = vec2(c, "region.min");
  *hi = vec2(c, "region.max");
  if (!(lo->array() < hi->array()).all()) c.fail("region", "expected min < max in x and y");
  if ((lo->array() < bounds.min.head<2>().array()).any() || (hi->array() > bounds.max.head<2>().array()).any())
    c.fail("region", "region must lie inside the bounds");
}

AgentShape agent_shape(const Config& c, const Eigen::Vector3d& size) {
  const std::string s = c.get_choice("shape", {"ellipsoid", "cylinder"});
  if (s == "cylinder" && size.x() != size.y())
    c.fail("size", "a cylinder's x and y sizes are its diameter and must be equal, got " + fmt(size));
  return s == "cylinder" ? AgentShape::kCylinder : AgentShape::kEllipsoid;
}

void read_accel(const Config& c, RandomAccelerationMotion* m) {
  range(c, "accel_mps2", false, &m->accel_min_mps2, &m->accel_max_mps2);
  range(c, "speed_range_mps", true, &m->speed_min_mps, &m->speed_max_mps);
  m->segment_s = positive(c, "segment_s");
}

AgentSpec read_agent(const Config& c, const Aabb& bounds) {
  AgentSpec a;
  a.key = c.path("");
  a.size_m = positive3(c, "size");
  a.shape = agent_shape(c, a.size_m);
  const std::string model = c.get_choice("motion", {"constant_velocity", "waypoints", "stop_and_go", "random_acceleration"});
  if (model == "waypoints") {
    WaypointMotion m;
    for (const auto& w : c.list("waypoints")) m.waypoints.push_back(vec2(w, "xy"));
    if (m.waypoints.empty()) c.fail("waypoints", "needs at least one waypoint");
    for (std::size_t i = 1; i < m.waypoints.size(); ++i)
      if ((m.waypoints[i] - m.waypoints[i - 1]).norm() < 1e-6)
        c.fail("waypoints", "waypoints " + std::to_string(i - 1) + " and " + std::to_string(i) + " coincide");
    m.speed_mps = positive(c, "speed_mps");
    m.dwell_s = c.has("dwell_s") ? non_negative(c, "dwell_s") : 0.0;
    m.cyclic = c.has("cyclic") ? c.get<bool>("cyclic") : false;
    if (m.cyclic && m.waypoints.size() > 1 && (m.waypoints.back() - m.waypoints.front()).norm() < 1e-6)
      c.fail("waypoints", "a cyclic patrol returns to the first waypoint by itself: drop the repeated last one");
    a.start_xy = m.waypoints.front();
    a.motion = m;
  } else {
    a.start_xy = vec2(c, "start");
    const Eigen::Vector2d v = vec2(c, "velocity_mps");
    if (model == "constant_velocity") {
      a.motion = ConstantVelocityMotion{v};
    } else if (model == "stop_and_go") {
      StopAndGoMotion m;
      m.velocity_mps = v;
      m.go_s = positive(c, "go_s");
      m.stop_s = positive(c, "stop_s");
      m.phase_s = c.has("phase_s") ? non_negative(c, "phase_s") : 0.0;
      if (m.phase_s >= m.go_s + m.stop_s) c.fail("phase_s", "must be less than go_s + stop_s");
      a.motion = m;
    } else {
      RandomAccelerationMotion m;
      m.initial_velocity_mps = v;
      read_accel(c, &m);
      const double s = v.norm();
      if (s < m.speed_min_mps || s > m.speed_max_mps)
        c.fail("velocity_mps", "initial speed must lie in speed_range_mps");
      a.motion = m;
    }
  }
  const double r = a.footprint_radius();
  const Eigen::Vector2d lo = bounds.min.head<2>().array() + r, hi = bounds.max.head<2>().array() - r;
  auto inside = [&](const Eigen::Vector2d& p) { return (p.array() >= lo.array()).all() && (p.array() <= hi.array()).all(); };
  if (const auto* w = std::get_if<WaypointMotion>(&a.motion)) {
    for (std::size_t i = 0; i < w->waypoints.size(); ++i)
      if (!inside(w->waypoints[i]))
        c.fail("waypoints", "waypoint " + std::to_string(i) + " puts the agent (radius " + std::to_string(r) +
                                " m) outside the bounds");
  } else if (!inside(a.start_xy)) {
    c.fail("start", "puts the agent (footprint radius " + std::to_string(r) + " m) outside the bounds");
  }
  if (a.size_m.z() > bounds.max.z() - bounds.min.z()) c.fail("size", "agent taller than the bounds");
  return a;
}

RandomAgents read_random_agents(const Config& c, const Aabb& bounds) {
  RandomAgents g;
  g.key = c.path("");
  g.count = c.get_int("count", 0, 100000);
  g.size_m = positive3(c, "size");
  g.shape = agent_shape(c, g.size_m);
  const std::string model = c.get_choice("motion", {"constant_velocity", "stop_and_go", "random_acceleration"});
  range(c, "speed_mps", false, &g.speed_min_mps, &g.speed_max_mps);
  if (model == "constant_velocity") {
    g.model = RandomAgents::Model::kConstantVelocity;
  } else if (model == "stop_and_go") {
    g.model = RandomAgents::Model::kStopAndGo;
    range(c, "go_s", true, &g.go_min_s, &g.go_max_s);
    range(c, "stop_s", true, &g.stop_min_s, &g.stop_max_s);
  } else {
    g.model = RandomAgents::Model::kRandomAcceleration;
    read_accel(c, &g.accel);
    if (g.speed_min_mps < g.accel.speed_min_mps || g.speed_max_mps > g.accel.speed_max_mps)
      c.fail("speed_mps", "initial speeds must lie in speed_range_mps");
  }
  region(c, bounds, &g.region_min, &g.region_max);
  g.keep_clear_m = c.has("keep_clear_m") ? non_negative(c, "keep_clear_m") : 1.5;
  if (g.size_m.z() > bounds.max.z() - bounds.min.z()) c.fail("size", "agent taller than the bounds");
  return g;
}

RandomObstacles read_random_obstacles(const Config& c, const Aabb& bounds) {
  RandomObstacles g;
  g.key = c.path("");
  g.shape = c.get_choice("shape", {"box", "cylinder"}) == "box" ? RandomObstacles::Shape::kBox
                                                                 : RandomObstacles::Shape::kCylinder;
  region(c, bounds, &g.region_min, &g.region_max);
  if (c.has("count") == c.has("density_per_m2")) c.fail("count", "give exactly one of count and density_per_m2");
  if (c.has("count")) {
    g.count = c.get_int("count", 0, 100000);
  } else {
    const double density = c.get_double("density_per_m2", 0.0, 100.0);
    const Eigen::Vector2d e = g.region_max - g.region_min;
    g.count = static_cast<int>(std::lround(density * e.x() * e.y()));
  }
  const double height = bounds.max.z() - bounds.min.z();
  if (g.shape == RandomObstacles::Shape::kBox) {
    g.size_min = positive3(c, "size_min");
    g.size_max = positive3(c, "size_max");
    if ((g.size_min.array() > g.size_max.array()).any()) c.fail("size_max", "must be >= size_min in every axis");
    if (g.size_max.z() > height) c.fail("size_max", "taller than the bounds");
    g.random_yaw = c.has("random_yaw") ? c.get<bool>("random_yaw") : false;
  } else {
    range(c, "radius_m", true, &g.radius_min_m, &g.radius_max_m);
    range(c, "height_m", true, &g.height_min_m, &g.height_max_m);
    if (g.height_max_m > height) c.fail("height_m", "taller than the bounds");
  }
  g.keep_clear_m = c.has("keep_clear_m") ? non_negative(c, "keep_clear_m") : 1.0;
  g.min_gap_m = c.has("min_gap_m") ? non_negative(c, "min_gap_m") : 0.0;
  return g;
}

void read_static(const Config& c, ScenarioSpec* s) {
  if (c.has("boxes")) {
    for (const auto& b : c.list("boxes")) {
      Box box;
      box.center = vec3(b, "center");
      box.half_extents = 0.5 * positive3(b, "size");
      box.yaw_rad = optional_double(b, "yaw_deg", 0.0) * kDeg;
      check_inside_bounds(b, "center", bounding_box(box), s->bounds);
      s->obstacles.push_back(StaticObstacle::make_box(box, b.path("")));
    }
  }
  if (c.has("cylinders")) {
    for (const auto& k : c.list("cylinders")) {
      Cylinder cyl;
      cyl.center_xy = vec2(k, "center");
      cyl.radius = positive(k, "radius_m");
      cyl.z_min = optional_double(k, "z_min_m", 0.0);
      cyl.z_max = cyl.z_min + positive(k, "height_m");
      check_inside_bounds(k, "center", bounding_box(cyl), s->bounds);
      s->obstacles.push_back(StaticObstacle::make_cylinder(cyl, k.path("")));
    }
  }
  if (c.has("walls")) {
    for (const auto& w : c.list("walls")) {
      const Eigen::Vector2d from = vec2(w, "from"), to = vec2(w, "to");
      const double length = (to - from).norm();
      if (!(length > 0.0)) w.fail("to", "length must be > 0: the wall's ends coincide");
      const double thickness = positive(w, "thickness_m"), height = positive(w, "height_m");
      const double z_min = optional_double(w, "z_min_m", 0.0);
      Box box;
      box.center = Eigen::Vector3d(0.5 * (from.x() + to.x()), 0.5 * (from.y() + to.y()), z_min + 0.5 * height);
      box.half_extents = Eigen::Vector3d(0.5 * length, 0.5 * thickness, 0.5 * height);
      box.yaw_rad = std::atan2(to.y() - from.y(), to.x() - from.x());
      check_inside_bounds(w, "from", bounding_box(box), s->bounds);
      s->obstacles.push_back(StaticObstacle::make_box(box, w.path("")));
    }
  }
  if (c.has("random"))
    for (const auto& g : c.list("random")) s->random_obstacles.push_back(read_random_obstacles(g, s->bounds));
}

}  // namespace

void scenario_error(const ScenarioSpec& spec, const std::string& key, const std::string& what) {
  throw ConfigError(spec.source + ": key '" + key + "': " + what);
}

ScenarioSpec parse_scenario(const Config& root) {
  ScenarioSpec s;
  s.source = root.source();
  s.name = root.get<std::string>("name");
  s.description = root.get<std::string>("description");
  s.seed = root.get<uint32_t>("seed");
  s.duration_s = root.get<double>("duration_s");
  if (!(s.duration_s > 0.0)) root.fail("duration_s", "must be > 0");
  s.bounds.min = vec3(root, "bounds.min");
  s.bounds.max = vec3(root, "bounds.max");
  if (!(s.bounds.min.array() < s.bounds.max.array()).all()) root.fail("bounds", "expected min < max in x, y and z");
  s.floor = root.has("floor") ? root.get<bool>("floor") : true;
  s.vehicle.radius_m = positive(root, "vehicle.radius_m");
  s.vehicle.v_max_mps = positive(root, "vehicle.v_max_mps");
  s.vehicle.a_max_mps2 = positive(root, "vehicle.a_max_mps2");
  s.start = vec3(root, "start");
  s.goal = vec3(root, "goal");
  const Eigen::Vector3d to_goal = s.goal - s.start;
  s.start_yaw_rad = root.has("start_yaw_deg") ? root.get<double>("start_yaw_deg") * kDeg
                                              : std::atan2(to_goal.y(), to_goal.x());
  if (root.has("static_obstacles")) read_static(root.child("static_obstacles"), &s);
  if (root.has("agents")) {
    const Config agents = root.child("agents");
    if (agents.has("explicit"))
      for (const auto& a : agents.list("explicit")) s.agents.push_back(read_agent(a, s.bounds));
    if (agents.has("random"))
      for (const auto& g : agents.list("random")) s.random_agents.push_back(read_random_agents(g, s.bounds));
  }
  root.finish();
  return s;
}

ScenarioSpec load_scenario(const std::string& path) { return parse_scenario(Config::from_file(path)); }

std::vector<std::string> list_scenarios(const std::string& dir) {
  std::vector<std::string> names;
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(dir, ec))
    if (e.path().extension() == ".yaml") names.push_back(e.path().stem().string());
  std::sort(names.begin(), names.end());
  return names;
}

}  // namespace kestrel::sim
