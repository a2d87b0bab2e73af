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
#include <optional>
#include <vector>

#include "kestrel/common/camera.hpp"
#include "kestrel/evaluation/truth_track.hpp"
#include "kestrel/runtime/pubsub.hpp"
#include "kestrel_msgs/msg/SimTruth.h"
#include "sensor_msgs/msg/CameraInfo.h"
#include "sensor_msgs/msg/Image.h"

namespace kestrel::test {

struct TruthDepthFrame {
  const std::uint16_t* depth;  // camera.width * camera.height millimetres, row major
  PinholeCamera camera;
  Eigen::Isometry3d T_world_camera;
  double stamp_s;        // the image's stamp (system clock)
  double agents_time_s;  // the same instant on the agents' clock (0 until they start walking)
};

class TruthDepthFeed {
 public:
  TruthDepthFeed(runtime::Node& node, const Eigen::Isometry3d& T_body_camera,
                 std::function<void(const TruthDepthFrame&)> on_frame);

 private:
  void on_truth(const kestrel_msgs::msg::SimTruth& m);
  void on_image(const sensor_msgs::msg::Image& m);
  void process(const sensor_msgs::msg::Image& m);

  runtime::Node& node_;
  Eigen::Isometry3d T_body_camera_;
  std::function<void(const TruthDepthFrame&)> on_frame_;
  runtime::Latest<sensor_msgs::msg::CameraInfo> info_;
  evaluation::TruthTrack truth_;
  // System-clock stamp minus the agents' clock, from the latest truth once they walk. The agents'
  // clock is not the sim clock: it starts when the vehicle enters OFFBOARD (sim agents_start), so
  // the world's agent_states() must be asked at agents_time_s, else every agent is placed
  // seconds ahead on its path and its points are taken for static ones.
  std::optional<double> agents_offset_s_;
  std::deque<std::shared_ptr<sensor_msgs::msg::Image>> waiting_;
  std::vector<std::uint16_t> depth_;
  // Last: they deliver once everything above exists.
  runtime::Subscriber<kestrel_msgs::msg::SimTruth> truth_sub_;
  runtime::Subscriber<sensor_msgs::msg::Image> image_sub_;
};

}  // namespace kestrel::test
