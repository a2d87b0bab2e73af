// kestrel-test-truth-obstacles-pub: a truth-fed stand-in for perception's obstacle output, for
// kestrel-planner's integration test until the perception process exists (planner issue: "until
// those land, its tests use the simulator's truth: true agent ellipsoids"). For every depth frame
// of kestrel-sim it publishes perception/obstacles as perception does: header.stamp = the depth
// image's stamp, one CLASS_DYNAMIC obstacle per true agent within --range-m of the vehicle, its
// position and velocity interpolated from sim/truth to that stamp, semi-axes the agent's (a
// cylinder's enclosing ellipsoid), inflation_m --inflation-m (perception's output.inflation_m).
// Frames whose stamp no pair of truth samples brackets within 0.1 s wait for newer truth (at
// most 5) or are dropped and counted (health: frames_no_truth).
//
// --stop-file PATH: while that file exists nothing is published (a perception that died), so the
// test can watch the planner's stale-obstacle rule and its recovery.
#include <cmath>
#include <deque>
#include <filesystem>
#include <map>
#include <memory>

#include <spdlog/spdlog.h>

#include "kestrel/runtime/component.hpp"
#include "kestrel/runtime/convert.hpp"
#include "kestrel/runtime/pubsub.hpp"
#include "kestrel/runtime/topics.hpp"
#include "kestrel_msgs/msg/ObstacleArray.h"
#include "kestrel_msgs/msg/SimTruth.h"
#include "sensor_msgs/msg/Image.h"

namespace {

using namespace kestrel;
namespace C = kestrel_msgs::msg::Obstacle_Constants;

constexpr double kMaxBracket_s = 0.1;
constexpr std::size_t kMaxWaiting = 5;

struct Options {
  double range_m = 8.0;
  double inflation_m = 0.2;
  std::string stop_file;  // empty: never stop
};

class TruthObstaclesPublisher {
 public:
  TruthObstaclesPublisher(runtime::Node& node, Options o)
      : node_(node),
        o_(o),
        pub_(node, topics::perception_obstacles),
        truth_sub_(node, topics::sim_truth, [this](const kestrel_msgs::msg::SimTruth& m) { on_truth(m); }),
        image_sub_(node, topics::depth_image, [this](const sensor_msgs::msg::Image& m) { on_image(m); }) {}

 private:
  void on_truth(const kestrel_msgs::msg::SimTruth& m) {
    truth_.push_back(std::make_shared<kestrel_msgs::msg::SimTruth>(m));
    while (truth_.size() > 90) truth_.pop_front();  // 3 s at 30 Hz
    while (!waiting_.empty() && waiting_.front() <= stamp(*truth_.back())) {
      process(waiting_.front());
      waiting_.pop_front();
    }
  }

  void on_image(const sensor_msgs::msg::Image& m) {
    const double t = runtime::to_seconds(m.header().stamp());
    if (!truth_.empty() && t <= stamp(*truth_.back())) {
      process(t);
      return;
    }
    waiting_.push_back(t);
    if (waiting_.size() > kMaxWaiting) {
      waiting_.pop_front();
      node_.health().count("frames_no_truth");
    }
  }

  static double stamp(const kestrel_msgs::msg::SimTruth& m) { return runtime::to_seconds(m.header().stamp()); }

  void process(double t) {
    const bool stop = !o_.stop_file.empty() && std::filesystem::exists(o_.stop_file);
    if (stop != stopped_) spdlog::warn("perception/obstacles {} ({})", stop ? "stopped" : "resumed", o_.stop_file);
    stopped_ = stop;
    if (stop) return;
    const kestrel_msgs::msg::SimTruth* a = nullptr;
    const kestrel_msgs::msg::SimTruth* b = nullptr;
    for (std::size_t i = 1; i < truth_.size(); ++i) {
      if (stamp(*truth_[i - 1]) <= t && t <= stamp(*truth_[i])) {
        a = truth_[i - 1].get();
        b = truth_[i].get();
        break;
      }
    }
    if (!a || stamp(*b) - stamp(*a) > kMaxBracket_s) {
      node_.health().count("frames_no_truth");
      return;
    }
    const double w = stamp(*b) > stamp(*a) ? (t - stamp(*a)) / (stamp(*b) - stamp(*a)) : 0.0;
    const Eigen::Vector3d vehicle = (1 - w) * runtime::from_msg(a->vehicle_pose().position()) +
                                    w * runtime::from_msg(b->vehicle_pose().position());
    std::map<uint32_t, const kestrel_msgs::msg::AgentTruth*> before;
    for (const auto& agent : a->agents()) before[agent.id()] = &agent;
    kestrel_msgs::msg::ObstacleArray out;
    out.header().stamp(runtime::to_time_msg(t));
    out.header().frame_id("world");
    out.frame_index(frame_index_++);
    for (const auto& agent : b->agents()) {
      const auto it = before.find(agent.id());
      if (it == before.end()) continue;
      const Eigen::Vector3d p = (1 - w) * runtime::from_msg(it->second->position()) + w * runtime::from_msg(agent.position());
      const Eigen::Vector3d v = (1 - w) * runtime::from_msg(it->second->velocity()) + w * runtime::from_msg(agent.velocity());
      if ((p - vehicle).norm() > o_.range_m) continue;
      kestrel_msgs::msg::Obstacle o;
      o.id(agent.id());
      o.classification(C::CLASS_DYNAMIC);
      o.class_final(true);
      o.lost(false);
      o.position(runtime::to_point(p));
      o.velocity(runtime::to_vector3(v));
      // A cylinder (radius r, half height h) lies inside the ellipsoid of semi-axes √2 (r, r, h).
      const double k = agent.shape() == kestrel_msgs::msg::AgentTruth_Constants::SHAPE_CYLINDER ? std::sqrt(2.0) : 1.0;
      o.semi_axes(runtime::to_vector3(k * runtime::from_msg(agent.semi_axes())));
      o.inflation_m(static_cast<float>(o_.inflation_m));
      o.orientation().w(1.0);
      out.obstacles().push_back(o);
    }
    pub_.publish(out);
    node_.health().count("obstacle_lists");
  }

  runtime::Node& node_;
  Options o_;
  runtime::Publisher<kestrel_msgs::msg::ObstacleArray> pub_;
  std::deque<std::shared_ptr<kestrel_msgs::msg::SimTruth>> truth_;
  std::deque<double> waiting_;
  uint32_t frame_index_ = 0;
  bool stopped_ = false;
  runtime::Subscriber<kestrel_msgs::msg::SimTruth> truth_sub_;
  runtime::Subscriber<sensor_msgs::msg::Image> image_sub_;
};

}  // namespace

int main(int argc, char** argv) {
  std::string range = "8", inflation = "0.2", stop_file;
  runtime::ComponentSpec spec;
  spec.name = "test-truth-obstacles-pub";
  spec.summary = "Truth-fed perception/obstacles at kestrel-sim's depth stamps (tests)";
  spec.has_config = false;
  spec.extra_flags = {{"--range-m", "agents this close to the vehicle are published, m", &range},
                      {"--inflation-m", "inflation_m of every obstacle (perception's output.inflation_m), m", &inflation},
                      {"--stop-file", "publish nothing while this file exists", &stop_file}};
  spec.start = [&](runtime::Node& node, const Config&) {
    Options o;
    o.range_m = std::stod(range);
    o.inflation_m = std::stod(inflation);
    o.stop_file = stop_file;
    return std::make_shared<TruthObstaclesPublisher>(node, o);
  };
  return runtime::run_component(argc, argv, spec);
}
