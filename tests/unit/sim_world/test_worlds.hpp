// Small worlds for the tests, written as scenario YAML so they go through the real loader.
#pragma once

#include <string>

#include "kestrel/common/config.hpp"
#include "kestrel/sim/scenario.hpp"
#include "kestrel/sim/world.hpp"

namespace kestrel::sim::tw {

// The fixed part of a test scenario; the defaults are a 10 x 10 x 3 m world from the origin.
struct Base {
  std::string bounds = "{min: [0, 0, 0], max: [10, 10, 3]}";
  std::string start = "[1, 1, 1]";
  std::string goal = "[9, 9, 1]";
  bool floor = true;
  int seed = 1;
};

// A whole scenario: the base plus `extra` top-level YAML (static_obstacles:, agents:).
inline std::string yaml_of(const std::string& extra, const Base& b = {}) {
  return "name: test\ndescription: a test world\nseed: " + std::to_string(b.seed) + "\nduration_s: 10\nbounds: " +
         b.bounds + "\nfloor: " + (b.floor ? "true" : "false") + "\nstart: " + b.start + "\ngoal: " + b.goal +
         "\nvehicle: {radius_m: 0.2, v_max_mps: 2.0, a_max_mps2: 3.0}\n" + extra;
}

inline ScenarioSpec spec_of(const std::string& yaml) { return parse_scenario(Config::from_string(yaml, "test.yaml")); }

inline std::string error_of(const std::string& yaml) {
  try {
    World w(spec_of(yaml));
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

}  // namespace kestrel::sim::tw
