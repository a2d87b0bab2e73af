// kestrel-bench-goal-latency: how soon a running kestrel-planner answers a goal with its first
// trajectory (the figure the planner integration test once asserted, < 100 ms; tests now only
// check that the trajectory comes). Run beside the planner by its launch file:
//
//   build/bin/kestrel launch tools/bench/planning/goal_latency.yaml [--arg goals=40] [--arg out=FILE]
//
// It plays the vehicle (still odometry at (0, 0, 1), 50 Hz) and the map server (the wall world
// of kestrel-test-planner-poke, 10 Hz; no obstacle list, the planner runs with
// process.obstacles_required=false) and sends goals alternately behind the wall's two ends, one
// at a time: the next goal only once the planner's health has reported the previous one. Per goal:
//   goal_to_trajectory  the planner's own time from the goal's reception to its first trajectory's
//                       publication (its health timing; one goal per health report)
//   end_to_end          goal published here -> that trajectory received here (adds both DDS hops)
//   replan              the first trajectory's plan time on planner/status (search + optimise +
//                       check): the baseline, measured in the same run, that the process adds to
// and reports p50 / p99 / max of each and the ratios goal_to_trajectory / replan and
// end_to_end / goal_to_trajectory (p50 and p99), to stdout and as JSON (--out).
#include <spdlog/spdlog.h>

#include <atomic>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

#include "geometry_msgs/msg/PoseStamped.h"
#include "kestrel/common/stats.hpp"
#include "kestrel/runtime/component.hpp"
#include "kestrel/runtime/convert.hpp"
#include "kestrel/runtime/pubsub.hpp"
#include "kestrel_msgs/msg/BsplineTrajectory.h"
#include "kestrel_msgs/msg/Health.h"
#include "check_thread.hpp"
#include "goal_message.hpp"
#include "health_topics.hpp"
#include "kestrel_msgs/msg/PlannerStatus.h"
#include "recording.hpp"
#include "wait_until.hpp"
#include "wall_world.hpp"
#include "test_program.hpp"

using namespace kestrel::runtime;
using Eigen::Vector3d;

namespace {

struct GoalSample {
  double goal_to_trajectory_ms, end_to_end_ms, replan_ms;
};

class GoalLatency {
 public:
  GoalLatency(Node& node, int goals, std::string out)
      : node_(node), goals_(goals), out_(std::move(out)), feed_(node), goal_pub_(node, kestrel::topics::planner_goal),
        statuses_(node, kestrel::topics::planner_status), trajectories_(node, kestrel::topics::planner_trajectory),
        health_(node, kestrel::topics::health, [](const kestrel_msgs::msg::Health& h) { return h.component_name() == "planner"; }) {
    thread_ = kestrel::test::check_thread(node_, "goal latency", [this] { return run(); });
  }
  ~GoalLatency() {
    if (thread_.joinable()) thread_.join();
    feed_.stop();
  }

 private:
  bool wait(const std::function<bool()>& pred, double timeout_s, const std::string& what) {
    return kestrel::test::wait_until(node_, pred, timeout_s, what);
  }
  std::optional<kestrel_msgs::msg::Health> health() { return health_.latest(); }
  bool has_status() { return statuses_.size() > 0; }

  // One goal: its first trajectory is the lowest id above `after` whose status carries this goal.
  std::optional<GoalSample> one_goal(const Vector3d& g) {
    const auto last = statuses_.latest();
    const uint32_t after = last ? last->trajectory_id() : 0;
    const int64_t sent_ns = now_ns();
    goal_pub_.publish(kestrel::test::goal_message(g, sent_ns));
    std::optional<kestrel_msgs::msg::PlannerStatus> first;
    std::optional<int64_t> received_ns;
    const bool answered = wait([&] {
      for (const auto& [s, ns] : statuses_.samples()) {
        if (s.trajectory_id() <= after || (from_msg(s.goal()) - g).norm() > 1e-6) continue;
        if (!first || s.trajectory_id() < first->trajectory_id()) first = s;
      }
      if (!first) return false;
      for (const auto& [t, ns] : trajectories_.samples())
        if (t.trajectory_id() == first->trajectory_id()) received_ns = ns;
      return received_ns.has_value();
    }, 10.0, "the goal's first planner/trajectory");
    if (!answered) return std::nullopt;
    // The planner's own figure: the next health report after that trajectory holds its one sample.
    std::optional<double> planner_ms;
    wait([&] {
      const auto h = health();
      if (!h || to_ns(h->header().stamp()) <= *received_ns) return false;
      for (const auto& t : h->timings())
        if (t.name() == "goal_to_trajectory" && t.samples() == 1) planner_ms = t.max_ms();
      return true;
    }, 5.0, "the planner's health report after the trajectory");
    if (!planner_ms) {
      spdlog::error("the planner's health report holds no single goal_to_trajectory sample");
      return std::nullopt;
    }
    return GoalSample{*planner_ms, 1e-6 * static_cast<double>(*received_ns - sent_ns), first->total_ms()};
  }

  bool run() {
    // Its inputs reach it (else the first goal would wait for them and be timed with that wait).
    if (!wait([&] {
          const auto h = health();
          return h && has_status() &&
                 kestrel::test::receives_all(*h, {kestrel::topics::odometry.info.name, kestrel::topics::local_map.info.name});
        }, 20.0, "kestrel-planner's status, and health counting vehicle/odometry and map/local"))
      return false;
    std::vector<GoalSample> samples;
    for (int i = 0; i < goals_ && !node_.stop_requested(); ++i) {
      const Vector3d g = i % 2 == 0 ? Vector3d(4, 2.5, 1) : Vector3d(4, -2.5, 1);
      const auto s = one_goal(g);
      if (!s) return false;
      samples.push_back(*s);
    }
    report(samples);
    return true;
  }

  void report(const std::vector<GoalSample>& samples) const {
    std::vector<double> planner, e2e, replan, overhead, transport;
    for (const auto& s : samples) {
      planner.push_back(s.goal_to_trajectory_ms);
      e2e.push_back(s.end_to_end_ms);
      replan.push_back(s.replan_ms);
    }
    const kestrel::Percentiles p = kestrel::summarize(planner), e = kestrel::summarize(e2e), r = kestrel::summarize(replan);
    const auto ratio = [](double a, double b) { return b > 0.0 ? a / b : 0.0; };
    std::printf("\n| %zu goals | p50 ms | p99 ms | max ms |\n|---|---|---|---|\n", samples.size());
    std::printf("| goal_to_trajectory (planner) | %.2f | %.2f | %.2f |\n", p.p50, p.p99, p.max);
    std::printf("| end to end (published -> received) | %.2f | %.2f | %.2f |\n", e.p50, e.p99, e.max);
    std::printf("| replan (search + optimise + check) | %.2f | %.2f | %.2f |\n", r.p50, r.p99, r.max);
    std::printf("\ngoal_to_trajectory / replan: p50 %.2fx, p99 %.2fx; end to end / goal_to_trajectory: p50 %.2fx, p99 %.2fx\n",
                ratio(p.p50, r.p50), ratio(p.p99, r.p99), ratio(e.p50, p.p50), ratio(e.p99, p.p99));
    if (out_.empty()) return;
    std::error_code ec;
    std::filesystem::create_directories(std::filesystem::path(out_).parent_path(), ec);
    std::ofstream o(out_);
    const auto row = [&](const char* name, const kestrel::Percentiles& x, const char* end) {
      o << "  \"" << name << "\": {\"p50_ms\": " << x.p50 << ", \"p99_ms\": " << x.p99 << ", \"max_ms\": " << x.max << "}"
        << end << "\n";
    };
    o << "{\n  \"goals\": " << samples.size() << ",\n";
    row("goal_to_trajectory", p, ",");
    row("end_to_end", e, ",");
    row("replan", r, ",");
    o << "  \"goal_to_trajectory_over_replan\": {\"p50\": " << ratio(p.p50, r.p50) << ", \"p99\": " << ratio(p.p99, r.p99)
      << "},\n  \"end_to_end_over_goal_to_trajectory\": {\"p50\": " << ratio(e.p50, p.p50) << ", \"p99\": "
      << ratio(e.p99, p.p99) << "}\n}\n";
    spdlog::info("wrote {}", out_);
  }

  Node& node_;
  int goals_;
  std::string out_;
  kestrel::test::WallWorldFeed feed_;
  Publisher<geometry_msgs::msg::PoseStamped> goal_pub_;
  kestrel::test::Recording<kestrel_msgs::msg::PlannerStatus> statuses_;
  kestrel::test::Recording<kestrel_msgs::msg::BsplineTrajectory> trajectories_;
  kestrel::test::Recording<kestrel_msgs::msg::Health> health_;  // the planner's
  std::thread thread_;
};

}  // namespace

int main(int argc, char** argv) {
  std::string goals = "40", out = "build/bench/goal_latency.json";
  return kestrel::test::run_program(
      argc, argv, "bench-goal-latency",
      "Goal -> first trajectory of a running kestrel-planner, p50/p99 against its replan time (benchmark)",
      {{"--goals", "goals sent, one at a time (default 40)", &goals},
       {"--out", "JSON result file (default build/bench/goal_latency.json; empty: none)", &out}},
      [&](Node& node) {
        const int n = std::stoi(goals);
        if (n < 1) throw kestrel::ConfigError("--goals: at least 1");
        return std::make_shared<GoalLatency>(node, n, out);
      });
}
