#include "kestrel/planning/flight_area.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>

namespace kestrel::planning {
namespace {

Eigen::Vector3d read_point(const Config& c, const std::string& key) {
  const std::vector<double> v = c.get_doubles(key, 3);
  for (double x : v)
    if (!std::isfinite(x)) c.fail(key, "every coordinate must be finite");
  return {v[0], v[1], v[2]};
}

std::string yaml_number(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

std::string yaml_point(const Eigen::Vector3d& p) {
  return "[" + yaml_number(p.x()) + ", " + yaml_number(p.y()) + ", " + yaml_number(p.z()) + "]";
}

}  // namespace

FlightArea load_flight_area(const std::string& path) {
  const Config c = Config::from_file(path);
  FlightArea a;
  a.bounds_min_m = read_point(c, "bounds.min");
  a.bounds_max_m = read_point(c, "bounds.max");
  if (!(a.bounds_min_m.array() < a.bounds_max_m.array()).all())
    c.fail("bounds.min", "must be below bounds.max on every axis");
  a.max_velocity_mps = c.get_double("vehicle.v_max_mps", 0.1, 20.0);
  a.max_acceleration_mps2 = c.get_double("vehicle.a_max_mps2", 0.1, 30.0);
  return a;  // no finish(): the file's other keys belong to its other readers (the simulator)
}

void apply_flight_area(const FlightArea& area, Config* planner_config) {
  Config& c = *planner_config;
  c.apply_override("map.bounds_min_m=" + yaml_point(area.bounds_min_m));
  c.apply_override("map.bounds_max_m=" + yaml_point(area.bounds_max_m));
  const double v = c.get<double>("limits.max_velocity_mps");
  if (area.max_velocity_mps < v) c.apply_override("limits.max_velocity_mps=" + yaml_number(area.max_velocity_mps));
  const double a = c.get<double>("limits.max_acceleration_mps2");
  if (area.max_acceleration_mps2 < a)
    c.apply_override("limits.max_acceleration_mps2=" + yaml_number(area.max_acceleration_mps2));
}

}  // namespace kestrel::planning
