// kestrel-bench-planner: the planner's closed-loop benchmark, paper Table II (N=20/v=1, N=20/v=2,
// N=50/v=1; 20 runs each) plus `crossing` and `corridor_person`, each with an ablation without
// the dynamic terms (no ellipsoid checks in the search, no J_d). One command writes
// results.json, results.md and a top-down picture per run (or per configuration).
//   kestrel-bench-planner [--runs 20] [--out DIR] [--scenarios a,b] [--pictures first|all|none]
#include <CLI/CLI.hpp>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "closed_loop.hpp"
#include "kestrel/common/config.hpp"
#include "kestrel/planning/planner_parameters.hpp"
#include "kestrel/sim/top_down_plot.hpp"
#include "kestrel/sim/world.hpp"
#include "report.hpp"

namespace {

using namespace kestrel;

std::string load_average() {
  std::ifstream in("/proc/loadavg");
  double a = 0, b = 0, c = 0;
  in >> a >> b >> c;
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.2f %.2f %.2f", a, b, c);
  return buf;
}

// The scenario's vehicle and world bounds are the planner's limits and goal bounds.
planning::PlannerParameters for_scenario(planning::PlannerParameters p, const sim::World& world, double z_min,
                                         double z_max, double bounds_margin_m) {
  const sim::VehicleLimits& veh = world.vehicle();
  p.planner.search.max_velocity_mps = p.planner.optimizer.max_velocity_mps = veh.v_max_mps;
  p.planner.search.max_acceleration_mps2 = p.planner.optimizer.max_acceleration_mps2 = veh.a_max_mps2;
  p.planner.search.min_altitude_m = p.planner.check.min_altitude_m = z_min;
  p.planner.search.max_altitude_m = p.planner.check.max_altitude_m = z_max;
  p.replan.bounds_min_m = world.bounds().min;
  p.replan.bounds_max_m = world.bounds().max;
  p.planner.search.box_min_xy = p.planner.check.box_min_xy = world.bounds().min.head<2>().array() + bounds_margin_m;
  p.planner.search.box_max_xy = p.planner.check.box_max_xy = world.bounds().max.head<2>().array() - bounds_margin_m;
  return p;
}

// Times in the picture are the agents' (flight time + head start), so the agents' paths and the
// flown path's colours agree.
void draw(const sim::World& world, const bench::LoopResult& r, const std::string& variant, double head_start_s,
          const std::string& path) {
  sim::TopDownOverlays ov;
  ov.window_begin_s = head_start_s;
  ov.window_end_s = head_start_s + std::max(1.0, r.flown_t.empty() ? 1.0 : r.flown_t.back());
  ov.flown_path = r.flown;
  for (double t : r.flown_t) ov.flown_stamps_s.push_back(t + head_start_s);
  ov.replan_markers = r.replan_points;
  ov.collision_markers = r.collision_points;
  for (std::size_t i = 0; i < r.plans.size(); i += 10) {
    sim::PlotPolyline pl;
    pl.points = r.plans[i];
    pl.color = {120, 120, 120};
    pl.width_px = 1;
    if (i == 0) pl.label = "published trajectories (every 10th)";
    ov.polylines.push_back(pl);
  }
  for (std::size_t i = 0; i < r.emergency_points.size(); ++i) {
    sim::PlotEllipse e;
    e.center = r.emergency_points[i].head<2>();
    e.semi_axes = Eigen::Vector2d(0.3, 0.3);
    e.color = {230, 120, 0};
    ov.ellipses.push_back(e);
  }
  char title[256];
  std::snprintf(title, sizeof title, "%s [%s] seed %u: %s, t=%.1f s, %d replans, %d collisions, min clearance %.2f m",
                r.scenario.c_str(), variant.c_str(), r.seed, r.end_reason.c_str(), ov.window_end_s, r.replans,
                r.collision_episodes, std::min(r.min_clearance_agents_m, r.min_clearance_static_m));
  ov.title = title;
  sim::write_png(sim::draw_top_down(world, ov), path);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Planner closed-loop benchmark: paper Table II and mixed scenarios, with an ablation"};
  std::string config_path = std::string(KESTREL_SOURCE_DIR) + "/config/planner.yaml";
  std::string out_dir = "planner_bench";
  std::vector<std::string> scenarios = {"paper_table2_n20_v1", "paper_table2_n20_v2", "paper_table2_n50_v1",
                                        "crossing", "corridor_person"};
  std::vector<std::string> sets;
  int runs = 20;
  uint32_t seed_base = 1;
  std::string pictures = "first";
  bool ablation = true;
  double z_min = 0.5, z_max = 2.0;
  bench::LoopOptions opt;
  app.add_option("--config", config_path, "planner parameters (config/planner.yaml)");
  app.add_option("--set", sets, "override a parameter: key=value (repeatable)");
  app.add_option("--out", out_dir, "output directory for results.json, results.md, pictures/");
  app.add_option("--scenarios", scenarios, "scenario names")->delimiter(',');
  app.add_option("--runs", runs, "runs (seeds) per configuration")->check(CLI::PositiveNumber);
  app.add_option("--seed-base", seed_base, "first seed");
  app.add_option("--pictures", pictures, "top-down pictures: first (one per configuration), all, none")
      ->check(CLI::IsMember({"first", "all", "none"}));
  app.add_flag("!--no-ablation", ablation, "skip the variant without dynamic terms");
  app.add_option("--min-altitude", z_min, "flight band floor, m");
  app.add_option("--max-altitude", z_max, "flight band ceiling, m (2.0: no flying over the 1.8 m agents)");
  app.add_option("--inflation-margin", opt.inflation_margin_m, "added to the vehicle radius for inflation, m");
  app.add_option("--agents-head-start", opt.agents_head_start_s,
                 "the agents' clock when the goal is set, s (kestrel-sim starts them at OFFBOARD, ~1.6 s before "
                 "the mission's goal: 1.6 flies what the system benchmark flies)")
      ->check(CLI::Range(0.0, 60.0));
  app.add_option("--hold", opt.hold_s,
                 "> 0: hold the start this long instead of flying to the goal (the hover dodge), s; success = no "
                 "collision")
      ->check(CLI::Range(0.0, 600.0));
  app.add_flag("--verbose", opt.verbose, "print every failed replan and emergency stop");
  std::string tracker = "quadrotor";
  app.add_option("--tracker", tracker, "the vehicle: quadrotor (sim dynamics + PX4-like controller) or perfect")
      ->check(CLI::IsMember({"quadrotor", "perfect"}));
  CLI11_PARSE(app, argc, argv);

  try {
    opt.tracker = tracker == "perfect" ? bench::LoopOptions::Tracker::kPerfect : bench::LoopOptions::Tracker::kQuadrotor;
    Config cfg = Config::from_file(config_path);
    for (const std::string& s : sets) cfg.apply_override(s);
    const planning::PlannerParameters base = planning::load_planner_parameters(cfg);
    cfg.finish();
    std::filesystem::create_directories(out_dir + "/pictures");

    const std::string load_before = load_average();
    std::vector<bench::ConfigurationResult> results;
    const std::vector<std::string> variants = ablation ? std::vector<std::string>{"full", "no_dynamic_terms"}
                                                       : std::vector<std::string>{"full"};
    for (const std::string& name : scenarios) {
      for (const std::string& variant : variants) {
        bench::ConfigurationResult cr;
        cr.scenario = name;
        cr.variant = variant;
        const auto t0 = std::chrono::steady_clock::now();
        for (int i = 0; i < runs; ++i) {
          const sim::World world = sim::load_world(name, seed_base + static_cast<uint32_t>(i));
          planning::PlannerParameters p = for_scenario(base, world, z_min, z_max, cfg.get<double>("map.bounds_margin_m"));
          if (variant == "no_dynamic_terms") {
            p.planner.search.check_dynamic = false;
            p.planner.optimizer.use_dynamic_cost = false;
          }
          bench::LoopOptions o = opt;
          o.vehicle_radius_m = world.vehicle().radius_m;
          const bool picture = pictures == "all" || (pictures == "first" && i == 0);
          o.keep_plans = picture;
          bench::LoopResult r = bench::run_closed_loop(world, p, o);
          if (picture)
            draw(world, r, variant, opt.agents_head_start_s,
                 out_dir + "/pictures/" + name + "_" + variant + "_seed" + std::to_string(world.seed()) + ".png");
          std::printf("%-22s %-17s seed %3u: %-14s t=%5.1f s l=%5.1f m v=%4.2f m/s coll=%d clr=%5.2f m replans=%d "
                      "fail=%d estop=%d track=%.2f m\n",
                      name.c_str(), variant.c_str(), world.seed(), r.end_reason.substr(0, 14).c_str(), r.t_arrive_s,
                      r.l_traj_m, r.v_mean_mps, r.collision_episodes,
                      std::min(r.min_clearance_agents_m, r.min_clearance_static_m), r.replans, r.failures,
                      r.emergency_stops, r.max_tracking_error_m);
          std::fflush(stdout);
          r.flown.clear();
          r.flown_t.clear();
          r.plans.clear();
          cr.runs.push_back(std::move(r));
        }
        std::printf("  (%.1f s wall)\n",
                    std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
        results.push_back(std::move(cr));
      }
    }
    bench::ReportContext ctx;
    ctx.config_path = config_path;
    ctx.tracker = tracker == "perfect"
                      ? "perfect tracker (the vehicle is the published B-spline)"
                      : "kestrel_sim_vehicle quadrotor (thrust/attitude lags, drag) flown by its PX4-like position "
                        "controller from p/v/a/yaw setpoints sampled from the published B-splines at 100 Hz, physics "
                        "at 200 Hz";
    ctx.min_altitude_m = z_min;
    ctx.max_altitude_m = z_max;
    ctx.inflation_m = 0.2 + opt.inflation_margin_m;
    ctx.load_average = load_before + " / " + load_average() + " on " + std::to_string(std::thread::hardware_concurrency()) + " cores";  // the scenarios' vehicle radius (0.2 m) + margin
    std::ostringstream notes;
    notes << "Planner steps at " << opt.step_hz << " Hz with the true agent ellipsoids and velocities (constant-"
          << "velocity prediction) and a 10x10x4 m grid at 0.1 m rasterised from the true static world; timings "
          << "are per replan attempt, single-threaded: wall clock (the planner's own timers) and the thread's CPU "
          << "time for the whole planner step; the no_dynamic_terms variant keeps the final check.";
    if (opt.hold_s > 0)
      notes << " Every flight holds its start for " << opt.hold_s << " s (--hold) instead of flying to the goal.";
    if (opt.agents_head_start_s > 0)
      notes << " The agents' clock reads " << opt.agents_head_start_s << " s when the goal is set (--agents-head-start, "
            << "as in the system benchmark, where they start at OFFBOARD and the goal follows the climb).";
    ctx.notes = notes.str();
    std::ofstream(out_dir + "/results.json") << bench::to_json(results, ctx);
    std::ofstream(out_dir + "/results.md") << bench::to_markdown(results, ctx);
    std::printf("wrote %s/results.json, %s/results.md\n", out_dir.c_str(), out_dir.c_str());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "kestrel-bench-planner: %s\n", e.what());
    return 1;
  }
  return 0;
}
