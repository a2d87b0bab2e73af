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
// map onto the agents' clock through sim/truth (stamp − agents_time_s; the agents start walking
// when the vehicle enters OFFBOARD, not at the sim's t = 0). Frames and the camera's true
// pose (the mount of --sim-config) are paired by tests/integration/mapping/truth_depth_feed.hpp.
//
// --stop-file PATH: while that file exists no obstacle list is published (a perception whose
// tracker died; scans go on), so a test can watch the planner's stale-obstacle rule.
#include <filesystem>
#include <memory>
#include <optional>

#include <spdlog/spdlog.h>

#include "kestrel/common/config.hpp"
#include "kestrel/evaluation/depth_scan.hpp"
#include "kestrel/evaluation/truth_obstacles.hpp"
#include "kestrel/common/paths.hpp"
#include "kestrel/runtime/component.hpp"
#include "kestrel/runtime/pubsub.hpp"
#include "kestrel/runtime/topics.hpp"
#include "kestrel/sim/depth_camera.hpp"
#include "kestrel/sim/world.hpp"
#include "kestrel_msgs/msg/ObstacleArray.h"
#include "kestrel_msgs/msg/Scan.h"
#include "map_messages.hpp"
#include "truth_depth_feed.hpp"
#include "test_program.hpp"

namespace {

using namespace kestrel;

struct Options {
  std::string scenario;
  std::optional<uint32_t> seed;
  double inflation_m = 0.2;
  std::string stop_file;
};

class TruthPerception {
 public:
  TruthPerception(runtime::Node& node, const sim::DepthCameraConfig& camera, Options o)
      : node_(node),
        o_(std::move(o)),
        world_(sim::load_world(o_.scenario, o_.seed)),
        builder_(evaluation::DepthScanConfig{}),
        obstacles_(world_, evaluation::TruthObstacleConfig{}),
        scan_pub_(node, topics::perception_scan),
        obstacles_pub_(node, topics::perception_obstacles),
        feed_(node, camera.T_body_camera, [this](const test::TruthDepthFrame& f) { process(f); }) {
    spdlog::info("world {} (seed {}): {} agents", world_.spec().name, world_.seed(), world_.agent_count());
  }

 private:
  void process(const test::TruthDepthFrame& f) {
    mapping::Scan scan;
    builder_.build(f.depth, f.camera, f.T_world_camera, frame_index_++, f.stamp_s, &scan);
    // Agents at the frame's instant on their clock; every stamp of the list is the image's (wall clock).
    const mapping::ObstacleList list = obstacles_.update(&scan, f.agents_time_s);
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
  evaluation::DepthScanBuilder builder_;
  evaluation::TruthObstacles obstacles_;
  runtime::Publisher<kestrel_msgs::msg::Scan> scan_pub_;
  runtime::Publisher<kestrel_msgs::msg::ObstacleArray> obstacles_pub_;
  std::uint32_t frame_index_ = 0;
  bool stopped_ = false;
  test::TruthDepthFeed feed_;  // last: delivers once everything above exists
};

}  // namespace

int main(int argc, char** argv) {
  std::string sim_config = kestrel::find_config_dir() + "/sim.yaml";
  std::string scenario, seed, inflation = "0.2", stop_file;
  return kestrel::test::run_program(
      argc, argv, "test-truth-perception-pub",
      "Truth-fed perception/scan and perception/obstacles at kestrel-sim's depth stamps (tests)",
      {{"--scenario", "kestrel-sim's scenario (name or file)", &scenario},
       {"--seed", "kestrel-sim's seed (default: the scenario's)", &seed},
       {"--sim-config", "kestrel-sim's parameter file (its camera: section gives the mount)", &sim_config},
       {"--inflation-m", "inflation_m of every obstacle (perception's output.inflation_m), m", &inflation},
       {"--stop-file", "publish no obstacle list while this file exists", &stop_file}},
      [&](runtime::Node& node) {
        if (scenario.empty()) throw ConfigError("--scenario is required");
        Options o;
        o.scenario = scenario;
        if (!seed.empty() && seed != "0") o.seed = static_cast<uint32_t>(std::stoul(seed));
        o.inflation_m = std::stod(inflation);
        o.stop_file = stop_file;
        Config c = Config::from_file(sim_config);
        const sim::DepthCameraConfig camera = sim::DepthCameraConfig::from_config(c.child("camera"));
        return std::make_shared<TruthPerception>(node, camera, o);
      });
}
