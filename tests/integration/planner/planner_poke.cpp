// kestrel-test-planner-poke: feeds a running kestrel-planner (process.obstacles_required true,
// map bounds [-5, 5] x [-5, 5] x [0, 3] m) good and bad input through its topics and judges its
// answers on planner/status, planner/trajectory and system/health. Plays the vehicle (still
// odometry at (0, 0, 1)), the map server (a 10 x 10 x 3 m grid, 0.1 m, with a wall at x in
// [2, 2.3], inflated by 0.3 m) and perception (one walker far away), all stamped now.
//   1. a goal past the wall's end: a trajectory that keeps out of the wall's inflated voxels;
//   2. malformed messages — NaN or non-unit odometry, maps with wrong bitset sizes, huge sizes
//      or a NaN origin, obstacle lists in the wrong frame, obstacles with NaN positions and
//      degenerate axes, a goal in the wrong frame — counted in health, the process unharmed;
//   3. goals refused by name: not finite, outside the map bounds, inside the wall;
//   4. odometry and then obstacles stopping: planning stops with the reason in planner/status
//      and health degraded; while the obstacles are stale, planner/status keeps reporting the
//      reason with no new trajectory id (only brakes published); both back: planning resumes
//      (a new trajectory, EXECUTING) and a new goal is planned again;
//   5. no trajectory ever passes through the wall.
// Every step waits for what it checks (a condition with a timeout that bounds a broken run),
// never for a fixed time. Exit 0 when every check passed.
#include <spdlog/spdlog.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <functional>
#include <limits>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

#include "geometry_msgs/msg/PoseStamped.h"
#include "kestrel/runtime/component.hpp"
#include "kestrel/runtime/convert.hpp"
#include "kestrel/runtime/pubsub.hpp"
#include "kestrel/trajectory/trajectory_msg.hpp"
#include "kestrel_msgs/msg/BsplineTrajectory.h"
#include "kestrel_msgs/msg/Health.h"
#include "kestrel_msgs/msg/LocalMap.h"
#include "kestrel_msgs/msg/ObstacleArray.h"
#include "kestrel_msgs/msg/PlannerStatus.h"
#include "nav_msgs/msg/Odometry.h"
#include "check_thread.hpp"
#include "goal_message.hpp"
#include "health_topics.hpp"
#include "stale_window.hpp"
#include "wall_world.hpp"
#include "wait_until.hpp"
#include "test_program.hpp"

using namespace kestrel::runtime;
namespace PS = kestrel_msgs::msg::PlannerStatus_Constants;
using Eigen::Vector3d;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

class Poke {
 public:
  explicit Poke(Node& node)
      : node_(node), obstacles_pub_(node, kestrel::topics::perception_obstacles), goal_pub_(node, kestrel::topics::planner_goal),
        // Perception too: obstacle lists at 25 Hz while obstacles_on_.
        feed_(node, [this](int tick, double now) {
          if (tick % 2 == 0 && obstacles_on_) obstacles_pub_.publish(obstacles(now, false));
        }),
        status_sub_(node, kestrel::topics::planner_status,
                    Subscriber<kestrel_msgs::msg::PlannerStatus>::Callback(
                        [this](const kestrel_msgs::msg::PlannerStatus& m, const SampleMeta&) {
                          std::lock_guard<std::mutex> l(mutex_);
                          statuses_.push_back(m);
                        }),
                    SubscriberOptions{Delivery::Immediate, 0}),
        trajectory_sub_(node, kestrel::topics::planner_trajectory,
                        Subscriber<kestrel_msgs::msg::BsplineTrajectory>::Callback(
                            [this](const kestrel_msgs::msg::BsplineTrajectory& m, const SampleMeta&) {
                              const kestrel::trajectory::Trajectory t = kestrel::trajectory::from_msg(m);
                              std::lock_guard<std::mutex> l(mutex_);
                              trajectories_.push_back(t);
                              stamps_.push_back(to_ns(m.header().stamp()));
                              received_ns_.push_back(now_ns());
                            }),
                        SubscriberOptions{Delivery::Immediate, 0}),
        health_sub_(node, kestrel::topics::health,
                    Subscriber<kestrel_msgs::msg::Health>::Callback(
                        [this](const kestrel_msgs::msg::Health& m, const SampleMeta&) {
                          if (m.component_name() != "planner") return;
                          std::lock_guard<std::mutex> l(mutex_);
                          health_ = m;
                        }),
                    SubscriberOptions{Delivery::Immediate, 0}) {
    thread_ = kestrel::test::check_thread(node_, "planner bad input", [this] { return run(); });
  }
  ~Poke() {
    if (thread_.joinable()) thread_.join();
    feed_.stop();
  }

 private:
  static kestrel_msgs::msg::ObstacleArray obstacles(double stamp, bool degenerate) {
    kestrel_msgs::msg::ObstacleArray a;
    a.header().frame_id("world");
    a.header().stamp(to_time_msg(stamp));
    kestrel_msgs::msg::Obstacle o;
    o.classification(kestrel_msgs::msg::Obstacle_Constants::CLASS_DYNAMIC);
    o.position(to_point(Vector3d(-4, 4, 0.9)));
    o.semi_axes(to_vector3(Vector3d(0.3, 0.3, 0.9)));
    o.inflation_m(0.2f);
    o.orientation().w(1.0);
    a.obstacles().push_back(o);
    if (degenerate) {
      o.position().x(kNaN);  // cannot be placed: dropped
      a.obstacles().push_back(o);
      o.position(to_point(Vector3d(-4, -4, 0.9)));
      o.semi_axes(to_vector3(Vector3d(0, -1, kNaN)));  // repaired
      o.orientation().w(0.0);                          // zero quaternion: repaired into a sphere
      a.obstacles().push_back(o);
    }
    return a;
  }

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
  std::optional<kestrel_msgs::msg::PlannerStatus> status() {
    std::lock_guard<std::mutex> l(mutex_);
    if (statuses_.empty()) return std::nullopt;
    return statuses_.back();
  }
  uint64_t counter(const std::string& name) {
    std::lock_guard<std::mutex> l(mutex_);
    if (!health_) return 0;
    for (const auto& c : health_->counters())
      if (c.name() == name) return c.value();
    return 0;
  }
  std::size_t trajectories() {
    std::lock_guard<std::mutex> l(mutex_);
    return trajectories_.size();
  }
  void goal(const Vector3d& g, const std::string& frame = "world") {
    goal_pub_.publish(kestrel::test::goal_message(g, now_ns(), frame));
  }
  bool goal_refused(const Vector3d& g, const std::string& why) {
    goal(g);
    const bool ok = wait([&] {
      const auto s = status();
      return s && s->state() == PS::FAILED && s->last_failure().find(why) != std::string::npos;
    }, 3.0, "a refusal");
    return check(ok, "goal (" + std::to_string(g.x()) + ", " + std::to_string(g.y()) + ", " + std::to_string(g.z()) +
                         ") refused: '" + (status() ? status()->last_failure() : "") + "'");
  }
  // Health counters come once a second: wait for the next report to show at least `n`.
  bool counter_at_least(const std::string& name, uint64_t n) {
    const bool ok = wait([&] { return counter(name) >= n; }, 3.0, name);
    return check(ok, "health counter " + name + " = " + std::to_string(counter(name)) + " (>= " + std::to_string(n) + ")");
  }

  // The planner's health counts samples on each topic it reads: its inputs reach it.
  bool receives_inputs() {
    std::lock_guard<std::mutex> l(mutex_);
    return health_ && kestrel::test::receives_all(*health_, {kestrel::topics::odometry.info.name, kestrel::topics::local_map.info.name,
                                                            kestrel::topics::perception_obstacles.info.name});
  }

  bool run() {
    if (!wait([&] { return status().has_value() && counter("goals") == 0 && health_seen(); }, 20.0, "kestrel-planner"))
      return false;
    if (!wait([&] { return receives_inputs(); }, 10.0,
              "kestrel-planner's health to count vehicle/odometry, map/local and perception/obstacles"))
      return false;

    // 1. A good goal behind the wall.
    goal(Vector3d(4, 2.5, 1));
    if (!wait([&] { return trajectories() > 0; }, 10.0, "a trajectory")) return false;
    check(wait([&] { return status()->state() == PS::EXECUTING; }, 3.0, "EXECUTING"),
          "EXECUTING toward the goal past the wall");

    // 2. Malformed messages (paced like the streams they imitate, so the sensor QoS keeps most).
    for (int i = 0; i < 20; ++i) {
      nav_msgs::msg::Odometry o;
      o.header().frame_id("world");
      o.header().stamp(to_time_msg(now_s()));
      o.pose().pose().position(to_point(Vector3d(kNaN, 0, 1)));
      o.pose().pose().orientation().w(1.0);
      feed_.odometry().publish(o);
      o.pose().pose().position(to_point(Vector3d(0, 0, 1)));
      o.pose().pose().orientation().w(2.0);  // not a unit quaternion
      feed_.odometry().publish(o);
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    for (int i = 0; i < 3; ++i) {
      kestrel_msgs::msg::LocalMap m = feed_.map_msg();
      m.header().stamp(to_time_msg(now_s()));
      m.inflated(std::vector<uint8_t>(17, 0));  // wrong size
      feed_.map().publish(m);
      std::this_thread::sleep_for(std::chrono::milliseconds(30));
      m = feed_.map_msg();
      m.size_x(1u << 30);  // 2^30 x 100 x 30 voxels: refused before any allocation
      feed_.map().publish(m);
      std::this_thread::sleep_for(std::chrono::milliseconds(30));
      m = feed_.map_msg();
      m.origin().z(kNaN);
      feed_.map().publish(m);
      std::this_thread::sleep_for(std::chrono::milliseconds(30));
    }
    for (int i = 0; i < 3; ++i) {
      auto bad_frame = obstacles(now_s(), false);
      bad_frame.header().frame_id("camera_depth_optical_frame");
      obstacles_pub_.publish(bad_frame);
      std::this_thread::sleep_for(std::chrono::milliseconds(15));
      obstacles_pub_.publish(obstacles(now_s(), true));  // a good list with degenerate members
      std::this_thread::sleep_for(std::chrono::milliseconds(15));
    }
    goal(Vector3d(4, 2.5, 1), "base_link");
    counter_at_least("odometry_malformed", 30);  // some of the 40 may be dropped by the sensor QoS
    counter_at_least("maps_malformed", 6);
    counter_at_least("obstacle_lists_malformed", 2);
    counter_at_least("goals_malformed", 1);
    counter_at_least("repaired_obstacles", 2);
    check(status()->state() == PS::EXECUTING, "still EXECUTING after the bad messages");
    const std::size_t before = statuses();
    const bool flowing = wait([&] { return statuses() >= before + 2; }, 3.0, "two more planner/status reports");
    check(flowing, "planner/status still flowing (" + std::to_string(statuses() - before) + " more reports)");

    // 3. Goals refused by name.
    goal_refused(Vector3d(kNaN, 0, 1), "not finite");
    goal_refused(Vector3d(40, 0, 1), "outside the map bounds");
    goal_refused(Vector3d(2.15, 0, 1), "inside an obstacle");
    goal_refused(Vector3d(1, 0, 2.6), "outside the altitude band");
    counter_at_least("rejected_goals", 4);

    // 4. Stale inputs.
    goal(Vector3d(4, 2.5, 1));
    if (!wait([&] { return status()->state() == PS::EXECUTING; }, 5.0, "EXECUTING")) return false;
    feed_.odometry_on = false;
    const bool odometry_stale =
        wait([&] { return status()->last_failure() == "odometry invalid or stale"; }, 3.0, "stale odometry");
    check(odometry_stale, "no odometry: '" + status()->last_failure() + "'");
    counter_at_least("bad_odometry", 1);
    const uint32_t id_while_odometry_stale = status()->trajectory_id();
    feed_.odometry_on = true;
    // Planning resumes: a trajectory made after the stale one (a new id), and EXECUTING.
    const bool executing = wait([&] {
      const auto s = status();
      return s->state() == PS::EXECUTING && s->trajectory_id() > id_while_odometry_stale;
    }, 5.0, "EXECUTING with a new trajectory");
    check(executing, "EXECUTING again with odometry back (trajectory " + std::to_string(id_while_odometry_stale) + " -> " +
                         std::to_string(status()->trajectory_id()) + ")");
    if (!no_plan_while_obstacles_stale()) return false;
    obstacles_on_ = true;
    const std::size_t n_back = trajectories();
    goal(Vector3d(4, -2.5, 1));
    check(wait([&] { return trajectories() > n_back; }, 3.0, "a trajectory"), "inputs back: the next goal is planned");

    // Every trajectory keeps out of the wall's inflated voxels.
    std::vector<kestrel::trajectory::Trajectory> all;
    {
      std::lock_guard<std::mutex> l(mutex_);
      all = trajectories_;
    }
    int inside = 0;
    for (const auto& t : all) {
      const auto s = t.position_spline();
      for (double x = s.start_time(); x <= s.end_time(); x += 0.01) inside += feed_.grid().inflated(s.position(x)) ? 1 : 0;
    }
    check(inside == 0 && all.size() >= 3, std::to_string(all.size()) + " trajectories, none through the wall (" +
                                              std::to_string(inside) + " samples inside)");
    return !failed_;
  }

  // The obstacle lists stop: the planner names them stale, health degrades, and for as long as
  // it is watched (kStaleReports planner/status reports, at 5 Hz about a second) it reports that
  // reason with no new trajectory id, and what it published meanwhile are brakes. False if the
  // planner never reported the stale state (the rest cannot be judged).
  bool no_plan_while_obstacles_stale() {
    constexpr std::size_t kStaleReports = 5;
    const std::string reason = "moving obstacles missing or stale";
    const std::size_t n_before_stale = trajectories(), status_before_stale = statuses();
    obstacles_on_ = false;
    const bool obstacles_stale = wait([&] { return status()->last_failure() == reason; }, 3.0, "stale obstacles");
    const int64_t stale_seen_ns = now_ns();
    check(obstacles_stale, "no obstacles: '" + status()->last_failure() + "'");
    if (!obstacles_stale) return false;
    counter_at_least("stale_obstacles", 1);
    const bool degraded = wait([&] {
      std::lock_guard<std::mutex> l(mutex_);
      return health_ && health_->state() == kestrel_msgs::msg::Health_Constants::STATE_DEGRADED &&
             health_->last_error().find("perception/obstacles stale") != std::string::npos;
    }, 3.0, "health degraded");
    check(degraded, "health degraded, naming perception/obstacles");
    wait([&] {
      std::lock_guard<std::mutex> l(mutex_);
      return kestrel::test::stale_window(statuses_, status_before_stale, reason).reports >= kStaleReports;
    }, 5.0, std::to_string(kStaleReports) + " planner/status reports while the obstacles are stale");
    std::lock_guard<std::mutex> l(mutex_);
    const kestrel::test::StaleWindow w = kestrel::test::stale_window(statuses_, status_before_stale, reason);
    check(w.observed(kStaleReports), "the stale state reported throughout: " + w.describe());
    // What came once the planner saw the obstacles stale: brakes only (made without an obstacle
    // list: header.stamp 0, ending at rest); a plan would carry its obstacles' stamp. And no
    // trajectory newer than the one the window's reports name.
    int plans = 0, brakes = 0, newer = 0;
    for (std::size_t i = n_before_stale; i < trajectories_.size(); ++i) {
      newer += trajectories_[i].trajectory_id > w.trajectory_id;
      if (received_ns_[i] <= stale_seen_ns) continue;
      const auto sp = trajectories_[i].position_spline();
      if (stamps_[i] == 0 && sp.velocity(sp.end_time()).norm() < 1e-6) {
        ++brakes;
      } else {
        ++plans;
      }
    }
    check(plans == 0 && newer == 0, "no plan while the obstacles are stale (" + std::to_string(brakes) + " brakes, " +
                                        std::to_string(plans) + " plans; " + std::to_string(newer) +
                                        " trajectories newer than " + std::to_string(w.trajectory_id) + ")");
    return true;
  }

  bool health_seen() {
    std::lock_guard<std::mutex> l(mutex_);
    return health_.has_value();
  }
  std::size_t statuses() {
    std::lock_guard<std::mutex> l(mutex_);
    return statuses_.size();
  }

  Node& node_;
  Publisher<kestrel_msgs::msg::ObstacleArray> obstacles_pub_;
  Publisher<geometry_msgs::msg::PoseStamped> goal_pub_;
  std::atomic<bool> obstacles_on_{true};
  kestrel::test::WallWorldFeed feed_;  // after what its ticks use
  std::mutex mutex_;
  std::vector<kestrel_msgs::msg::PlannerStatus> statuses_;  // in arrival order
  std::vector<kestrel::trajectory::Trajectory> trajectories_;
  std::vector<int64_t> stamps_, received_ns_;  // header stamps and arrival of trajectories_
  std::optional<kestrel_msgs::msg::Health> health_;

  bool failed_ = false;
  Subscriber<kestrel_msgs::msg::PlannerStatus> status_sub_;
  Subscriber<kestrel_msgs::msg::BsplineTrajectory> trajectory_sub_;
  Subscriber<kestrel_msgs::msg::Health> health_sub_;
  std::thread thread_;
};

}  // namespace

int main(int argc, char** argv) {
  return kestrel::test::run_program(
      argc, argv, "test-planner-poke",
      "Feeds kestrel-planner good and bad input and judges its answers (integration test)",
      {},
      [](Node& node) { return std::make_shared<Poke>(node); });
}
