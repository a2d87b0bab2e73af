// kestrel-sim-draw: a top-down picture of a scenario's world, so a person can look at it.
//   kestrel-sim-draw --scenario paper_table1 [--seed 7] [--from 0] [--duration 20] --out world.png
#include <CLI/CLI.hpp>

#include <cstdio>
#include <optional>

#include "kestrel/sim/top_down_plot.hpp"
#include "kestrel/sim/world.hpp"

int main(int argc, char** argv) {
  CLI::App app{"Draw a simulator scenario from above (bounds, obstacles, agents and their paths, start, goal)"};
  std::string scenario, out;
  std::optional<uint32_t> seed;
  double from_s = 0.0;
  std::optional<double> duration_s;
  double pixels_per_m = 0.0;
  app.add_option("--scenario", scenario, "scenario name in config/scenarios, or a .yaml path")->required();
  app.add_option("--seed", seed, "seed (default: the scenario's)");
  app.add_option("--from", from_s, "start of the agents' time window [s]")->check(CLI::NonNegativeNumber);
  app.add_option("--duration", duration_s, "length of the window [s] (default: the scenario's duration_s)")
      ->check(CLI::PositiveNumber);
  app.add_option("--pixels-per-m", pixels_per_m, "scale (default: fit 1400 px)")->check(CLI::NonNegativeNumber);
  app.add_option("--out", out, "PNG file to write")->required();
  CLI11_PARSE(app, argc, argv);
  try {
    const kestrel::sim::World world = kestrel::sim::load_world(scenario, seed);
    kestrel::sim::TopDownOverlays overlays;
    overlays.window_begin_s = from_s;
    overlays.window_end_s = from_s + duration_s.value_or(world.spec().duration_s);
    kestrel::sim::TopDownStyle style;
    style.pixels_per_m = pixels_per_m;
    kestrel::sim::write_png(kestrel::sim::draw_top_down(world, overlays, style), out);
    std::printf("%s: seed %u, %zu static obstacles, %zu agents -> %s\n", world.spec().name.c_str(), world.seed(),
                world.static_obstacles().size(), world.agent_count(), out.c_str());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "kestrel-sim-draw: %s\n", e.what());
    return 1;
  }
  return 0;
}
