// kestrel-sim's depth frames with the camera's true pose at each frame's stamp, for the
// truth-fed stand-ins of perception (kestrel-test-truth-scan-pub, kestrel-test-truth-perception-
// pub). The vehicle pose of sim/truth is interpolated to the image stamp (position linear,
// attitude slerp) and times the camera mount. Images newer than the newest truth wait for it
// (at most 5); images whose stamp no pair of truth samples brackets within 0.1 s are dropped.
// Health counters: frames_no_pose, frames_no_camera_info, frames_malformed (not 16UC1 of the
// camera_info's size). Callbacks run on the node's loop thread.
#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <deque>
#include <functional>
#include <memory>
#include <vector>

#include "kestrel/common/camera.hpp"
#include "kestrel/runtime/pubsub.hpp"
#include "kestrel_msgs/msg/SimTruth.h"
#include "sensor_msgs/msg/CameraInfo.h"
#include "sensor_msgs/msg/Image.h"

namespace kestrel::test {

struct TruthDepthFrame {
  const std::uint16_t* depth;  // camera.width * camera.height millimetres, row major
  PinholeCamera camera;
  Eigen::Isometry3d T_world_camera;
  double stamp_s;     // the image's stamp (system clock)
  double sim_time_s;  // the same instant on the simulator's clock
};

class TruthDepthFeed {
 public:
  TruthDepthFeed(runtime::Node& node, const Eigen::Isometry3d& T_body_camera,
                 std::function<void(const TruthDepthFrame&)> on_frame);

 private:
  struct PoseSample {
    double stamp_s;
    Eigen::Vector3d position;
    Eigen::Quaterniond attitude;
  };
  void on_truth(const kestrel_msgs::msg::SimTruth& m);
  void on_image(const sensor_msgs::msg::Image& m);
  bool pose_at(double t, Eigen::Isometry3d* T_world_body) const;
  void process(const sensor_msgs::msg::Image& m);

  runtime::Node& node_;
  Eigen::Isometry3d T_body_camera_;
  std::function<void(const TruthDepthFrame&)> on_frame_;
  runtime::Latest<sensor_msgs::msg::CameraInfo> info_;
  std::deque<PoseSample> truth_;
  double sim_offset_s_ = 0.0;  // system-clock stamp minus sim time, from the latest truth
  std::deque<std::shared_ptr<sensor_msgs::msg::Image>> waiting_;
  std::vector<std::uint16_t> depth_;
  // Last: they deliver once everything above exists.
  runtime::Subscriber<kestrel_msgs::msg::SimTruth> truth_sub_;
  runtime::Subscriber<sensor_msgs::msg::Image> image_sub_;
};

}  // namespace kestrel::test
