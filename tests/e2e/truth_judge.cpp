// kestrel-test-truth-judge: watches sim/truth through one whole flight and judges it by the
// simulator's ground truth alone - not by anything the stack believes. It exits by itself once
// the vehicle has flown and is back on the ground disarmed (or at --timeout), with 0 when:
//   * no collision was counted and no sample was in collision,
//   * the clearance while airborne never fell below --min-clearance,
//   * --expect goal: sim/truth said goal_reached at some point;
//     --expect hold: an agent's centre came within --approach (horizontally) of the point the
//     vehicle held (its first airborne position) while it was airborne, i.e. somebody really
//     walked through where it hovered and it had to get out of the way.
// The verdict and the figures go to stdout and, with --json, to a file.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <mutex>
#include <optional>

#include <spdlog/spdlog.h>

#include "kestrel/common/json.hpp"
#include "kestrel/runtime/component.hpp"
#include "kestrel/runtime/convert.hpp"
#include "kestrel/runtime/pubsub.hpp"
#include "kestrel_msgs/msg/SimTruth.h"
#include "test_program.hpp"

using namespace kestrel::runtime;

namespace {

struct Expectations {
  std::string expect;  // goal | hold
  double min_clearance_m = 0.0;
  double approach_m = 1.5;
  double timeout_s = 300.0;
  std::string json_path;
};

class TruthJudge {
 public:
  TruthJudge(Node& node, Expectations e)
      : node_(node), e_(std::move(e)),
        sub_(node, kestrel::topics::sim_truth, [this](const kestrel_msgs::msg::SimTruth& t) { on_truth(t); }) {
    if (e_.expect != "goal" && e_.expect != "hold") throw std::runtime_error("--expect must be goal or hold");
    start_ = now_s();
    node.every(std::chrono::milliseconds(200), [this] {
      std::lock_guard<std::mutex> lock(mutex_);
      if (!done_ && now_s() - start_ > e_.timeout_s) finish("timed out before the vehicle landed");
    });
  }

 private:
  void on_truth(const kestrel_msgs::msg::SimTruth& t) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (done_) return;
    ++samples_;
    const auto& p = t.vehicle_pose().position();
    const bool airborne = t.armed() && p.z() > 0.3;
    collisions_ = std::max(collisions_, t.collisions());
    if (t.in_collision()) ++in_collision_samples_;
    if (airborne) {
      flew_ = true;
      if (t.clearance_m() < min_clearance_) {
        // Where it was closest, and to what: the nearest agent's surface (sphere of its larger
        // horizontal semi-axis) tells an agent from a wall or the floor.
        min_clearance_ = t.clearance_m();
        double agent = std::numeric_limits<double>::infinity();
        for (const auto& a : t.agents())
          agent = std::min(agent, std::hypot(a.position().x() - p.x(), a.position().y() - p.y()) -
                                      std::max(a.semi_axes().x(), a.semi_axes().y()) - t.vehicle_radius_m());
        char buf[160];
        std::snprintf(buf, sizeof buf, "at sim t=%.2f s, vehicle (%.2f, %.2f, %.2f), nearest agent surface ~%.2f m",
                      t.sim_time_s(), p.x(), p.y(), p.z(), agent);
        min_clearance_where_ = buf;
      }
      if (!hold_point_) hold_point_ = std::array<double, 2>{p.x(), p.y()};
      max_offset_ = std::max(max_offset_, std::hypot(p.x() - (*hold_point_)[0], p.y() - (*hold_point_)[1]));
      for (const auto& a : t.agents()) {
        nearest_agent_ = std::min(nearest_agent_, std::hypot(a.position().x() - (*hold_point_)[0],
                                                             a.position().y() - (*hold_point_)[1]));
      }
    }
    if (t.goal_reached()) goal_reached_ = true;
    if (flew_ && !t.armed() && p.z() < 0.15) finish("landed");
  }

  // Called with the mutex held.
  void finish(const std::string& how) {
    done_ = true;
    std::vector<std::string> failures;
    if (samples_ == 0) failures.push_back("no sim/truth received");
    if (!flew_) failures.push_back("the vehicle never flew");
    if (collisions_ > 0 || in_collision_samples_ > 0)
      failures.push_back(std::to_string(collisions_) + " collisions (" + std::to_string(in_collision_samples_) +
                         " samples in collision)");
    if (flew_ && min_clearance_ < e_.min_clearance_m)
      failures.push_back("clearance fell to " + std::to_string(min_clearance_) + " m");
    if (e_.expect == "goal" && !goal_reached_) failures.push_back("the goal was never reached");
    if (e_.expect == "hold" && nearest_agent_ > e_.approach_m)
      failures.push_back("no agent came within " + std::to_string(e_.approach_m) + " m (nearest " +
                         std::to_string(nearest_agent_) + " m): nothing to dodge");
    const bool pass = failures.empty() && how == "landed";
    spdlog::info("min clearance {:.3f} m {}", min_clearance_, min_clearance_where_);
    if (how != "landed") failures.push_back(how);
    std::string why;
    for (const auto& f : failures) why += (why.empty() ? "" : "; ") + f;
    spdlog::info("{}: {} truth samples, collisions {}, min clearance {:.3f} m, nearest agent centre to the hold point {:.2f} m, "
                 "largest offset from the first airborne point {:.2f} m, goal reached {}{}",
                 pass ? "PASS" : "FAIL", samples_, collisions_, min_clearance_, nearest_agent_, max_offset_,
                 goal_reached_, why.empty() ? "" : " - " + why);
    if (!e_.json_path.empty()) {
      kestrel::json::Json verdict;
      verdict["pass"] = pass;
      verdict["samples"] = samples_;
      verdict["collisions"] = collisions_;
      verdict["min_clearance_m"] = kestrel::json::significant(min_clearance_, 6);
      verdict["nearest_agent_m"] = kestrel::json::significant(nearest_agent_, 6);
      verdict["max_offset_m"] = kestrel::json::significant(max_offset_, 6);
      verdict["goal_reached"] = goal_reached_;
      verdict["failures"] = why;
      std::ofstream(e_.json_path) << kestrel::json::to_text(verdict, -1);
    }
    node_.request_stop(pass ? 0 : 1);
  }

  Node& node_;
  Expectations e_;
  std::mutex mutex_;
  double start_ = 0.0;
  bool done_ = false, flew_ = false, goal_reached_ = false;
  uint64_t samples_ = 0, in_collision_samples_ = 0;
  uint32_t collisions_ = 0;
  double min_clearance_ = std::numeric_limits<double>::infinity();
  double nearest_agent_ = std::numeric_limits<double>::infinity();
  double max_offset_ = 0.0;
  std::optional<std::array<double, 2>> hold_point_;
  std::string min_clearance_where_;
  Subscriber<kestrel_msgs::msg::SimTruth> sub_;
};

}  // namespace

int main(int argc, char** argv) {
  std::string expect = "goal", min_clearance = "0.0", approach = "1.5", timeout = "300", json;
  return kestrel::test::run_program(
      argc, argv, "test-truth-judge",
      "Judges one simulated flight by sim/truth",
      {{"--expect", "goal (reach the scenario's goal) or hold (an agent walks at the hovering vehicle)", &expect},
       {"--min-clearance", "smallest clearance allowed while airborne, m", &min_clearance},
       {"--approach", "hold: an agent's centre must come this close to the hold point (horizontally), m", &approach},
       {"--timeout", "give up after this many seconds", &timeout},
       {"--json", "write the verdict here", &json}},
      [&](Node& node) {
        Expectations e{expect, std::stod(min_clearance), std::stod(approach), std::stod(timeout), json};
        return std::make_shared<TruthJudge>(node, e);
      });
}
