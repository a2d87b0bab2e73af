// kestrel-test-planner-flight: the judge of kestrel-planner's integration test. With kestrel-sim,
// kestrel-fc-bridge, the truth-fed scans, kestrel-map and kestrel-planner running, it flies the
// vehicle through the stack's own topics — ARM, TAKEOFF, START_FOLLOWING on vehicle/command,
// then each goal of --goals on planner/goal — and judges from real topics only:
//   - each goal is answered by a first planner/trajectory, which the planner timed (one
//     goal_to_trajectory sample in its health per goal; that time, and the end-to-end time from
//     publication to this program's reception, are printed, not judged: kestrel-bench-goal-latency
//     measures them);
//   - that trajectory starts where the bridge's setpoint is (vehicle/setpoint) and the vehicle is
//     (sim/truth); it is the first plan, ending toward the goal, or — for a goal off the camera's
//     heading — a turn in place that ends facing it, followed by that plan;
//   - every later trajectory starts on its predecessor (continuity at its start time), stays in
//     the altitude band, and the bridge refused none (its health counter trajectories_refused);
//   - planner/status progresses (EXECUTING, replans rising, GOAL_REACHED);
//   - sim/truth: the vehicle reaches each goal with no collision;
//   - with --obstacles yes (perception/obstacles published, process.obstacles_required): every
//     trajectory's header.stamp is the stamp of a published obstacle list (0 only for a brake
//     made without fresh obstacles), and the obstacles it reported dynamic were the true agents
//     (at least 10 such reports, each within 0.2 m of an agent's true centre);
//   - with --stale-leg N --stop-file F: once the vehicle flies leg N's plan at >= 1 m/s the
//     judge creates F, which stops the obstacle publisher; the planner must brake (EMERGENCY_STOP,
//     "moving obstacles missing or stale", health degraded, only brakes published, and
//     planner/status reporting that reason with no new trajectory id until the vehicle has
//     stopped) and the vehicle stop short of the goal; then F is removed and the planner must
//     recover and reach the goal.
// Every step waits for a condition (with a timeout that bounds a broken run), never a fixed time.
// It prints the replan times of planner/status (search/optimise/check/total p50/p99) and the
// latencies. Exit 0 when every check passed, 1 otherwise. The checks on the recorded streams,
// once the flight is over, are in flight_streams.cpp; this file flies and records.
#include <spdlog/spdlog.h>

#include <unistd.h>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <set>
#include <cmath>
#include <functional>
#include <map>
#include <mutex>
#include <optional>
#include <sstream>
#include <thread>
#include <vector>

#include "check_thread.hpp"
#include "flight_streams.hpp"
#include "goal_message.hpp"
#include "geometry_msgs/msg/PoseStamped.h"
#include "kestrel/runtime/component.hpp"
#include "kestrel/runtime/convert.hpp"
#include "kestrel/evaluation/truth_msg.hpp"
#include "kestrel/runtime/pubsub.hpp"
#include "kestrel/trajectory/trajectory_msg.hpp"
#include "kestrel_msgs/msg/BsplineTrajectory.h"
#include "kestrel_msgs/msg/Health.h"
#include "kestrel_msgs/msg/ObstacleArray.h"
#include "kestrel_msgs/msg/PlannerStatus.h"
#include "kestrel_msgs/msg/PositionSetpoint.h"
#include "kestrel_msgs/msg/SimTruth.h"
#include "kestrel_msgs/msg/VehicleCommand.h"
#include "kestrel_msgs/msg/VehicleCommandAck.h"
#include "kestrel_msgs/msg/VehicleStatus.h"
#include "stale_window.hpp"
#include "wait_until.hpp"
#include "test_program.hpp"

using namespace kestrel::runtime;
namespace VC = kestrel_msgs::msg::VehicleCommand_Constants;
namespace PS = kestrel_msgs::msg::PlannerStatus_Constants;
namespace SP = kestrel_msgs::msg::PositionSetpoint_Constants;
namespace VS = kestrel_msgs::msg::VehicleStatus_Constants;
using Eigen::Vector3d;
using kestrel::test::three_digits;
using kestrel::test::FlightStreams;
using kestrel::test::ObstacleListSeen;
using kestrel::test::Received;
using kestrel::test::StreamLimits;
using kestrel::test::TruthSample;

namespace {

struct Options {
  std::vector<Vector3d> goals;
  double takeoff_m = 1.2;
  double goal_timeout_s = 25.0;
  double goal_tolerance_m = 0.5;
  double min_altitude_m = 0.5, max_altitude_m = 2.0;
  bool obstacles = false;
  int stale_leg = 0;  // 0: none
  std::string stop_file;
};

// A turn in place toward a goal off the heading: it barely moves (it may finish a slow stop) and
// its yaw turns.
bool is_turn(const kestrel::trajectory::Trajectory& t) {
  const auto s = t.position_spline();
  const auto yaw = t.yaw_spline();
  return (s.position(s.end_time()) - s.position(s.start_time())).norm() < 0.3 && yaw &&
         std::abs(yaw->evaluate(s.end_time()) - yaw->evaluate(s.start_time())) > 0.3;
}

// A brake (inputs stale when the goal came, a walker): at rest within a metre.
bool is_brake(const kestrel::trajectory::Trajectory& t) {
  const auto s = t.position_spline();
  return s.velocity(s.end_time()).norm() < 1e-6 && (s.position(s.end_time()) - s.position(s.start_time())).norm() < 1.0;
}

const std::string kStaleReason = "moving obstacles missing or stale";

class Judge {
 public:
  Judge(Node& node, Options o)
      : node_(node), o_(std::move(o)), command_pub_(node, kestrel::topics::vehicle_command),
        goal_pub_(node, kestrel::topics::planner_goal), vehicle_(node, kestrel::topics::vehicle_status),
        truth_sub_(node, kestrel::topics::sim_truth,
                   Subscriber<kestrel_msgs::msg::SimTruth>::Callback(
                       [this](const kestrel_msgs::msg::SimTruth& m, const SampleMeta&) {
                         std::lock_guard<std::mutex> l(mutex_);
                         truth_.add(kestrel::evaluation::from_msg(m));
                       }),
                   SubscriberOptions{Delivery::Immediate, 0}),
        ack_sub_(node, kestrel::topics::vehicle_command_ack,
                 Subscriber<kestrel_msgs::msg::VehicleCommandAck>::Callback(
                     [this](const kestrel_msgs::msg::VehicleCommandAck& m, const SampleMeta&) {
                       std::lock_guard<std::mutex> l(mutex_);
                       acks_.push_back(m);
                     }),
                 SubscriberOptions{Delivery::Immediate, 0}),
        trajectory_sub_(node, kestrel::topics::planner_trajectory,
                        Subscriber<kestrel_msgs::msg::BsplineTrajectory>::Callback(
                            [this](const kestrel_msgs::msg::BsplineTrajectory& m, const SampleMeta& meta) {
                              std::lock_guard<std::mutex> l(mutex_);
                              trajectories_.push_back({kestrel::trajectory::from_msg(m), meta.reception_stamp_ns > 0 ? meta.reception_stamp_ns : now_ns(),
                                                       to_ns(m.header().stamp())});
                            }),
                        SubscriberOptions{Delivery::Immediate, 0}),
        status_sub_(node, kestrel::topics::planner_status,
                    Subscriber<kestrel_msgs::msg::PlannerStatus>::Callback(
                        [this](const kestrel_msgs::msg::PlannerStatus& m, const SampleMeta&) {
                          std::lock_guard<std::mutex> l(mutex_);
                          statuses_.push_back(m);
                        }),
                    SubscriberOptions{Delivery::Immediate, 0}),
        setpoint_sub_(node, kestrel::topics::vehicle_setpoint,
                      Subscriber<kestrel_msgs::msg::PositionSetpoint>::Callback(
                          [this](const kestrel_msgs::msg::PositionSetpoint& m, const SampleMeta&) {
                            std::lock_guard<std::mutex> l(mutex_);
                            setpoints_.push_back(m);
                          }),
                      SubscriberOptions{Delivery::Immediate, 0}),
        health_sub_(node, kestrel::topics::health,
                    Subscriber<kestrel_msgs::msg::Health>::Callback(
                        [this](const kestrel_msgs::msg::Health& m, const SampleMeta&) {
                          std::lock_guard<std::mutex> l(mutex_);
                          health_[m.component_name()].push_back(m);
                        }),
                    SubscriberOptions{Delivery::Immediate, 0}),
        obstacles_sub_(node, kestrel::topics::perception_obstacles,
                       Subscriber<kestrel_msgs::msg::ObstacleArray>::Callback(
                           [this](const kestrel_msgs::msg::ObstacleArray& m, const SampleMeta&) {
                             std::lock_guard<std::mutex> l(mutex_);
                             obstacle_stamps_.insert(to_ns(m.header().stamp()));
                             ObstacleListSeen seen{to_ns(m.header().stamp()), {}, {}};
                             for (const auto& o : m.obstacles()) {
                               seen.positions.push_back(from_msg(o.position()));
                               if (o.classification() == kestrel_msgs::msg::Obstacle_Constants::CLASS_DYNAMIC && !o.lost())
                                 seen.dynamic_in_view.push_back(from_msg(o.position()));
                             }
                             obstacle_lists_.push_back(std::move(seen));
                           }),
                       SubscriberOptions{Delivery::Immediate, 0}) {
    thread_ = kestrel::test::check_thread(node_, "planner flight", [this] { return run(); });
  }
  ~Judge() {
    if (thread_.joinable()) thread_.join();
  }

 private:
  bool wait(const std::function<bool()>& pred, double timeout_s, const std::string& what) {
    return kestrel::test::wait_until(node_, pred, timeout_s, what);
  }
  bool check(bool ok, const std::string& what) {
    if (ok) {
      spdlog::info("ok: {}", what);
    } else {
      spdlog::error("FAILED: {}", what);
      failed_ = true;
    }
    return ok;
  }
  std::optional<TruthSample> truth() {
    std::lock_guard<std::mutex> l(mutex_);
    if (truth_.empty()) return std::nullopt;
    return truth_.newest();
  }
  std::optional<TruthSample> truth_at(double t) {
    std::lock_guard<std::mutex> l(mutex_);
    return truth_.nearest(t);
  }
  std::optional<kestrel_msgs::msg::Health> health(const std::string& component) {
    std::lock_guard<std::mutex> l(mutex_);
    auto it = health_.find(component);
    if (it == health_.end() || it->second.empty()) return std::nullopt;
    return it->second.back();
  }
  std::size_t trajectory_count() {
    std::lock_guard<std::mutex> l(mutex_);
    return trajectories_.size();
  }
  std::optional<kestrel_msgs::msg::PlannerStatus> status() {
    std::lock_guard<std::mutex> l(mutex_);
    if (statuses_.empty()) return std::nullopt;
    return statuses_.back();
  }

  bool command(uint8_t code, float altitude = 0.0F) {
    const uint32_t id = next_id_++;
    kestrel_msgs::msg::VehicleCommand c;
    c.header().stamp(to_time_msg(now_ns()));
    c.request_id(id);
    c.command(code);
    c.altitude_m(altitude);
    command_pub_.publish(c);
    std::optional<kestrel_msgs::msg::VehicleCommandAck> ack;
    wait([&] {
      std::lock_guard<std::mutex> l(mutex_);
      for (const auto& a : acks_)
        if (a.request_id() == id) ack = a;
      return ack.has_value();
    }, 15.0, "a command ack");
    if (!ack) return false;
    spdlog::info("command {} -> result {}: {}", static_cast<int>(code), static_cast<int>(ack->result()), ack->message());
    return ack->result() == 0;
  }

  bool start_up() {
    if (!wait([&] { return vehicle_.get() && vehicle_.get()->link_up() && truth(); }, 30.0,
              "the flight-controller link and sim/truth"))
      return false;
    if (!wait([&] { return health("planner") && health("map") && status(); }, 30.0,
              "planner and map health and planner/status"))
      return false;
    const uint8_t state = status()->state();
    check(state == PS::WAITING_FOR_GOAL, "planner/status WAITING_FOR_GOAL before any goal (" + std::to_string(state) + ")");
    check(trajectory_count() == 0, "no planner/trajectory before any goal");
    if (!command(VC::ARM) || !command(VC::TAKEOFF, static_cast<float>(o_.takeoff_m))) return false;
    if (!wait([&] { auto t = truth(); return t && t->position_m.z() > o_.takeoff_m - 0.1 && t->velocity_mps.norm() < 0.2; }, 20.0,
              "the take-off altitude"))
      return false;
    // START_FOLLOWING is accepted only in the bridge's airborne phase (it holds), which vehicle/status reports.
    if (!wait([&] { return vehicle_.get()->flight_phase() == VS::PHASE_AIRBORNE; }, 10.0, "the bridge's airborne phase"))
      return false;
    if (!command(VC::START_FOLLOWING)) return false;
    // Following, with the bridge's setpoints (what the first trajectory must start on) arriving.
    const std::size_t setpoints = setpoint_count();
    return wait([&] { return vehicle_.get()->following() && setpoint_count() > setpoints; }, 10.0,
                "vehicle/status following and a vehicle/setpoint after it");
  }
  std::size_t setpoint_count() {
    std::lock_guard<std::mutex> l(mutex_);
    return setpoints_.size();
  }

  // The bridge's last setpoint before t: what it flies when a new trajectory takes over.
  std::optional<kestrel_msgs::msg::PositionSetpoint> setpoint_before(double t) {
    std::lock_guard<std::mutex> l(mutex_);
    std::optional<kestrel_msgs::msg::PositionSetpoint> best;
    for (const auto& s : setpoints_)
      if (to_seconds(s.header().stamp()) <= t) best = s;
    return best;
  }

  bool fly_to(const Vector3d& goal, int leg) {
    const std::size_t before = trajectory_count();
    const uint32_t replans_before = status()->replans();
    const int64_t sent_ns = now_ns();
    goal_pub_.publish(kestrel::test::goal_message(goal, sent_ns));
    spdlog::info("leg {}: goal ({:.2f}, {:.2f}, {:.2f}) sent", leg, goal.x(), goal.y(), goal.z());
    if (!wait([&] { return trajectory_count() > before; }, 10.0, "the goal's first planner/trajectory")) return false;
    Received first;
    {
      std::lock_guard<std::mutex> l(mutex_);
      first = trajectories_[before];
    }
    const double e2e_ms = 1e-6 * static_cast<double>(first.reception_ns - sent_ns);
    e2e_ms_.push_back(e2e_ms);
    spdlog::info("leg {}: first trajectory {} received {:.1f} ms after the goal was published", leg,
                 first.trajectory.trajectory_id, e2e_ms);
    const auto spline = first.trajectory.position_spline();
    const double t0 = spline.start_time();
    const Vector3d p0 = spline.position(t0), v0 = spline.velocity(t0);
    if (const auto sp = setpoint_before(t0)) {
      // Extrapolated over the few milliseconds to the start (a hold: exact).
      const double dt = t0 - to_seconds(sp->header().stamp());
      const Vector3d v_sp = from_msg(sp->velocity()), a_sp = from_msg(sp->acceleration());
      const Vector3d p_sp = from_msg(sp->position()) + v_sp * dt + 0.5 * a_sp * dt * dt;
      const double d = (p0 - p_sp).norm(), dv = (v0 - (v_sp + a_sp * dt)).norm();
      check(d < 0.02 && dv < 0.1, "leg " + std::to_string(leg) + ": first trajectory starts on the bridge's setpoint (" +
                                      three_digits(d) + " m, " + three_digits(dv) + " m/s away; source " + std::to_string(sp->source()) +
                                      ", speed " + three_digits(v0.norm()) + " m/s)");
    } else {
      check(false, "leg " + std::to_string(leg) + ": a setpoint before the first trajectory");
    }
    if (const auto tr = truth_at(t0)) {
      const double d = (p0 - tr->position_m).norm();
      check(d < 0.2, "leg " + std::to_string(leg) + ": first trajectory starts at the vehicle (" + three_digits(d) + " m from sim/truth)");
    }
    // A goal off the camera's heading is faced first: a turn in place, then the first plan.
    const std::string l = "leg " + std::to_string(leg) + ": ";
    const Received* moving = &first;
    Received plan;
    if (is_turn(first.trajectory) || is_brake(first.trajectory)) {
      const auto yaw = first.trajectory.yaw_spline();
      const Vector3d to_goal = goal - p0;
      const double heading = std::atan2(to_goal.y(), to_goal.x());
      const double off = yaw ? std::abs(std::remainder(yaw->evaluate(spline.end_time()) - heading, 2 * M_PI)) : 10.0;
      if (is_turn(first.trajectory)) {
        check(off < 0.05, l + "first a turn in place to face the goal (ends " + three_digits(off * 180 / M_PI) + " deg off it)");
      } else {
        spdlog::warn("{}first a brake (status '{}')", l, status()->last_failure());
      }
      const bool planned = wait([&] {
        std::lock_guard<std::mutex> lock(mutex_);
        for (std::size_t i = before; i < trajectories_.size(); ++i) {
          if (!is_turn(trajectories_[i].trajectory) && !is_brake(trajectories_[i].trajectory)) {
            plan = trajectories_[i];
            return true;
          }
        }
        return false;
      }, 10.0, "the first plan after the turn");
      if (!planned) return false;
      moving = &plan;
      spdlog::info("{}first plan {} {:.2f} s after the goal", l, plan.trajectory.trajectory_id,
                   1e-9 * static_cast<double>(plan.reception_ns - sent_ns));
    }
    const auto ms = moving->trajectory.position_spline();
    const double d_start = (ms.position(ms.start_time()) - goal).norm(), d_end = (ms.position(ms.end_time()) - goal).norm();
    check(d_end < 0.05 || d_end < d_start - 1.0, l + "the first plan ends toward the goal (" + three_digits(d_start) + " m -> " +
                                                      three_digits(d_end) + " m)");

    if (leg == o_.stale_leg && !stale_phase(goal, leg)) return false;

    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(o_.goal_timeout_s);
    bool reached = false;
    while (!node_.stop_requested() && std::chrono::steady_clock::now() < end) {
      const auto s = status();
      const auto t = truth();
      if (s && s->state() == PS::GOAL_REACHED && t && (t->position_m - goal).norm() < o_.goal_tolerance_m) {
        reached = true;
        break;
      }
      if (s && (s->state() == PS::FAILED)) break;
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    const auto t = truth();
    const auto s = status();
    check(reached, "leg " + std::to_string(leg) + ": GOAL_REACHED and the vehicle within " + three_digits(o_.goal_tolerance_m) +
                       " m of the goal (" + three_digits((t->position_m - goal).norm()) + " m; status " +
                       std::to_string(s->state()) + " '" + s->last_failure() + "')");
    check(s->replans() > replans_before, "leg " + std::to_string(leg) + ": replans rose (" +
                                             std::to_string(replans_before) + " -> " + std::to_string(s->replans()) + ")");
    return reached;
  }

  // Obstacles stop while the vehicle flies the leg's plan: brake, stop, report; then they come
  // back: recover.
  bool stale_phase(const Vector3d& goal, int leg) {
    const std::string l = "leg " + std::to_string(leg) + ": ";
    if (!wait([&] { return truth()->velocity_mps.norm() >= 1.0; }, 10.0, "the vehicle flying the leg at >= 1 m/s")) return false;
    const std::size_t before = trajectory_count(), status_before = status_count();
    const auto moving = truth();
    std::ofstream(o_.stop_file) << "stop\n";
    const int64_t stop_ns = now_ns();
    spdlog::info("{}obstacles stopped at {:.1f} m/s", l, moving ? moving->velocity_mps.norm() : -1.0);
    const bool braked = wait([&] {
      const auto s = status();
      return s && s->state() == PS::EMERGENCY_STOP && s->last_failure() == kStaleReason;
    }, 3.0, "EMERGENCY_STOP for stale obstacles");
    check(braked, l + "EMERGENCY_STOP with 'moving obstacles missing or stale' after the obstacles stopped");
    const int64_t braked_ns = now_ns();
    const bool stopped = wait([&] { return truth()->velocity_mps.norm() < 0.1; }, 5.0, "the vehicle to stop");
    const double d_goal = (truth()->position_m - goal).norm();
    check(stopped && d_goal > 0.5, l + "the vehicle stopped short of the goal (" + three_digits(d_goal) + " m from it)");
    const bool degraded = wait([&] {
      const auto h = health("planner");
      return h && h->state() == kestrel_msgs::msg::Health_Constants::STATE_DEGRADED &&
             h->last_error().find("perception/obstacles stale") != std::string::npos;
    }, 3.0, "planner health degraded");
    check(degraded, l + "planner health degraded: '" + (health("planner") ? health("planner")->last_error() : "") + "'");
    constexpr std::size_t kStaleReports = 5;  // at 5 Hz about a second
    wait([&] {
      std::lock_guard<std::mutex> lock(mutex_);
      return kestrel::test::stale_window(statuses_, status_before, kStaleReason).reports >= kStaleReports;
    }, 5.0, "planner/status reports while the obstacles are stale");
    // What was published meanwhile: plans made before the list went stale (stamped), then brakes only.
    int brakes = 0, plans_after = 0;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      for (std::size_t i = before; i < trajectories_.size(); ++i) {
        const auto sp = trajectories_[i].trajectory.position_spline();
        const bool at_rest = sp.velocity(sp.end_time()).norm() < 1e-6;
        if (trajectories_[i].header_stamp_ns == 0 && at_rest) {
          ++brakes;
        } else if (trajectories_[i].reception_ns > braked_ns) {
          ++plans_after;
        }
      }
    }
    check(brakes >= 1 && plans_after == 0, l + std::to_string(brakes) + " brake(s) and " + std::to_string(plans_after) +
                                               " plans published while the obstacles were stale");
    // ... and the planner said so throughout, from its first stale report until the vehicle had
    // stopped and health had degraded (so the count above is not of a silent planner).
    {
      std::lock_guard<std::mutex> lock(mutex_);
      const auto w = kestrel::test::stale_window(statuses_, status_before, kStaleReason);
      int newer = 0;
      for (std::size_t i = before; i < trajectories_.size(); ++i) newer += trajectories_[i].trajectory.trajectory_id > w.trajectory_id;
      check(w.observed(kStaleReports) && newer == 0, l + "the stale state reported throughout: " + w.describe() + "; " +
                                             std::to_string(newer) + " trajectories newer than it");
    }
    spdlog::info("{}EMERGENCY_STOP reported {:.0f} ms after the obstacles stopped", l, 1e-6 * (braked_ns - stop_ns));
    std::filesystem::remove(o_.stop_file);
    const bool recovered = wait([&] { return status()->state() == PS::EXECUTING; }, 3.0, "the planner to recover");
    check(recovered, l + "EXECUTING again once the obstacles are back");
    return braked && stopped && recovered;
  }

  std::size_t status_count() {
    std::lock_guard<std::mutex> l(mutex_);
    return statuses_.size();
  }
  // A health report of `component` published after `ns` (health comes once a second).
  bool health_after(const std::string& component, int64_t ns) {
    const auto h = health(component);
    return h && to_ns(h->header().stamp()) > ns;
  }

  bool run() {
    if (!start_up()) return false;
    int leg = 0;
    for (const Vector3d& g : o_.goals) {
      if (!fly_to(g, ++leg)) {
        failed_ = true;
        break;
      }
      // The next leg starts from a hover, as the first did.
      if (leg < static_cast<int>(o_.goals.size()) && !wait([&] { return truth()->velocity_mps.norm() < 0.2; }, 10.0, "a hover at the goal")) {
        failed_ = true;
        break;
      }
    }
    // The counters and timings of the whole flight: a planner and a bridge report made after it.
    const int64_t flown_ns = now_ns();
    if (!wait([&] { return health_after("planner", flown_ns) && health_after("fc_bridge", flown_ns); }, 5.0,
              "planner and fc_bridge health reports after the flight"))
      failed_ = true;
    FlightStreams recorded;
    {
      std::lock_guard<std::mutex> l(mutex_);
      recorded = {trajectories_, statuses_, truth_, obstacle_lists_, obstacle_stamps_, health_["planner"], std::nullopt, e2e_ms_};
      if (const auto it = health_.find("fc_bridge"); it != health_.end() && !it->second.empty())
        recorded.bridge_health = it->second.back();
    }
    StreamLimits limits;
    limits.obstacles = o_.obstacles;
    limits.min_altitude_m = o_.min_altitude_m;
    limits.max_altitude_m = o_.max_altitude_m;
    limits.goals = o_.goals.size();
    kestrel::test::judge_streams(recorded, limits, [this](bool ok, const std::string& what) { return check(ok, what); });
    return !failed_;
  }

  Node& node_;
  Options o_;
  Publisher<kestrel_msgs::msg::VehicleCommand> command_pub_;
  Publisher<geometry_msgs::msg::PoseStamped> goal_pub_;
  Latest<kestrel_msgs::msg::VehicleStatus> vehicle_;
  std::mutex mutex_;
  kestrel::evaluation::TruthTrack truth_;
  std::vector<kestrel_msgs::msg::VehicleCommandAck> acks_;
  std::vector<Received> trajectories_;
  std::vector<kestrel_msgs::msg::PlannerStatus> statuses_;
  std::vector<kestrel_msgs::msg::PositionSetpoint> setpoints_;
  std::map<std::string, std::vector<kestrel_msgs::msg::Health>> health_;
  std::vector<double> e2e_ms_;
  bool failed_ = false;
  Subscriber<kestrel_msgs::msg::SimTruth> truth_sub_;
  Subscriber<kestrel_msgs::msg::VehicleCommandAck> ack_sub_;
  Subscriber<kestrel_msgs::msg::BsplineTrajectory> trajectory_sub_;
  Subscriber<kestrel_msgs::msg::PlannerStatus> status_sub_;
  Subscriber<kestrel_msgs::msg::PositionSetpoint> setpoint_sub_;
  Subscriber<kestrel_msgs::msg::Health> health_sub_;
  std::set<int64_t> obstacle_stamps_;
  std::vector<ObstacleListSeen> obstacle_lists_;
  Subscriber<kestrel_msgs::msg::ObstacleArray> obstacles_sub_;
  std::atomic<uint32_t> next_id_{static_cast<uint32_t>(::getpid()) * 1000U};
  std::thread thread_;
};

// "x,y,z;x,y,z" -> points.
std::vector<Vector3d> parse_points(const std::string& s) {
  std::vector<Vector3d> out;
  std::stringstream all(s);
  std::string item;
  while (std::getline(all, item, ';')) {
    Vector3d p;
    char c1 = 0, c2 = 0;
    std::stringstream one(item);
    if (!(one >> p.x() >> c1 >> p.y() >> c2 >> p.z()) || c1 != ',' || c2 != ',')
      throw kestrel::ConfigError("--goals: '" + item + "' is not x,y,z");
    out.push_back(p);
  }
  if (out.empty()) throw kestrel::ConfigError("--goals: no goal");
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  std::string goals = "7,0,1.2", takeoff = "1.2", timeout = "25", band = "0.5,2.0", obstacles = "no",
              stale_leg = "0", stop_file;
  return kestrel::test::run_program(
      argc, argv, "test-planner-flight",
      "Flies kestrel-planner's goals through the stack's topics and judges them (integration test)",
      {{"--goals", "goals flown in turn, \"x,y,z;x,y,z\" (world, m)", &goals},
       {"--takeoff-m", "take-off altitude, m", &takeoff},
       {"--goal-timeout-s", "time to reach each goal, s", &timeout},
       {"--altitude-band", "the planner's altitude band \"min,max\", m", &band},
       {"--obstacles", "yes: perception/obstacles is published (trajectory stamps are checked)", &obstacles},
       {"--stale-leg", "the leg (1-based) during which the obstacles are stopped (0: none)", &stale_leg},
       {"--stop-file", "the file that stops kestrel-test-truth-perception-pub's obstacle lists", &stop_file}},
      [&](Node& node) {
        Options o;
        o.goals = parse_points(goals);
        o.takeoff_m = std::stod(takeoff);
        o.goal_timeout_s = std::stod(timeout);
        const auto comma = band.find(',');
        if (comma == std::string::npos) throw kestrel::ConfigError("--altitude-band: not min,max");
        o.min_altitude_m = std::stod(band.substr(0, comma));
        o.max_altitude_m = std::stod(band.substr(comma + 1));
        o.obstacles = obstacles == "yes";
        o.stale_leg = std::stoi(stale_leg);
        o.stop_file = stop_file;
        if (o.stale_leg > 0 && o.stop_file.empty()) throw kestrel::ConfigError("--stale-leg needs --stop-file");
        if (!o.stop_file.empty()) std::filesystem::remove(o.stop_file);
        return std::make_shared<Judge>(node, o);
      });
}
