// kestrel-test-truth-scan-pub: a truth-fed stand-in for perception's scan output, for the map
// server's integration test until perception lands (map server issue: "its tests may feed
// those from the simulator's ground truth"). A real producer from real simulator frames:
//   camera/depth/image_rect_raw + camera/depth/camera_info (kestrel-sim)  -> depth, intrinsics
//   sim/truth (kestrel-sim)                                            -> the true vehicle pose,
//        interpolated to each image's stamp (position linear, attitude slerp)
//   the camera mount from the kestrel-sim parameter file (--sim-config, --sim-set)
// -> perception/scan: back-projected, ground cut, voxel-filtered exactly as
// kestrel_mapping_sim_feed's DepthScanBuilder does (perception's defaults). No obstacles are
// published. Frames and poses are paired by truth_depth_feed.hpp (its health counters).
#include <memory>

#include <spdlog/spdlog.h>

#include "kestrel/common/config.hpp"
#include "kestrel/evaluation/depth_scan.hpp"
#include "kestrel/common/paths.hpp"
#include "kestrel/runtime/component.hpp"
#include "kestrel/runtime/pubsub.hpp"
#include "kestrel/runtime/topics.hpp"
#include "kestrel/sim/depth_camera.hpp"
#include "kestrel_msgs/msg/Scan.h"
#include "map_messages.hpp"
#include "truth_depth_feed.hpp"
#include "test_program.hpp"

namespace {

using namespace kestrel;

class TruthScanPublisher {
 public:
  TruthScanPublisher(runtime::Node& node, const sim::DepthCameraConfig& camera)
      : node_(node),
        builder_(evaluation::DepthScanConfig{}),
        scan_pub_(node, topics::perception_scan),
        feed_(node, camera.T_body_camera, [this](const test::TruthDepthFrame& f) { process(f); }) {}

 private:
  void process(const test::TruthDepthFrame& f) {
    mapping::Scan scan;
    builder_.build(f.depth, f.camera, f.T_world_camera, frame_index_++, f.stamp_s, &scan);
    kestrel_msgs::msg::Scan out;
    mapping::msgs::to_msg(scan, &out);
    scan_pub_.publish(out);
    node_.health().count("scans");
  }

  runtime::Node& node_;
  evaluation::DepthScanBuilder builder_;
  runtime::Publisher<kestrel_msgs::msg::Scan> scan_pub_;
  std::uint32_t frame_index_ = 0;
  test::TruthDepthFeed feed_;  // last: delivers once everything above exists
};

}  // namespace

int main(int argc, char** argv) {
  std::string sim_config = kestrel::find_config_dir() + "/sim.yaml";
  std::string sim_set;
  return kestrel::test::run_program(
      argc, argv, "test-truth-scan-pub",
      "Truth-fed perception/scan from kestrel-sim's depth and truth (tests)",
      {{"--sim-config", "kestrel-sim's parameter file (its camera: section gives the mount)", &sim_config},
       {"--sim-set", "one override of that file, as kestrel-sim's --set (e.g. camera.extrinsic.translation_m=[0.1,0,1])",
        &sim_set}},
      [&](runtime::Node& node) {
        Config c = Config::from_file(sim_config);
        if (!sim_set.empty()) c.apply_override(sim_set);
        const sim::DepthCameraConfig camera = sim::DepthCameraConfig::from_config(c.child("camera"));
        return std::make_shared<TruthScanPublisher>(node, camera);
      });
}
