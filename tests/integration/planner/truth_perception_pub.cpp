// kestrel-test-truth-perception-pub: a truth-fed stand-in for the perception process, for
// kestrel-planner's integration tests until that process exists (planner issue: "until those land,
// its tests use the simulator's truth"). Built from what the map server's tests use
// (kestrel_mapping_sim_feed): for every depth frame of kestrel-sim, at its stamp,
//   - perception/scan: DepthScanBuilder's back-projected, ground-cut, voxel-filtered cloud, its
//     points classed by TruthObstacles (an agent's points dynamic once it is confirmed moving);
//   - perception/obstacles: TruthObstacles' list — every agent seen in the frame (≥ 5 points) and
//     for 1 s after (lost), its true ellipsoid, velocity and 1 s of footprint history (so the map
//     server's Re-Free clears its trail), classified dynamic after 0.3 s seen moving —, with
//     header.stamp = the depth image's stamp and frame_index = the scan's, as perception sends
//     them; inflation_m --inflation-m (perception's output.inflation_m).
// The world (agents) is the one kestrel-sim runs: same --scenario and --seed; the image stamps
// map onto its sim time through sim/truth (stamp − sim_time_s). The camera pose is sim/truth's
// vehicle pose interpolated to the stamp times the mount of --sim-config. Frames without a
// bracketing truth pair within 0.1 s are dropped and counted (health: frames_no_pose).
//
// --stop-file PATH: while that file exists no obstacle list is published (a perception whose
// tracker died; scans go on), so a test can watch the planner's stale-obstacle rule.
#include <cstring>
#include <deque>
#include <filesystem>
#include <memory>
#include <optional>

#include <spdlog/spdlog.h>

#include "kestrel/common/config.hpp"
#include "kestrel/mapping_sim/depth_scan.hpp"
#include "kestrel/mapping_sim/truth_obstacles.hpp"
#include "kestrel/runtime/component.hpp"
#include "kestrel/runtime/convert.hpp"
#include "kestrel/runtime/pubsub.hpp"
#include "kestrel/runtime/topics.hpp"
#include "kestrel/sim/depth_camera.hpp"
#include "kestrel/sim/world.hpp"
#include "kestrel_msgs/msg/ObstacleArray.h"
#include "kestrel_msgs/msg/Scan.h"
#include "kestrel_msgs/msg/SimTruth.h"
#include "map_messages.hpp"
#include "sensor_msgs/msg/CameraInfo.h"
#include "sensor_msgs/msg/Image.h"

namespace {

using namespace kestrel;

constexpr double kMaxBracket_s = 0.1;
constexpr std::size_t kMaxWaiting = 5;

struct Options {
  std::string scenario;
  std::optional<uint32_t> seed;
  double inflation_m = 0.2;
  std::string stop_file;
};

struct PoseSample {
  double stamp_s;
  Eigen::Vector3d position;
  Eigen::Quaterniond attitude;
};

class TruthPerception {
 public:
  TruthPerception(runtime::Node& node, const sim::DepthCameraConfig& camera, Options o)
      : node_(node),
        o_(std::move(o)),
        world_(sim::load_world(o_.scenario, o_.seed)),
        T_body_camera_(camera.T_body_camera),
        builder_(mapping_sim::DepthScanConfig{}),
        obstacles_(world_, mapping_sim::TruthObstacleConfig{}),
        info_(node, topics::depth_camera_info),
        scan_pub_(node, topics::perception_scan),
        obstacles_pub_(node, topics::perception_obstacles),
        truth_sub_(node, topics::sim_truth, [this](const kestrel_msgs::msg::SimTruth& m) { on_truth(m); }),
        image_sub_(node, topics::depth_image, [this](const sensor_msgs::msg::Image& m) { on_image(m); }) {
    spdlog::info("world {} (seed {}): {} agents", world_.spec().name, world_.seed(), world_.agent_count());
  }

 private:
  void on_truth(const kestrel_msgs::msg::SimTruth& m) {
    const Eigen::Isometry3d T = runtime::from_msg(m.vehicle_pose());
    const double stamp = runtime::to_seconds(m.header().stamp());
    truth_.push_back({stamp, T.translation(), Eigen::Quaterniond(T.linear())});
    sim_offset_s_ = stamp - m.sim_time_s();
    while (truth_.size() > 300) truth_.pop_front();
    while (!waiting_.empty() && runtime::to_seconds(waiting_.front()->header().stamp()) <= truth_.back().stamp_s) {
      process(*waiting_.front());
      waiting_.pop_front();
    }
  }

  void on_image(const sensor_msgs::msg::Image& m) {
    if (!truth_.empty() && runtime::to_seconds(m.header().stamp()) <= truth_.back().stamp_s) {
      process(m);
      return;
    }
    waiting_.push_back(std::make_shared<sensor_msgs::msg::Image>(m));
    if (waiting_.size() > kMaxWaiting) {
      waiting_.pop_front();
      node_.health().count("frames_no_pose");
    }
  }

  bool pose_at(double t, Eigen::Isometry3d* T_world_body) const {
    for (std::size_t i = 1; i < truth_.size(); ++i) {
      const PoseSample& a = truth_[i - 1];
      const PoseSample& b = truth_[i];
      if (!(a.stamp_s <= t && t <= b.stamp_s)) continue;
      if (b.stamp_s - a.stamp_s > kMaxBracket_s) return false;
      const double w = b.stamp_s > a.stamp_s ? (t - a.stamp_s) / (b.stamp_s - a.stamp_s) : 0.0;
      T_world_body->setIdentity();
      T_world_body->linear() = a.attitude.slerp(w, b.attitude).toRotationMatrix();
      T_world_body->translation() = a.position + w * (b.position - a.position);
      return true;
    }
    return false;
  }

  void process(const sensor_msgs::msg::Image& m) {
    const auto info = info_.get();
    if (!info) {
      node_.health().count("frames_no_camera_info");
      return;
    }
    PinholeCamera camera;
    camera.width = static_cast<int>(info->width());
    camera.height = static_cast<int>(info->height());
    camera.fx = info->k()[0];
    camera.cx = info->k()[2];
    camera.fy = info->k()[4];
    camera.cy = info->k()[5];
    if (m.encoding() != "16UC1" || m.width() != info->width() || m.height() != info->height() ||
        m.step() != 2 * m.width() || m.data().size() < static_cast<std::size_t>(m.step()) * m.height()) {
      node_.health().count("frames_malformed");
      return;
    }
    const double t = runtime::to_seconds(m.header().stamp());
    Eigen::Isometry3d T_world_body;
    if (!pose_at(t, &T_world_body)) {
      node_.health().count("frames_no_pose");
      return;
    }
    depth_.resize(static_cast<std::size_t>(camera.width) * camera.height);
    std::memcpy(depth_.data(), m.data().data(), depth_.size() * 2);
    mapping::Scan scan;
    builder_.build(depth_.data(), camera, T_world_body * T_body_camera_, frame_index_++, t, &scan);
    // Agents at the frame's sim time; every stamp of the list is the image's (wall clock).
    const mapping::ObstacleList list = obstacles_.update(&scan, t - sim_offset_s_);
    kestrel_msgs::msg::Scan scan_msg;
    mapping::msgs::to_msg(scan, &scan_msg);
    scan_pub_.publish(scan_msg);

    const bool stop = !o_.stop_file.empty() && std::filesystem::exists(o_.stop_file);
    if (stop != stopped_) spdlog::warn("perception/obstacles {} ({})", stop ? "stopped" : "resumed", o_.stop_file);
    stopped_ = stop;
    if (stop) return;
    kestrel_msgs::msg::ObstacleArray out;
    mapping::msgs::to_msg(list, &out);
    for (auto& o : out.obstacles()) o.inflation_m(static_cast<float>(o_.inflation_m));
    obstacles_pub_.publish(out);
    node_.health().count("obstacle_lists");
  }

  runtime::Node& node_;
  Options o_;
  sim::World world_;
  Eigen::Isometry3d T_body_camera_;
  mapping_sim::DepthScanBuilder builder_;
  mapping_sim::TruthObstacles obstacles_;
  runtime::Latest<sensor_msgs::msg::CameraInfo> info_;
  runtime::Publisher<kestrel_msgs::msg::Scan> scan_pub_;
  runtime::Publisher<kestrel_msgs::msg::ObstacleArray> obstacles_pub_;
  std::deque<PoseSample> truth_;
  double sim_offset_s_ = 0.0;
  std::deque<std::shared_ptr<sensor_msgs::msg::Image>> waiting_;
  std::vector<std::uint16_t> depth_;
  std::uint32_t frame_index_ = 0;
  bool stopped_ = false;
  runtime::Subscriber<kestrel_msgs::msg::SimTruth> truth_sub_;
  runtime::Subscriber<sensor_msgs::msg::Image> image_sub_;
};

}  // namespace

int main(int argc, char** argv) {
  std::string sim_config = runtime::find_config_dir() + "/sim.yaml";
  std::string scenario, seed, inflation = "0.2", stop_file;
  runtime::ComponentSpec spec;
  spec.name = "test-truth-perception-pub";
  spec.summary = "Truth-fed perception/scan and perception/obstacles at kestrel-sim's depth stamps (tests)";
  spec.has_config = false;
  spec.extra_flags = {{"--scenario", "kestrel-sim's scenario (name or file)", &scenario},
                      {"--seed", "kestrel-sim's seed (default: the scenario's)", &seed},
                      {"--sim-config", "kestrel-sim's parameter file (its camera: section gives the mount)", &sim_config},
                      {"--inflation-m", "inflation_m of every obstacle (perception's output.inflation_m), m", &inflation},
                      {"--stop-file", "publish no obstacle list while this file exists", &stop_file}};
  spec.start = [&](runtime::Node& node, const Config&) {
    if (scenario.empty()) throw ConfigError("--scenario is required");
    Options o;
    o.scenario = scenario;
    if (!seed.empty() && seed != "0") o.seed = static_cast<uint32_t>(std::stoul(seed));
    o.inflation_m = std::stod(inflation);
    o.stop_file = stop_file;
    Config c = Config::from_file(sim_config);
    const sim::DepthCameraConfig camera = sim::DepthCameraConfig::from_config(c.child("camera"));
    return std::make_shared<TruthPerception>(node, camera, o);
  };
  return runtime::run_component(argc, argv, spec);
}
