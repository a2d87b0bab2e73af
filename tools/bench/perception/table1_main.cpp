// Table I of the paper, reproduced in-process: perception on kestrel_sim frames (depth noise
// on, the vehicle flying a scripted path through the world) scored against the simulator's
// exact agent truth, for Kestrel's perception and, on the same frames, the paper's comparison
// baseline (every cluster an ellipsoid, no classification, association to the previous frame).
//
//   bench_perception_table1 [--scenario paper_table1] [--seeds 1,2,3] [--out report/perception]
//
// Writes <out>/table1.json and <out>/table1.md. How a track is matched to an agent and which
// agent-frames count is defined in mot_eval.hpp and printed into the Markdown.

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>

#include <CLI/CLI.hpp>

#include "kestrel/common/stats.hpp"
#include "kestrel/perception/perception.hpp"
#include "kestrel/evaluation/mot_eval.hpp"
#include "sim_flight_run.hpp"
#include "table1_report.hpp"

using namespace kestrel;
using namespace kestrel::perception;
using namespace kestrel::perception::bench;

namespace {

struct Options {
  std::string scenario = "paper_table1";
  std::vector<std::uint32_t> seeds = {1, 2, 3};
  std::string out = "report/perception";
  std::string config = std::string(KESTREL_SOURCE_DIR) + "/config/perception.yaml";
  std::string camera_config = std::string(KESTREL_SOURCE_DIR) + "/config/sim_camera.yaml";
  std::vector<std::string> overrides;
  FlightOptions flight;
  double gate_m = 0.6;              // matching distance, obstacle centre to true agent centre
  int visible_min_points = 100;     // raw points (pixel stride 2: ~400 pixels) on an agent to be visible
  double visible_min_fraction = 0.3;  // and this share of the points its whole silhouette would give
  double visible_margin_m = 0.1;    // a point within this of an agent's surface is on it
  double grace_s = 0.7;             // visible (and moving) this long before a tracker must report it (t_h + delta + 0.1)
  double moving_speed_mps = 0.2;    // an agent faster than this (v_d) is moving
  double visibility_gap_s = 1.0;    // unseen longer than this (t_d) and its visibility starts over
  double agent_cluster_share = 0.5; // a cluster with this share of its points on agents is an agent's
  int max_frames = 0;               // 0: the whole flight
  std::string trace;                // CSV of every scored agent-frame and false positive (ours)
  bool no_baseline = false;         // skip the baseline (for quick parameter studies)
  std::vector<std::uint32_t> dump_tracks;  // print every frame of these track ids (ours) to stderr
};

// Which true agents are visible and eligible, from the points the camera really returned.
class Visibility {
 public:
  explicit Visibility(const Options& o) : o_(o) {}

  // The points the camera returned on each agent, against what its whole silhouette (nothing in
  // front, no image border) would give at this distance: an agent is visible when enough of it
  // is seen to say where its body is, not when a sliver shows at the border.
  std::vector<evaluation::TruthAgent> update(double t, const std::vector<sim::AgentState>& agents,
                                       const std::vector<Eigen::Vector3f>& raw_points,
                                       const Eigen::Isometry3d& T_world_camera, const PinholeCamera& camera,
                                       int pixel_stride, double ground_cut_z) {
    std::vector<evaluation::TruthAgent> out(agents.size());
    const Eigen::Isometry3d T_camera_world = T_world_camera.inverse();
    for (std::size_t i = 0; i < agents.size(); ++i) {
      const sim::AgentState& a = agents[i];
      const Eigen::Vector3f lo = (a.position - a.semi_axes).cast<float>() - Eigen::Vector3f::Constant(o_.visible_margin_m);
      const Eigen::Vector3f hi = (a.position + a.semi_axes).cast<float>() + Eigen::Vector3f::Constant(o_.visible_margin_m);
      int on = 0;
      for (const Eigen::Vector3f& p : raw_points) {
        if ((p.array() < lo.array()).any() || (p.array() > hi.array()).any()) continue;
        if (a.signed_distance(p.cast<double>()) <= o_.visible_margin_m) ++on;
      }
      const double z = (T_camera_world * a.position).z();
      double expected = 1e12;
      if (z > 0.3) {
        const double width_px = camera.fx * 2.0 * a.semi_axes.x() / z;
        const double bottom = std::max(a.position.z() - a.semi_axes.z(), ground_cut_z);
        const double height_px = camera.fy * std::max(0.0, a.position.z() + a.semi_axes.z() - bottom) / z;
        const double area = (a.shape == sim::AgentShape::kCylinder ? 1.0 : M_PI / 4.0) * width_px * height_px;
        expected = area / (pixel_stride * pixel_stride);
      }
      State& s = state_[i];
      const bool visible = on >= o_.visible_min_points && on >= o_.visible_min_fraction * expected;
      if (visible) {
        if (!s.ever || t - s.last_visible > o_.visibility_gap_s) {
          s.since = t;
          s.moving_s = 0.0;
        } else if (a.velocity.norm() > o_.moving_speed_mps) {
          s.moving_s += t - s.last_visible;
        }
        s.ever = true;
        s.last_visible = t;
      }
      out[i].id = static_cast<std::uint32_t>(i);
      out[i].position = a.position;
      out[i].velocity = a.velocity;
      out[i].visible = visible;
      // Eligible: seen for the grace period, and seen moving for as long in this sighting (an
      // agent seen only standing is static to any observer).
      out[i].eligible = visible && t - s.since >= o_.grace_s - 1e-9 && s.moving_s >= o_.grace_s - 1e-9;
    }
    return out;
  }

 private:
  struct State {
    bool ever = false;
    double since = 0.0, last_visible = 0.0, moving_s = 0.0;
  };
  const Options& o_;
  std::map<std::size_t, State> state_;
};

// Static clusters of a frame (most of their points on no agent) and how many were called
// dynamic: by their track's class, or every one when every cluster is an obstacle.
std::pair<std::uint64_t, std::uint64_t> static_clusters(const Perception& p, const std::vector<sim::AgentState>& agents,
                                                        bool every_cluster_is_an_obstacle, const Options& o) {
  std::map<std::uint32_t, PointClass> class_of;
  for (const Track& t : p.tracks()) class_of[t.id] = t.classification.current();
  std::uint64_t n = 0, dynamic = 0;
  for (const ClusterInfo& c : p.clusters()) {
    std::size_t on_agents = 0;
    for (std::uint32_t i : c.members) {
      const Eigen::Vector3d q = p.filtered_points()[i].cast<double>();
      for (const sim::AgentState& a : agents) {
        if (((q - a.position).cwiseAbs() - a.semi_axes).maxCoeff() > 0.2) continue;
        if (a.signed_distance(q) <= 0.15) {
          ++on_agents;
          break;
        }
      }
    }
    if (on_agents >= o.agent_cluster_share * c.members.size()) continue;
    ++n;
    if (every_cluster_is_an_obstacle || class_of[c.track_id] == PointClass::kDynamic) ++dynamic;
  }
  return {n, dynamic};
}

// The published obstacles a cluster confirmed this frame; with_lost: also those coasting on
// their filter (lost), which the planner gets too.
std::vector<evaluation::Hypothesis> hypotheses(const Perception& p, bool with_lost = false,
                                         std::vector<const Obstacle*>* sources = nullptr) {
  std::vector<evaluation::Hypothesis> out;
  for (const Obstacle& o : p.obstacles().obstacles) {
    if (o.lost && !with_lost) continue;
    out.push_back({o.id, o.position, o.velocity});
    if (sources != nullptr) sources->push_back(&o);
  }
  return out;
}

std::string fmt(const char* f, double v) {
  char b[64];
  std::snprintf(b, sizeof b, f, v);
  return b;
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  CLI::App app{"Table I: dynamic perception against the simulator's ground truth"};
  app.add_option("--scenario", o.scenario, "scenario name or file");
  app.add_option("--seeds", o.seeds, "world/noise seeds, one flight each")->delimiter(',');
  app.add_option("--out", o.out, "output directory (table1.json, table1.md)");
  app.add_option("--config", o.config, "perception parameters");
  app.add_option("--camera-config", o.camera_config, "simulated camera parameters (\"\" for defaults)");
  app.add_option("--set", o.overrides, "perception parameter override key=value (repeatable)");
  app.add_option("--speed", o.flight.speed_mps, "vehicle speed along the path, m/s");
  app.add_option("--gate", o.gate_m, "matching gate, m");
  app.add_option("--visible-fraction", o.visible_min_fraction, "share of its silhouette an agent must show to count");
  app.add_option("--max-frames", o.max_frames, "stop each flight after this many frames (0: all)");
  app.add_option("--trace", o.trace, "write a CSV of every scored agent-frame and false positive of ours");
  app.add_flag("--no-baseline", o.no_baseline, "skip the baseline (quick parameter studies)");
  app.add_option("--dump-track", o.dump_tracks, "print every frame of these track ids to stderr")->delimiter(',');
  CLI11_PARSE(app, argc, argv);

  kestrel::Config file = kestrel::Config::from_file(o.config);
  for (const std::string& kv : o.overrides) file.apply_override(kv);
  const PerceptionConfig base_config = load_perception_config(file);
  file.finish();
  std::ifstream camera_probe(o.camera_config);
  if (!camera_probe) o.camera_config.clear();

  evaluation::MotEvaluator ours_eval(o.gate_m), base_eval(o.gate_m), ours_with_lost(o.gate_m), paper_eval(o.gate_m);
  std::ofstream trace;
  if (!o.trace.empty()) {
    trace.open(o.trace);
    trace << "seed,t,kind,agent,track,visible,eligible,err_pos,err_vel,ax,ay,avx,avy,hx,hy,hvx,hvy,lost,points,class,nc_dist,nc_track,nc_class,nc_votes,nc_voters,nc_size,nc_track_age,nc_outside,nc_occluded,nc_self\n";
  }
  Table1Results results;
  std::vector<double> total_wall, total_cpu;
  std::map<std::string, std::uint64_t> counters;
  std::uint64_t frames = 0;
  double flight_length = 0.0, flight_time = 0.0;
  std::size_t agent_count = 0;

  for (std::uint32_t seed : o.seeds) {
    SimFlightRun run(o.scenario, seed, o.flight, o.camera_config);
    PerceptionConfig config = base_config;
    config.T_body_camera = run.camera_config().T_body_camera;  // the camera the simulator renders
    Perception ours(config), base(baseline_of(config));
    // Kestrel with the paper's §V vote thresholds, to show what they do with per-voxel votes.
    PerceptionConfig paper_config = config;
    paper_config.classify.votes_abs = 100;
    paper_config.classify.votes_rel = 0.8;
    Perception paper(paper_config);
    evaluation::MotEvaluator seed_ours(o.gate_m), seed_base(o.gate_m);
    Visibility visibility(o);
    const PinholeCamera& intrinsics = run.camera_config().intrinsics;
    const int n = o.max_frames > 0 ? std::min(o.max_frames, run.frame_count()) : run.frame_count();
    agent_count = run.world().agent_count();
    flight_length += run.flight().length_m();
    flight_time += run.flight().duration_s();
    for (int k = 0; k < n; ++k) {
      const double t = run.stamp(k);
      for (const StampedPose& p : run.odometry_until(t + 0.02)) {
        ours.add_odometry(p);
        base.add_odometry(p);
        paper.add_odometry(p);
      }
      const DepthImageView view = run.render(k);
      const FrameStatus s_ours = ours.process(view, intrinsics);
      const FrameStatus s_base = o.no_baseline ? FrameStatus::kOk : base.process(view, intrinsics);
      const FrameStatus s_paper = o.no_baseline ? FrameStatus::kOk : paper.process(view, intrinsics);
      if (s_ours != FrameStatus::kOk || s_base != FrameStatus::kOk || s_paper != FrameStatus::kOk) continue;
      ++frames;
      total_wall.push_back(ours.health().last.total_ms);
      total_cpu.push_back(ours.health().last_cpu.total_ms);
      const std::vector<sim::AgentState> agents = run.world().agent_states(t);
      for (const ClusterInfo& c : ours.clusters()) {
        if (std::find(o.dump_tracks.begin(), o.dump_tracks.end(), c.track_id) == o.dump_tracks.end()) continue;
        const ClusterMeasurement& m = c.measurement;
        double nearest = 1e9;
        for (const sim::AgentState& a : agents) nearest = std::min(nearest, (a.position - m.center).head<2>().norm());
        const Track* tr = nullptr;
        for (const Track& x : ours.tracks()) if (x.id == c.track_id) tr = &x;
        std::fprintf(stderr,
                     "t %.3f track %u pts %u c (%.2f %.2f %.2f) r %.2f z [%.2f %.2f] blk L%d R%d T%d B%d gnd %d votes %u/%u "
                     "occ %u out %u vote %d class %d agent_d %.2f track_size (%.2f %.2f) v (%.2f %.2f) v_sigma %.2f\n",
                     t, c.track_id, m.point_count, m.center.x(), m.center.y(), m.center.z(), m.radius_seen, m.z_bottom,
                     m.z_top, m.blocked_left, m.blocked_right, m.blocked_top, m.blocked_bottom, m.grounded,
                     c.votes.dynamic_votes, c.votes.voters, c.votes.occluded, c.votes.outside_fov, static_cast<int>(c.vote),
                     tr ? static_cast<int>(tr->classification.current()) : -1, nearest, tr ? tr->size.size().x() : 0.0,
                     tr ? tr->size.size().y() : 0.0, tr ? tr->filter.velocity().x() : 0.0, tr ? tr->filter.velocity().y() : 0.0,
                     tr ? std::sqrt(tr->filter.velocity_covariance().diagonal().maxCoeff()) : 0.0);
      }
      const auto truth = visibility.update(t, agents, ours.raw_points(), ours.T_world_camera(), intrinsics,
                                           config.projection.pixel_stride,
                                           config.projection.floor_z_m + config.projection.ground_cut_m);
      evaluation::FrameMatch match;
      std::vector<const Obstacle*> sources;
      const auto hyps = hypotheses(ours, false, &sources);
      ours_eval.add_frame(truth, hyps);
      ours_with_lost.add_frame(truth, hypotheses(ours, true));
      seed_ours.add_frame(truth, hyps, &match);
      if (trace.is_open()) {
        auto row = [&](const char* kind, int a, int h) {
          trace << seed << "," << t << "," << kind << "," << a << "," << (h >= 0 ? hyps[h].track_id : 0) << ",";
          if (a >= 0) trace << truth[a].visible << "," << truth[a].eligible << ","; else trace << ",,";
          if (a >= 0 && h >= 0) {
            trace << (hyps[h].position - truth[a].position).norm() << "," << (hyps[h].velocity - truth[a].velocity).norm() << ",";
          } else {
            trace << ",,";
          }
          if (a >= 0) trace << truth[a].position.x() << "," << truth[a].position.y() << "," << truth[a].velocity.x() << "," << truth[a].velocity.y() << ",";
          else trace << ",,,,";
          if (h >= 0) {
            trace << hyps[h].position.x() << "," << hyps[h].position.y() << "," << hyps[h].velocity.x() << "," << hyps[h].velocity.y()
                  << "," << sources[h]->lost << "," << sources[h]->point_count << "," << static_cast<int>(sources[h]->classification);
          } else {
            trace << ",,,,,,";
          }
          // The cluster nearest the agent, and what became of it.
          if (a >= 0) {
            const ClusterInfo* best = nullptr;
            double best_d = 1e9;
            for (const ClusterInfo& c : ours.clusters()) {
              const double d = (c.measurement.center - truth[a].position).head<2>().norm();
              if (d < best_d) {
                best_d = d;
                best = &c;
              }
            }
            if (best != nullptr) {
              int cls = -1;
              double age = -1;
              for (const Track& tr : ours.tracks()) {
                if (tr.id == best->track_id) {
                  cls = static_cast<int>(tr.classification.current());
                  age = t - tr.first_seen_s;
                }
              }
              trace << "," << best_d << "," << best->track_id << "," << cls << "," << best->votes.dynamic_votes << ","
                    << best->votes.voters << "," << best->members.size() << "," << age << "," << best->votes.outside_fov
                    << "," << best->votes.occluded << "," << best->votes.self_occluded;
            } else {
              trace << ",,,,,,,,,,";
            }
          } else {
            trace << ",,,,,,,,,,";
          }
          trace << "\n";
        };
        for (std::size_t a = 0; a < truth.size(); ++a) {
          if (!truth[a].visible) continue;
          const int h = match.hypothesis_of_agent[a];
          row(h < 0 ? (truth[a].eligible ? "FN" : "miss_grace") : (match.switched[a] ? "TP_switch" : "TP"), static_cast<int>(a), h);
        }
        for (std::size_t h = 0; h < hyps.size(); ++h) {
          if (match.hypothesis_kind[h] == evaluation::FrameMatch::Kind::kFalsePositive) row("FP", -1, static_cast<int>(h));
        }
      }
      if (!o.no_baseline) {
        for (evaluation::MotEvaluator* e : {&base_eval, &seed_base}) e->add_frame(truth, hypotheses(base));
        paper_eval.add_frame(truth, hypotheses(paper));
      }
      const auto so = static_clusters(ours, agents, false, o);
      for (evaluation::MotEvaluator* e : {&ours_eval, &seed_ours}) e->add_static_clusters(so.first, so.second);
      if (!o.no_baseline) {
        const auto sb = static_clusters(base, agents, true, o);
        for (evaluation::MotEvaluator* e : {&base_eval, &seed_base}) e->add_static_clusters(sb.first, sb.second);
        const auto sp = static_clusters(paper, agents, false, o);
        paper_eval.add_static_clusters(sp.first, sp.second);
      }
    }
    for (const auto& [name, value] : ours.health().counters()) counters[name] += value;
    results.per_seed.push_back({seed, run.flight().length_m(), seed_ours.summary(), seed_base.summary()});
    const auto so = seed_ours.summary();
    std::cerr << "seed " << seed << ": " << n << " frames, pos " << so.position_error_mean_m << " m, vel "
              << so.velocity_error_mean_mps << " m/s, MOTA " << so.mota << ", recall " << so.recall
              << ", false dynamic " << so.false_dynamic_share << ", IDSW " << so.id_switches << "\n";
  }

  const evaluation::MotSummary ours = ours_eval.summary(), base = base_eval.summary();
  const evaluation::MotSummary coasting = ours_with_lost.summary(), paper_thresholds = paper_eval.summary();
  results.ours = ours;
  results.baseline = base;
  results.ours_with_lost_tracks = coasting;
  results.ours_with_paper_vote_thresholds = paper_thresholds;
  Table1Setup& setup = results.setup;
  setup.scenario = o.scenario;
  setup.config = o.config;
  setup.agents = agent_count;
  setup.frames = frames;
  setup.flight_length_m = flight_length;
  setup.flight_time_s = flight_time;
  setup.speed_mps = o.flight.speed_mps;
  setup.gate_m = o.gate_m;
  setup.visible_min_points = o.visible_min_points;
  setup.visible_min_fraction = o.visible_min_fraction;
  setup.grace_s = o.grace_s;
  results.total_wall_ms = summarize(total_wall);
  results.total_cpu_ms = summarize(total_cpu);
  results.counters = counters;
  std::filesystem::create_directories(o.out);
  std::ofstream(o.out + "/table1.json") << to_json(results);

  std::ostringstream md;
  md << "| | error_pos (m) | error_vel (m/s) | MOTA | recall | false-dynamic | ID switches |\n"
     << "|---|---|---|---|---|---|---|\n"
     << "| paper, ours (simulation) | 0.11 | 0.19 | | | | |\n"
     << "| paper, baseline [Lin et al.] | 0.14 | 0.36 | | | | |\n"
     << "| **Kestrel** | **" << fmt("%.3f", ours.position_error_mean_m) << "** | **"
     << fmt("%.3f", ours.velocity_error_mean_mps) << "** | **" << fmt("%.1f %%", 100 * ours.mota) << "** | **"
     << fmt("%.3f", ours.recall) << "** | **" << fmt("%.2f %%", 100 * ours.false_dynamic_share) << "** | **"
     << ours.id_switches << "** |\n"
     << "| Kestrel with the paper's l_abs 100 / l_rel 0.8 | " << fmt("%.3f", paper_thresholds.position_error_mean_m) << " | "
     << fmt("%.3f", paper_thresholds.velocity_error_mean_mps) << " | " << fmt("%.1f %%", 100 * paper_thresholds.mota)
     << " | " << fmt("%.3f", paper_thresholds.recall) << " | " << fmt("%.2f %%", 100 * paper_thresholds.false_dynamic_share)
     << " | " << paper_thresholds.id_switches << " |\n"
     << "| baseline, same frames | " << fmt("%.3f", base.position_error_mean_m) << " | "
     << fmt("%.3f", base.velocity_error_mean_mps) << " | " << fmt("%.1f %%", 100 * base.mota) << " | "
     << fmt("%.3f", base.recall) << " | " << fmt("%.2f %%", 100 * base.false_dynamic_share) << " | "
     << base.id_switches << " |\n"
     << "| target | <= 0.08 | <= 0.15 | >= 90 % | >= 0.95 | <= 1 % | |\n\n"
     << o.scenario << ", seeds";
  for (std::uint32_t s : o.seeds) md << " " << s;
  md << ": " << frames << " frames (" << fmt("%.0f", flight_time) << " s of flight, " << fmt("%.0f", flight_length)
     << " m), " << agent_count << " agents per world. Ours: GT " << ours.gt << " agent-frames, TP " << ours.tp
     << ", FN " << ours.fn << ", FP " << ours.fp << "; precision " << fmt("%.3f", ours.precision)
     << ", recall over all visible agent-frames " << fmt("%.3f", ours.recall_all_visible) << "; errors median / p90 "
     << fmt("%.3f", ours.position_error_median_m) << " / " << fmt("%.3f", ours.position_error_p90_m) << " m, "
     << fmt("%.3f", ours.velocity_error_median_mps) << " / " << fmt("%.3f", ours.velocity_error_p90_mps)
     << " m/s. Counting also the lost (coasting) obstacles as hypotheses: MOTA " << fmt("%.1f %%", 100 * coasting.mota)
     << ", FP " << coasting.fp << ", recall " << fmt("%.3f", coasting.recall) << ". Baseline: FP " << base.fp
     << " (every static cluster is an obstacle to it).\n";
  std::ofstream(o.out + "/table1.md") << md.str();
  std::cout << md.str();
  return 0;
}
