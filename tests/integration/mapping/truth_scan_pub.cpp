// kestrel-test-truth-scan-pub: a truth-fed stand-in for perception's scan output, for the map
// server's integration test until perception lands (map server issue: "its tests may feed
// those from the simulator's ground truth"). A real producer from real simulator frames:
//   camera/depth/image_rect_raw + camera/depth/camera_info (kestrel-sim)  -> depth, intrinsics
//   sim/truth (kestrel-sim)                                            -> the true vehicle pose,
//        interpolated to each image's stamp (position linear, attitude slerp)
//   the camera mount from the kestrel-sim parameter file (--sim-config, --sim-set)
// -> perception/scan: back-projected, ground cut, voxel-filtered exactly as
// kestrel_mapping_sim_feed's DepthScanBuilder does (perception's defaults). No obstacles are
// published. Images whose stamp no pair of truth samples brackets within 0.1 s are dropped
// and counted (health: frames_no_pose); images newer than the newest truth wait for it.
#include <cstring>
#include <deque>
#include <memory>

#include <spdlog/spdlog.h>

#include "kestrel/common/config.hpp"
#include "kestrel/mapping_sim/depth_scan.hpp"
#include "kestrel/runtime/component.hpp"
#include "kestrel/runtime/convert.hpp"
#include "kestrel/runtime/pubsub.hpp"
#include "kestrel/runtime/topics.hpp"
#include "kestrel/sim/depth_camera.hpp"
#include "kestrel_msgs/msg/Scan.h"
#include "kestrel_msgs/msg/SimTruth.h"
#include "map_messages.hpp"
#include "sensor_msgs/msg/CameraInfo.h"
#include "sensor_msgs/msg/Image.h"

namespace {

using namespace kestrel;

constexpr double kMaxBracket_s = 0.1;  // widest truth gap an image's pose may be interpolated across
constexpr std::size_t kMaxWaiting = 5;

struct PoseSample {
  double stamp_s;
  Eigen::Vector3d position;
  Eigen::Quaterniond attitude;
};

class TruthScanPublisher {
 public:
  TruthScanPublisher(runtime::Node& node, const sim::DepthCameraConfig& camera)
      : node_(node),
        T_body_camera_(camera.T_body_camera),
        builder_(mapping_sim::DepthScanConfig{}),
        info_(node, topics::depth_camera_info),
        scan_pub_(node, topics::perception_scan),
        truth_sub_(node, topics::sim_truth, [this](const kestrel_msgs::msg::SimTruth& m) { on_truth(m); }),
        image_sub_(node, topics::depth_image, [this](const sensor_msgs::msg::Image& m) { on_image(m); }) {}

 private:
  void on_truth(const kestrel_msgs::msg::SimTruth& m) {
    const Eigen::Isometry3d T = runtime::from_msg(m.vehicle_pose());
    truth_.push_back({runtime::to_seconds(m.header().stamp()), T.translation(), Eigen::Quaterniond(T.linear())});
    while (truth_.size() > 300) truth_.pop_front();  // 10 s at 30 Hz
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
      node_.health().report_error("depth image is not 16UC1 of the camera_info's size");
      return;
    }
    const double t = runtime::to_seconds(m.header().stamp());
    Eigen::Isometry3d T_world_body;
    if (!pose_at(t, &T_world_body)) {
      node_.health().count("frames_no_pose");
      return;
    }
    depth_.resize(static_cast<std::size_t>(camera.width) * camera.height);
    std::memcpy(depth_.data(), m.data().data(), depth_.size() * 2);  // little endian, as the message says
    mapping::Scan scan;
    builder_.build(depth_.data(), camera, T_world_body * T_body_camera_, frame_index_++, t, &scan);
    kestrel_msgs::msg::Scan out;
    mapping::msgs::to_msg(scan, &out);
    scan_pub_.publish(out);
    node_.health().count("scans");
  }

  runtime::Node& node_;
  Eigen::Isometry3d T_body_camera_;
  mapping_sim::DepthScanBuilder builder_;
  runtime::Latest<sensor_msgs::msg::CameraInfo> info_;
  runtime::Publisher<kestrel_msgs::msg::Scan> scan_pub_;
  std::deque<PoseSample> truth_;
  std::deque<std::shared_ptr<sensor_msgs::msg::Image>> waiting_;
  std::vector<std::uint16_t> depth_;
  std::uint32_t frame_index_ = 0;
  runtime::Subscriber<kestrel_msgs::msg::SimTruth> truth_sub_;
  runtime::Subscriber<sensor_msgs::msg::Image> image_sub_;
};

}  // namespace

int main(int argc, char** argv) {
  std::string sim_config = runtime::find_config_dir() + "/sim.yaml";
  std::string sim_set;
  runtime::ComponentSpec spec{
      "test-truth-scan-pub", "Truth-fed perception/scan from kestrel-sim's depth and truth (tests)",
      [&](runtime::Node& node, const Config&) {
        Config c = Config::from_file(sim_config);
        if (!sim_set.empty()) c.apply_override(sim_set);
        const sim::DepthCameraConfig camera = sim::DepthCameraConfig::from_config(c.child("camera"));
        return std::make_shared<TruthScanPublisher>(node, camera);
      },
      false,
      {{"--sim-config", "kestrel-sim's parameter file (its camera: section gives the mount)", &sim_config},
       {"--sim-set", "one override of that file, as kestrel-sim's --set (e.g. camera.extrinsic.translation_m=[0.1,0,1])",
        &sim_set}},
      "kestrel-test-truth-scan-pub"};
  return runtime::run_component(argc, argv, spec);
}
