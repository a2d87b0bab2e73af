#include "mission_process.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include <spdlog/spdlog.h>

#include "kestrel/mission/mission_msgs.hpp"
#include "kestrel/runtime/convert.hpp"
#include "kestrel/sim/top_down_plot.hpp"
#include "kestrel/sim/truth.hpp"

namespace kestrel::evaluation {

namespace fs = std::filesystem;
using runtime::from_msg;
using runtime::to_seconds;
namespace PS = kestrel_msgs::msg::PlannerStatus_Constants;

namespace {

const char* planner_state(uint8_t s) {
  switch (s) {
    case PS::WAITING_FOR_GOAL: return "WAITING";
    case PS::PLANNING: return "PLANNING";
    case PS::EXECUTING: return "EXECUTING";
    case PS::EMERGENCY_STOP: return "EMERGENCY_STOP";
    case PS::GOAL_REACHED: return "GOAL_REACHED";
    case PS::FAILED: return "FAILED";
  }
  return "?";
}

// The rate a component's health reports for one of its topics (0 if absent).
double topic_rate(const kestrel_msgs::msg::Health& h, const std::string& topic, bool publish) {
  for (const auto& t : h.topics()) {
    if (t.topic() == topic && (t.direction() == kestrel_msgs::msg::TopicStat_Constants::PUBLISH) == publish) {
      return t.rate_hz();
    }
  }
  return 0.0;
}

// The topic that best says a component is doing its job, for the status line.
const char* main_topic(const std::string& component) {
  if (component == "sim") return "camera/depth/image_rect_raw";
  if (component == "perception") return "perception/obstacles";
  if (component == "map") return "map/local";
  if (component == "planner") return "planner/status";
  if (component == "fc_bridge") return "vehicle/setpoint";
  return "system/health";
}

}  // namespace

// One entry per key, in the file's order: a table.
void declare_parameters(ParameterDeclarations& d, MissionParams& p) {
  d.title("kestrel-mission: flies the simulator's scenario through the stack and judges it by ground truth",
          {"(components/evaluation/README.md)."});
  d.words("required_components", &p.required_components, "health keys that must be alive throughout");
  d.number("startup_timeout_s", &p.startup_timeout_s, {1.0, 600.0}, "s",
           "for every component, the flight-controller link and sim/truth");
  d.number("takeoff_altitude_m", &p.takeoff_altitude_m, {0.0, 50.0}, "m", "0: the scenario's start altitude");
  d.number("takeoff_timeout_s", &p.sequencer.takeoff_timeout_s, {1.0, 600.0}, "s", "from TAKEOFF to airborne");
  d.number("goal_timeout_s", &p.goal_timeout_s, {1.0, 3600.0}, "s", "from the goal being sent to sim/truth goal_reached");
  d.number("land_timeout_s", &p.sequencer.land_timeout_s, {1.0, 600.0}, "s", "from LAND to landed and disarmed");
  d.number("command_timeout_s", &p.sequencer.command_timeout_s, {0.5, 120.0}, "s",
           "a command without a final answer after this has failed");
  d.number("health_timeout_s", &p.health_timeout_s, {1.5, 60.0}, "s",
           "a required component silent this long aborts the flight");
  d.number("perception_gate_m", &p.perception_gate_m, {0.1, 5.0}, "m",
           "a dynamic obstacle matches a true agent within this distance");
  d.number("hover_s", &p.hover_s, {0.0, 3600.0}, "s",
           "> 0: hold where the climb ended this long instead of flying to the goal (the dodge test); success is then "
           "zero collisions");
  d.flag("end_at_first_collision", &p.end_at_first_collision,
         "true: the first collision ends the flight there (outcome 'collided …', then LAND), as it would end a real "
         "one; success is judged the same, but collisions then counts only that first contact "
         "(kestrel-bench-system --end-at-first-collision sets it for the dense worlds)");
  d.text("report_dir", &p.report_dir, "report/<scenario>_seed<N>/{report.md, report.json, flight.png}; --report-dir overrides");
}

ParameterDocs mission_parameter_docs() { return declared_docs<MissionParams>("mission", declare_parameters); }

namespace {

MissionParams load_params(const Config& c, const std::string& report_dir_flag) {
  MissionParams p = load_declared<MissionParams>(c, declare_parameters);
  if (!report_dir_flag.empty()) p.report_dir = report_dir_flag;
  return p;
}

}  // namespace

MissionProcess::MissionProcess(runtime::Node& node, const Config& config, const std::string& report_dir_flag)
    : node_(node),
      params_(load_params(config, report_dir_flag)),
      sequencer_(params_.sequencer),
      watch_(params_.required_components, params_.health_timeout_s),
      perception_(params_.perception_gate_m),
      command_pub_(node, topics::vehicle_command),
      goal_pub_(node, topics::planner_goal),
      ack_sub_(node, topics::vehicle_command_ack,
               [this](const kestrel_msgs::msg::VehicleCommandAck& a) { ack_ = mission::from_msg(a); }),
      truth_sub_(node, topics::sim_truth, [this](const kestrel_msgs::msg::SimTruth& t) { on_truth(t); }),
      vehicle_sub_(node, topics::vehicle_status,
                   [this](const kestrel_msgs::msg::VehicleStatus& s) { vehicle_ = mission::from_msg(s); }),
      odometry_sub_(node, topics::odometry, [this](const nav_msgs::msg::Odometry& o) { odometry_ = mission::from_msg(o); }),
      planner_sub_(node, topics::planner_status, [this](const kestrel_msgs::msg::PlannerStatus& s) { on_status(s); }),
      obstacles_sub_(node, topics::perception_obstacles,
                     runtime::Subscriber<kestrel_msgs::msg::ObstacleArray>::Callback(
                         [this](const kestrel_msgs::msg::ObstacleArray& o, const runtime::SampleMeta& m) {
                           on_obstacles(o, m);
                         })),
      trajectory_sub_(node, topics::planner_trajectory,
                      runtime::Subscriber<kestrel_msgs::msg::BsplineTrajectory>::Callback(
                          [this](const kestrel_msgs::msg::BsplineTrajectory& t, const runtime::SampleMeta& m) {
                            on_trajectory(t, m);
                          })),
      health_sub_(node, topics::health, [this](const kestrel_msgs::msg::Health& h) { on_health(h); }) {
  started_s_ = now();
  node.every(std::chrono::milliseconds(50), [this] { tick(); });
  node.every(std::chrono::seconds(1), [this] { status_line(); });
  spdlog::info("waiting for {} components, the flight controller link and sim/truth",
               params_.required_components.size());
}

double MissionProcess::now() const { return 1e-9 * static_cast<double>(runtime::now_ns()); }

void MissionProcess::on_truth(const kestrel_msgs::msg::SimTruth& t) {
  if (!world_) {
    try {
      world_ = std::make_unique<sim::World>(sim::load_world(t.scenario(), t.seed()));
    } catch (const std::exception& e) {
      finish(std::string("aborted: cannot load the simulator's world: ") + e.what());
      return;
    }
  }
  const bool collision_began = truth_ && t.collisions() > truth_->collisions();
  truth_ = t;
  truth_offset_s_ = to_seconds(t.header().stamp()) - t.sim_time_s();
  if (t.agents_moving()) agents_offset_s_ = t.sim_time_s() - t.agents_time_s();
  TruthPoint p;
  p.t_s = t.sim_time_s();
  p.position_m = from_msg(t.vehicle_pose().position());
  p.velocity_mps = from_msg(t.vehicle_velocity());
  p.clearance_m = t.clearance_m();
  p.collisions = t.collisions();
  p.goal_reached = t.goal_reached();
  record_.add(p);
  if (collision_began && record_.flying() && !first_collision_) note_first_collision(t);
}

void MissionProcess::note_first_collision(const kestrel_msgs::msg::SimTruth& t) {
  CollisionContext c;
  c.t_s = t.sim_time_s() - record_.flight_start_s();
  c.position_m = from_msg(t.vehicle_pose().position());
  c.speed_mps = from_msg(t.vehicle_velocity()).norm();
  // What it hit, judged as the simulator judges it (sim/truth says only that it did).
  const sim::SphereClearance sc = sim::sphere_clearance(*world_, c.position_m, t.agents_time_s(), t.vehicle_radius_m());
  c.with = sc.static_m <= sc.agents_m ? "static obstacle " + std::to_string(sc.static_index)
                                      : "agent " + std::to_string(sc.agent_index);
  c.planner_state = planner_ ? planner_state(planner_->state()) : "-";
  c.planner_last_failure = planner_ ? planner_->last_failure() : "";
  c.since_emergency_stop_s = emergency_stop_since_s_ ? t.sim_time_s() - *emergency_stop_since_s_ : -1.0;
  spdlog::warn("first collision: {}", describe(c));
  first_collision_ = c;
}

void MissionProcess::on_obstacles(const kestrel_msgs::msg::ObstacleArray& o, const runtime::SampleMeta& meta) {
  depth_to_obstacles_ms_.push_back(1e-6 * static_cast<double>(meta.reception_stamp_ns - runtime::to_ns(o.header().stamp())));
  if (!world_ || !record_.flying()) return;
  const double t = to_seconds(o.header().stamp()) - truth_offset_s_;
  std::vector<ObservedObstacle> seen;
  for (const auto& ob : o.obstacles()) {
    ObservedObstacle s;
    s.position_m = from_msg(ob.position());
    s.velocity_mps = from_msg(ob.velocity());
    s.dynamic = ob.classification() == kestrel_msgs::msg::Obstacle_Constants::CLASS_DYNAMIC && ob.class_final() && !ob.lost();
    seen.push_back(s);
    if (s.dynamic && t - last_ellipse_s_ >= 1.0) {
      seen_obstacles_.push_back({s.position_m.head<2>(), from_msg(ob.semi_axes()).head<2>()});
    }
  }
  if (t - last_ellipse_s_ >= 1.0) last_ellipse_s_ = t;
  // The agents' own clock (they stand still until the simulator starts it).
  const double t_agents = agents_offset_s_ ? t - *agents_offset_s_ : 0.0;
  const bool moving = agents_offset_s_ && t_agents >= 0.0;
  std::vector<TrueAgent> agents;
  for (const auto& a : world_->agent_states(std::max(0.0, t_agents)))
    agents.push_back({a.position, moving ? a.velocity : Eigen::Vector3d::Zero()});
  perception_.add_frame(seen, agents);
}

void MissionProcess::on_trajectory(const kestrel_msgs::msg::BsplineTrajectory& t, const runtime::SampleMeta& meta) {
  // The planner stamps a trajectory with the depth stamp of the newest obstacles it used.
  if (t.header().stamp().sec() != 0) {
    depth_to_trajectory_ms_.push_back(1e-6 * static_cast<double>(meta.reception_stamp_ns - runtime::to_ns(t.header().stamp())));
  }
}

void MissionProcess::on_status(const kestrel_msgs::msg::PlannerStatus& s) {
  if (record_.flying() && s.replans() != last_replans_) {
    replan_ms_.push_back(s.total_ms());
    search_ms_.push_back(s.search_ms());
    optimize_ms_.push_back(s.optimize_ms());
    check_ms_.push_back(s.check_ms());
    if (truth_) replan_points_.push_back(from_msg(truth_->vehicle_pose().position()));
  }
  last_replans_ = s.replans();
  const bool entered_stop = s.state() == PS::EMERGENCY_STOP && (!planner_ || planner_->state() != PS::EMERGENCY_STOP);
  if (entered_stop && truth_) emergency_stop_since_s_ = truth_->sim_time_s();
  planner_ = s;
}

void MissionProcess::on_health(const kestrel_msgs::msg::Health& h) {
  watch_.on_health(h.component_name(), mission::component_state(h.state()), h.last_error(), now());
  auto& c = components_[h.component_name()];
  c.last = h;
  if (record_.flying()) {
    c.cpu_sum += h.cpu_percent();
    ++c.cpu_samples;
    c.rss_max = std::max(c.rss_max, static_cast<double>(h.rss_mb()));
    if (h.component_name() == "perception") {
      for (const auto& t : h.timings()) {
        if (t.name() == "total" && t.samples() > 0) {
          perception_p50_ms_.push_back(t.p50_ms());
          perception_p99_ms_.push_back(t.p99_ms());
        }
      }
    }
  }
}

void MissionProcess::tick() {
  if (done_) return;
  const double t = now();
  if (sequencer_.phase() == mission::SequencePhase::kIdle) return wait_for_components(t);
  const std::string missing = watch_.missing(t);
  if (!missing.empty()) {
    sequencer_.abort("aborted: lost " + missing);
  } else if (sequencer_.phase() == mission::SequencePhase::kFly) {
    judge_flight();
  }
  mission::SequencerInputs in;
  in.now_s = t;
  in.vehicle = vehicle_;
  in.odometry = odometry_;
  in.ack = ack_;
  const mission::SequencerStep step = sequencer_.step(in);
  for (const auto& e : step.events) spdlog::info("{}", e);
  if (step.command) {
    ack_.reset();
    command_pub_.publish(mission::to_msg(*step.command, t));
  }
  if (step.goal) {
    goal_pub_.publish(mission::goal_msg(*step.goal, t));
    record_.start_flight(truth_->sim_time_s());
    if (params_.hover_s > 0) {
      spdlog::info("holding ({:.1f}, {:.1f}, {:.1f}) for {:.0f} s", step.goal->x(), step.goal->y(), step.goal->z(),
                   params_.hover_s);
    } else {
      spdlog::info("goal sent: ({:.1f}, {:.1f}, {:.1f})", step.goal->x(), step.goal->y(), step.goal->z());
    }
  }
  if (step.flight_ended) record_.end_flight(truth_->sim_time_s());
  if (sequencer_.done()) finish(sequencer_.outcome());
}

void MissionProcess::wait_for_components(double t) {
  const std::string missing = watch_.missing(t);
  const bool link = vehicle_ && vehicle_->link_up;
  // Commands are volatile: one sent before the bridge's reader matched our writer is lost.
  const bool heard = command_pub_.matched_subscribers() > 0 && goal_pub_.matched_subscribers() > 0;
  if (missing.empty() && link && heard && truth_ && world_) {
    spdlog::info("all components up; scenario {} seed {}; start ({:.1f}, {:.1f}, {:.1f}), goal ({:.1f}, {:.1f}, {:.1f})",
                 truth_->scenario(), truth_->seed(), world_->start().x(), world_->start().y(), world_->start().z(),
                 world_->goal().x(), world_->goal().y(), world_->goal().z());
    mission::FlightPlan plan;
    plan.takeoff_altitude_m = params_.takeoff_altitude_m > 0 ? params_.takeoff_altitude_m : world_->start().z();
    if (params_.hover_s > 0) {
      plan.hold_s = params_.hover_s;
    } else {
      plan.goal = world_->goal();
      plan.goal_timeout_s = params_.goal_timeout_s;
    }
    sequencer_.start(plan);
    tick();
  } else if (t - started_s_ > params_.startup_timeout_s) {
    std::string why = missing.empty() ? "" : "no health from " + missing;
    if (!link) why += std::string(why.empty() ? "" : "; ") + "no flight-controller link";
    if (!heard) why += std::string(why.empty() ? "" : "; ") + "nobody subscribes vehicle/command or planner/goal";
    if (!truth_) why += std::string(why.empty() ? "" : "; ") + "no sim/truth";
    finish("aborted at start-up: " + why);
  }
}

// What the simulator's truth says ends the flight, before the sequencer's own time limits: the
// first collision (with end_at_first_collision), or the goal reached.
void MissionProcess::judge_flight() {
  if (params_.end_at_first_collision && first_collision_) {
    sequencer_.end_flight("collided (the flight ends at its first collision)");
  } else if (params_.hover_s <= 0 && truth_->goal_reached()) {
    sequencer_.end_flight("goal reached");
  }
}

void MissionProcess::status_line() {
  if (done_ || !truth_) return;
  const auto& p = truth_->vehicle_pose().position();
  const auto& v = truth_->vehicle_velocity();
  std::string rates;
  for (const auto& name : params_.required_components) {
    auto it = components_.find(name);
    char buf[64];
    std::snprintf(buf, sizeof(buf), " %s %.1f", name.c_str(),
                  it == components_.end() ? 0.0 : topic_rate(it->second.last, main_topic(name), true));
    rates += buf;
  }
  std::printf("t=%5.1fs %-14s pos (%5.1f, %5.1f, %4.1f) %4.2f m/s  nearest %5.2f m  collisions %u  replans %u |%s Hz\n",
              truth_->sim_time_s(), planner_ ? planner_state(planner_->state()) : "-", p.x(), p.y(), p.z(),
              std::sqrt(v.x() * v.x() + v.y() * v.y() + v.z() * v.z()), truth_->clearance_m(), truth_->collisions(),
              planner_ ? planner_->replans() : 0, rates.c_str());
  std::fflush(stdout);
}

void MissionProcess::finish(const std::string& outcome) {
  if (done_) return;
  done_ = true;
  record_.end_flight(truth_ ? truth_->sim_time_s() : 0.0);
  outcome_ = outcome;
  write_report();
}

MissionReport MissionProcess::build_report() const {
  MissionReport r;
  r.scenario = truth_ ? truth_->scenario() : "?";
  r.seed = truth_ ? truth_->seed() : 0;
  r.flight = record_.summary();
  r.outcome = outcome_;
  if (r.flight.collisions > 0 && outcome_ == "goal reached") r.outcome = "goal reached with collisions";
  if (params_.hover_s > 0) {
    r.success = r.flight.collisions == 0 && outcome_.rfind("held position", 0) == 0;
  } else {
    r.success = r.flight.goal_reached && r.flight.collisions == 0 && outcome_ == "goal reached";
  }
  r.perception = perception_.summary();
  r.timings_ms["replan (search + optimise + check)"] = summarize(replan_ms_);
  r.timings_ms["replan: search"] = summarize(search_ms_);
  r.timings_ms["replan: optimise"] = summarize(optimize_ms_);
  r.timings_ms["replan: check"] = summarize(check_ms_);
  r.timings_ms["latency depth -> obstacles"] = summarize(depth_to_obstacles_ms_);
  r.timings_ms["latency depth -> trajectory"] = summarize(depth_to_trajectory_ms_);
  if (!perception_p50_ms_.empty()) {
    Percentiles p = summarize(perception_p50_ms_);
    p.p50 = percentile(perception_p50_ms_, 0.5);  // the median of the per-second medians
    p.p99 = *std::max_element(perception_p99_ms_.begin(), perception_p99_ms_.end());  // the worst per-second p99
    r.timings_ms["perception per frame (median of 1 s p50s; worst 1 s p99)"] = p;
  }
  r.replans = replan_ms_.size();
  r.planner_failures = planner_ ? planner_->failures() : 0;
  r.first_collision = first_collision_;
  for (const auto& [name, c] : components_) {
    if (c.cpu_samples == 0) continue;
    r.cpu_percent[name] = c.cpu_sum / c.cpu_samples;
    r.rss_mb[name] = c.rss_max;
  }
  return r;
}

// flight.png in dir; returns its name, or "" when there is no world or it cannot be drawn.
std::string MissionProcess::draw_flight(const MissionReport& r, const std::string& dir) const {
  if (!world_) return "";
  try {
    sim::TopDownOverlays o;
    auto pts = record_.flight_points();
    for (const auto& p : pts) {
      o.flown_path.push_back(p.position_m);
      o.flown_stamps_s.push_back(p.t_s);
    }
    // The agents are drawn on their own clock over the flight.
    const double to_agents = agents_offset_s_.value_or(0.0);
    o.window_begin_s = pts.empty() ? 0.0 : std::max(0.0, pts.front().t_s - to_agents);
    o.window_end_s = pts.empty() ? 10.0 : std::max(0.0, pts.back().t_s - to_agents);
    o.replan_markers = replan_points_;
    o.ellipses = seen_obstacles_;
    for (std::size_t i = 1; i < pts.size(); ++i)
      if (pts[i].collisions > pts[i - 1].collisions) o.collision_markers.push_back(pts[i].position_m);
    o.title = r.scenario + "  seed " + std::to_string(r.seed) + "  " + (r.success ? "success" : "FAILURE") + ": " +
              r.outcome;
    sim::write_png(sim::draw_top_down(*world_, o), dir + "/flight.png");
    return "flight.png";
  } catch (const std::exception& e) {
    spdlog::error("cannot draw the flight: {}", e.what());
    return "";
  }
}

// "flight.mcap" when the folder holds a recording made during this flight (the launch file's
// recorder writes it there; an older one left from an earlier flight is not this flight's).
std::string MissionProcess::recording_in(const std::string& dir) const {
  std::error_code ec;
  const fs::path file = fs::path(dir) / "flight.mcap";
  if (!fs::exists(file, ec)) return "";
  const auto modified = fs::last_write_time(file, ec);
  if (ec || modified < started_) return "";
  return "flight.mcap";
}

void MissionProcess::write_report() {
  MissionReport r = build_report();
  std::error_code ec;
  const std::string dir = params_.report_dir + "/" + r.scenario + "_seed" + std::to_string(r.seed);
  fs::create_directories(dir, ec);
  const std::string picture = draw_flight(r, dir);
  r.recording = recording_in(dir);
  std::ofstream(dir + "/report.json") << to_json(r);
  std::ofstream(dir + "/report.md") << to_markdown(r, picture);
  std::printf("\n%s\nreport: %s/report.md, %s/report.json%s\n", one_line(r).c_str(), dir.c_str(), dir.c_str(),
              picture.empty() ? "" : (", " + dir + "/flight.png").c_str());
  std::fflush(stdout);
  node_.request_stop(r.success ? 0 : 1);
}

}  // namespace kestrel::evaluation
