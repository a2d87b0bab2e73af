// kestrel-test-capture-perception-check: kestrel-perception fed by kestrel-capture's replay
// (capture issue: "perception consumes the replayed frames exactly as it consumes the
// simulator's"). From the real topics and a kestrel-test-capture-tum folder's expected.csv:
//   - perception/obstacles arrives for >= --min-answered of the replayed frames, each with the
//     stamp of a replayed frame exactly (ns) and stamps increasing;
//   - perception's health: every frame it received processed or counted, none dropped for a pose
//     problem (the replayed ground truth brackets every frame);
//   - after --settle-s, the walker (agent 0) is a confirmed dynamic obstacle within 0.6 m (in x, y)
//     of its true centre in >= --min-recall of the frames, and confirmed dynamic obstacles farther
//     than 1 m from it (ghosts, the box) appear in <= 5 % of them.
// One ok/FAIL line per check; exit 0 only if all pass.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include <spdlog/spdlog.h>

#include "kestrel/runtime/component.hpp"
#include "kestrel/runtime/convert.hpp"
#include "kestrel/runtime/pubsub.hpp"
#include "kestrel_msgs/msg/Health.h"
#include "kestrel_msgs/msg/ObstacleArray.h"
#include "test_program.hpp"

using namespace kestrel::runtime;

namespace {

struct Options {
  std::string dir;
  double min_answered = 0.9;
  double min_recall = 0.7;
  double settle_s = 1.5;
  double idle_timeout_s = 20.0;
};

class Checker {
 public:
  Checker(Node& node, Options o)
      : node_(node), o_(std::move(o)),
        obstacles_sub_(node, kestrel::topics::perception_obstacles,
                       [this](const kestrel_msgs::msg::ObstacleArray& m) { on_obstacles(m); },
                       SubscriberOptions{Delivery::Loop, 100000}),
        health_sub_(node, kestrel::topics::health, [this](const kestrel_msgs::msg::Health& m) { on_health(m); },
                    SubscriberOptions{Delivery::Loop, 1000}) {
    load_expected();
    last_activity_s_ = now_s();
    node.every(std::chrono::milliseconds(100), [this] { tick(); });
    spdlog::info("expecting perception/obstacles for {} replayed frames from {}", stamps_.size(), o_.dir);
  }

 private:
  void load_expected() {
    std::ifstream in(o_.dir + "/expected.csv");
    if (!in) throw std::runtime_error(o_.dir + "/expected.csv: cannot open");
    std::string line;
    while (std::getline(in, line)) {
      if (line.empty() || line[0] == '#') continue;
      std::stringstream ss(line);
      std::vector<std::string> f;
      std::string field;
      while (std::getline(ss, field, ',')) f.push_back(field);
      if (f[0] == "frame" && f.size() == 4 && f[3] == "1") stamps_.push_back(std::stoll(f[1]));
      if (f[0] == "agent" && f.size() == 6 && f[2] == "0") {
        walker_[std::stoll(f[1])] = Eigen::Vector3d(std::stod(f[3]), std::stod(f[4]), std::stod(f[5]));
      }
    }
    for (std::size_t i = 0; i < stamps_.size(); ++i) index_[stamps_[i]] = i;
  }

  void on_obstacles(const kestrel_msgs::msg::ObstacleArray& m) {
    last_activity_s_ = now_s();
    const int64_t stamp = to_ns(m.header().stamp());
    if (stamp <= last_stamp_) ++out_of_order_;
    last_stamp_ = stamp;
    const auto it = index_.find(stamp);
    if (it == index_.end()) {
      ++unknown_;
      return;
    }
    answered_.insert(it->second);
    const double t = 1e-9 * static_cast<double>(stamp - stamps_.front());
    const auto w = walker_.find(stamp);
    if (t < o_.settle_s || w == walker_.end()) return;
    ++judged_;
    bool found = false, ghost = false;
    for (const auto& ob : m.obstacles()) {
      if (ob.classification() != kestrel_msgs::msg::Obstacle_Constants::CLASS_DYNAMIC || !ob.class_final()) continue;
      const Eigen::Vector3d p = from_msg(ob.position());
      const double d = std::hypot(p.x() - w->second.x(), p.y() - w->second.y());
      if (d <= 0.6) found = true;
      if (d > 1.0) ghost = true;
      if (d <= 0.6) error_sum_m_ += d, ++error_count_;
    }
    found_ += found ? 1 : 0;
    ghosts_ += ghost ? 1 : 0;
  }

  void on_health(const kestrel_msgs::msg::Health& m) {
    if (m.component_name() != "perception") return;
    for (const auto& c : m.counters()) perception_counters_[c.name()] = c.value();
  }

  void tick() {
    if (done_) return;
    if (answered_.size() == stamps_.size() || now_s() - last_activity_s_ > o_.idle_timeout_s ||
        (!answered_.empty() && now_s() - last_activity_s_ > 3.0)) {
      finish();
    }
  }

  void check(bool ok, const std::string& what) {
    std::printf("%s %s\n", ok ? "ok  " : "FAIL", what.c_str());
    all_ok_ = all_ok_ && ok;
  }

  uint64_t counter(const std::string& name) const {
    const auto it = perception_counters_.find(name);
    return it == perception_counters_.end() ? 0 : it->second;
  }

  void finish() {
    done_ = true;
    char buf[300];
    const double answered = stamps_.empty() ? 0.0 : static_cast<double>(answered_.size()) / stamps_.size();
    std::snprintf(buf, sizeof buf, "perception/obstacles for %zu of %zu replayed frames (%.0f %%, need %.0f %%)",
                  answered_.size(), stamps_.size(), 100 * answered, 100 * o_.min_answered);
    check(answered >= o_.min_answered, buf);
    check(unknown_ == 0 && out_of_order_ == 0, "every obstacles stamp is a replayed depth stamp, increasing (" +
                                                   std::to_string(unknown_) + " unknown, " +
                                                   std::to_string(out_of_order_) + " out of order)");
    uint64_t pose_drops = 0;
    std::string drops;
    for (const auto& [name, value] : perception_counters_) {
      if (name.rfind("dropped_", 0) == 0 && value > 0) drops += " " + name + "=" + std::to_string(value);
      if (name.rfind("dropped_pose", 0) == 0) pose_drops += value;
    }
    check(!perception_counters_.empty() && pose_drops == 0,
          "perception health: " + std::to_string(counter("frames_processed")) + " frames processed, none dropped for a pose" +
              (drops.empty() ? std::string(" (no drops)") : " (drops:" + drops + ")"));
    const double recall = judged_ ? static_cast<double>(found_) / judged_ : 0.0;
    const double ghosts = judged_ ? static_cast<double>(ghosts_) / judged_ : 1.0;
    std::snprintf(buf, sizeof buf,
                  "walker a confirmed dynamic obstacle within 0.6 m in %d of %d frames after %.1f s (%.0f %%, need %.0f %%), "
                  "mean error %.2f m",
                  found_, judged_, o_.settle_s, 100 * recall, 100 * o_.min_recall,
                  error_count_ ? error_sum_m_ / error_count_ : 0.0);
    check(judged_ > 0 && recall >= o_.min_recall, buf);
    std::snprintf(buf, sizeof buf, "confirmed dynamic obstacles away from the walker in %d of %d frames (%.1f %%, at most 5 %%)",
                  ghosts_, judged_, 100 * ghosts);
    check(ghosts <= 0.05, buf);
    node_.request_stop(all_ok_ ? 0 : 1);
  }

  Node& node_;
  Options o_;
  std::vector<int64_t> stamps_;
  std::map<int64_t, std::size_t> index_;
  std::map<int64_t, Eigen::Vector3d> walker_;
  std::set<std::size_t> answered_;
  int unknown_ = 0, out_of_order_ = 0, judged_ = 0, found_ = 0, ghosts_ = 0, error_count_ = 0;
  double error_sum_m_ = 0.0;
  int64_t last_stamp_ = 0;
  std::map<std::string, uint64_t> perception_counters_;
  double last_activity_s_ = 0.0;
  bool done_ = false, all_ok_ = true;
  Subscriber<kestrel_msgs::msg::ObstacleArray> obstacles_sub_;
  Subscriber<kestrel_msgs::msg::Health> health_sub_;
};

}  // namespace

int main(int argc, char** argv) {
  std::string dir, min_answered = "0.9", min_recall = "0.7", settle = "1.5", idle = "20";
  return kestrel::test::run_program(
      argc, argv, "test-capture-perception-check",
      "Judges kestrel-perception on kestrel-capture's replay of a kestrel-test-capture-tum folder",
      {{"--expect", "folder written by kestrel-test-capture-tum", &dir},
       {"--min-answered", "share of replayed frames perception must answer", &min_answered},
       {"--min-recall", "share of judged frames with the walker found", &min_recall},
       {"--settle-s", "seconds from the first frame before the walker is judged", &settle},
       {"--idle-timeout", "give up after this many seconds without obstacles", &idle}},
      [&](Node& node) {
        Options o;
        o.dir = dir;
        o.min_answered = std::stod(min_answered);
        o.min_recall = std::stod(min_recall);
        o.settle_s = std::stod(settle);
        o.idle_timeout_s = std::stod(idle);
        return std::make_shared<Checker>(node, o);
      });
}
