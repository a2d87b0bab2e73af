#include "flight_streams.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <sstream>

#include "kestrel/common/stats.hpp"

namespace kestrel::test {

namespace PS = kestrel_msgs::msg::PlannerStatus_Constants;
using Eigen::Vector3d;

namespace {

const kestrel_msgs::msg::Timing* timing(const kestrel_msgs::msg::Health& h, const std::string& name) {
  for (const auto& t : h.timings())
    if (t.name() == name) return &t;
  return nullptr;
}

uint64_t counter(const kestrel_msgs::msg::Health& h, const std::string& name) {
  for (const auto& c : h.counters())
    if (c.name() == name) return c.value();
  return 0;
}

}  // namespace

std::string three_digits(double v) {
  std::ostringstream os;
  os.precision(3);
  os << v;
  return os.str();
}

void judge_obstacles_against_truth(const FlightStreams& s, const CheckSink& check) {
  constexpr std::size_t kMinDynamicReports = 10;
  constexpr double kMaxReportError_m = 0.2;
  std::size_t reports = 0;
  double worst = 0.0;
  for (const ObstacleListSeen& list : s.obstacle_lists) {
    if (list.dynamic_in_view.empty()) continue;
    const std::optional<TruthSample> at = s.truth.nearest(1e-9 * static_cast<double>(list.stamp_ns));
    if (!at) continue;
    for (const Vector3d& p : list.dynamic_in_view) {
      double nearest = 1e9;
      for (const auto& a : at->agents) nearest = std::min(nearest, (p - a.position_m).norm());
      worst = std::max(worst, nearest);
      ++reports;
    }
  }
  check(reports >= kMinDynamicReports && worst <= kMaxReportError_m,
        std::to_string(reports) + " dynamic obstacle reports (>= " + std::to_string(kMinDynamicReports) +
            "), each within " + three_digits(kMaxReportError_m) + " m of a true agent (worst " + three_digits(worst) + " m)");
}

namespace {

// Continuity, the altitude band, the obstacle-list stamps (and perception against truth).
void judge_trajectories(const FlightStreams& s_in, const StreamLimits& limits, const CheckSink& check) {
  const std::vector<Received>& trajectories = s_in.trajectories;
  double worst_jump = 0.0, worst_vjump = 0.0, z_min = 1e9, z_max = -1e9;
  std::size_t worst_at = 0;
  bool ids_rise = true, stamps_ok = true;
  int stamped = 0;
  for (std::size_t i = 0; i < trajectories.size(); ++i) {
    const auto& t = trajectories[i].trajectory;
    const auto s = t.position_spline();
    for (double x = s.start_time(); x <= s.end_time(); x += 0.02) {
      z_min = std::min(z_min, s.position(x).z());
      z_max = std::max(z_max, s.position(x).z());
    }
    const int64_t stamp = trajectories[i].header_stamp_ns;
    if (!limits.obstacles) {
      stamps_ok = stamps_ok && stamp == 0;
    } else if (stamp != 0) {
      ++stamped;
      stamps_ok = stamps_ok && s_in.obstacle_stamps.count(stamp) == 1 && stamp <= trajectories[i].reception_ns;
    } else {
      stamps_ok = stamps_ok && s.velocity(s.end_time()).norm() < 1e-6;  // a brake without fresh obstacles
    }
    if (i == 0) continue;
    const auto& prev = trajectories[i - 1].trajectory;
    ids_rise = ids_rise && t.trajectory_id == prev.trajectory_id + 1;
    const auto p = prev.position_spline();
    const double ts = t.start_time_s;
    if (ts > p.end_time() + 1.0) continue;  // a new goal after a hold: judged against the hold above
    const double jump = (p.position(ts) - s.position(ts)).norm(), vjump = (p.velocity(ts) - s.velocity(ts)).norm();
    if (std::max(jump / 0.05, vjump / 0.1) > std::max(worst_jump / 0.05, worst_vjump / 0.1)) worst_at = i;
    worst_jump = std::max(worst_jump, jump);
    worst_vjump = std::max(worst_vjump, vjump);
  }
  check(trajectories.size() >= 10, std::to_string(trajectories.size()) + " trajectories received");
  check(ids_rise, "trajectory ids rise by one");
  check(worst_jump < 0.05 && worst_vjump < 0.1,
        "each trajectory starts on its predecessor (worst " + three_digits(worst_jump) + " m, " + three_digits(worst_vjump) + " m/s" +
            (worst_at > 0 ? ", trajectory " + std::to_string(trajectories[worst_at].trajectory.trajectory_id) + " at " +
                                three_digits(trajectories[worst_at].trajectory.start_time_s - trajectories.front().trajectory.start_time_s) +
                                " s" : std::string()) + ")");
  check(z_min >= limits.min_altitude_m - 0.05 && z_max <= limits.max_altitude_m + 0.05,
        "every trajectory inside the altitude band (z " + three_digits(z_min) + " .. " + three_digits(z_max) + " m)");
  if (limits.obstacles) {
    check(stamps_ok && stamped > 0, std::to_string(stamped) + " trajectories stamped with the depth stamp of a published "
                                    "obstacle list, the others brakes");
    judge_obstacles_against_truth(s_in, check);
  } else {
    check(stamps_ok, "header.stamp 0 on every trajectory (no obstacle list used)");
  }
}

// The bridge flew them all; planner/status progressed.
void judge_bridge_and_status(const FlightStreams& s_in, const CheckSink& check) {
  const std::vector<Received>& trajectories = s_in.trajectories;
  const std::vector<kestrel_msgs::msg::PlannerStatus>& statuses = s_in.statuses;
  if (const auto& b = s_in.bridge_health) {
    check(counter(*b, "trajectories_refused") == 0 && counter(*b, "trajectories_accepted") >= trajectories.size() / 2,
          "kestrel-fc-bridge accepted " + std::to_string(counter(*b, "trajectories_accepted")) + " and refused " +
              std::to_string(counter(*b, "trajectories_refused")) + " trajectories");
  } else {
    check(false, "kestrel-fc-bridge health");
  }
  // Status progression.
  bool saw_executing = false, replans_monotonic = true;
  for (std::size_t i = 0; i < statuses.size(); ++i) {
    saw_executing = saw_executing || statuses[i].state() == PS::EXECUTING;
    if (i > 0 && statuses[i].replans() < statuses[i - 1].replans()) replans_monotonic = false;
  }
  check(saw_executing && replans_monotonic, "planner/status went EXECUTING with replans never falling");
}

// No collision in sim/truth; where the clearance was smallest, what perception had reported.
void judge_truth(const FlightStreams& s_in, const CheckSink& check) {
  const auto& truth = s_in.truth.samples();
  uint32_t collisions = truth.empty() ? 1 : truth.back().collisions;
  double clearance = truth.empty() ? -1 : truth.back().min_clearance_m;
  check(collisions == 0, "no collision in sim/truth (" + std::to_string(collisions) + ")");
  spdlog::info("minimum clearance in sim/truth {:.2f} m", clearance);
  // Where the clearance was smallest: what perception had reported just before.
  if (!truth.empty()) {
    std::size_t k = 0;
    for (std::size_t i = 0; i < truth.size(); ++i)
      if (truth[i].clearance_m < truth[k].clearance_m) k = i;
    const TruthSample& c = truth[k];
    const ObstacleListSeen* last = nullptr;
    for (const auto& o : s_in.obstacle_lists)
      if (1e-9 * static_cast<double>(o.stamp_ns) <= c.stamp_s) last = &o;
    std::string seen = "no obstacle list";
    if (last) {
      double nearest = 1e9;
      for (const auto& p : last->positions) nearest = std::min(nearest, (p - c.position_m).norm());
      seen = std::to_string(last->positions.size()) + " obstacles in the list " +
             three_digits(c.stamp_s - 1e-9 * static_cast<double>(last->stamp_ns)) + " s before, nearest centre " + three_digits(nearest) + " m";
    }
    spdlog::info("closest approach {:.2f} m at ({:.2f}, {:.2f}, {:.2f}), {:.1f} m/s; {}", c.clearance_m, c.position_m.x(),
                 c.position_m.y(), c.position_m.z(), c.velocity_mps.norm(), seen);
  }
}

// Replan times seen on planner/status, and the latencies measured here.
void log_measurements(const FlightStreams& s_in) {
  const std::vector<Received>& trajectories = s_in.trajectories;
  const std::vector<kestrel_msgs::msg::PlannerStatus>& statuses = s_in.statuses;
  std::vector<double> search, optimize, chk, total;
  uint32_t last_replans = 0;
  for (const auto& s : statuses) {
    if (s.replans() == last_replans) continue;  // a periodic status repeats the last replan's times
    last_replans = s.replans();
    search.push_back(s.search_ms());
    optimize.push_back(s.optimize_ms());
    chk.push_back(s.check_ms());
    total.push_back(s.total_ms());
  }
  auto pct = [](std::vector<double> v) {
    const auto p = kestrel::summarize(v);
    return three_digits(p.p50) + " / " + three_digits(p.p99) + " / " + three_digits(p.max);
  };
  spdlog::info("replans seen on planner/status: {} of {}; p50 / p99 / max ms: search {}, optimize {}, check {}, total {}",
               total.size(), last_replans, pct(search), pct(optimize), pct(chk), pct(total));
  spdlog::info("goal -> first trajectory, published -> received here: {} ms (p50 / p99 / max over {} goals)",
               pct(s_in.goal_e2e_ms), s_in.goal_e2e_ms.size());
  if (!trajectories.empty() && trajectories.size() > 1) {
    const double span = trajectories.back().trajectory.start_time_s - trajectories.front().trajectory.start_time_s;
    spdlog::info("{} trajectories over {:.1f} s", trajectories.size(), span);
  }
}

// Each goal answered by a first trajectory the planner timed (its health timing
// goal_to_trajectory: one sample per goal). The time itself is printed, not judged (a shared
// machine); kestrel-bench-goal-latency measures it.
void judge_goal_latency(const FlightStreams& s_in, const StreamLimits& limits, const CheckSink& check) {
  double worst_goal_ms = -1.0;
  int goal_samples = 0;
  for (const auto& h : s_in.planner_health) {
    if (const auto* t = timing(h, "goal_to_trajectory"); t && t->samples() > 0) {
      worst_goal_ms = std::max(worst_goal_ms, t->max_ms());
      goal_samples += static_cast<int>(t->samples());
    }
    if (const auto* t = timing(h, "total"); t && t->samples() > 0)
      spdlog::info("planner health: {} replans, total p50 {:.2f} p99 {:.2f} max {:.2f} ms", t->samples(), t->p50_ms(),
                   t->p99_ms(), t->max_ms());
  }
  check(goal_samples == static_cast<int>(limits.goals) && worst_goal_ms >= 0.0,
        "the planner timed a first trajectory for each of the " + std::to_string(limits.goals) + " goals (" +
            std::to_string(goal_samples) + " goal_to_trajectory samples; worst " + three_digits(worst_goal_ms) + " ms)");
}

}  // namespace

void judge_streams(const FlightStreams& s, const StreamLimits& limits, const CheckSink& check) {
  judge_trajectories(s, limits, check);
  judge_bridge_and_status(s, check);
  judge_truth(s, check);
  log_measurements(s);
  judge_goal_latency(s, limits, check);
}

}  // namespace kestrel::test
