// kestrel-perception's process (perception issue, item 6): a thin DDS shell around
// kestrel::perception::Perception (paper §III).
//   in:  camera/depth/image_rect_raw (host-local), camera/depth/camera_info, vehicle/odometry
//   out: perception/obstacles, perception/scan (host-local), system/health ("perception")
//
// Threads. Fast DDS delivers every input on its own threads (Delivery::Immediate) and the
// callbacks never block on the pipeline: a depth image is copied into a one-slot mailbox
// (newest wins; a frame overwritten before the worker took it is counted as
// dropped_unprocessed), odometry goes into a queue, camera_info replaces the intrinsics. One
// worker thread owns the Perception object: it drains the odometry into the pose buffer, takes
// the newest frame and, when the frame's stamp is after the newest odometry, waits for the
// odometry sample after it (at most pose.max_gap_s: a later one could not bracket the stamp
// within the gap anyway), then processes and publishes. The node's loop only runs the 1 s
// timer that clears a stale error.
//
// Outputs carry the depth image's header.stamp exactly (integer nanoseconds end to end).
#pragma once

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "kestrel/common/camera.hpp"
#include "kestrel/common/config.hpp"
#include "kestrel/common/stats.hpp"
#include "kestrel/perception/perception.hpp"
#include "kestrel/runtime/node.hpp"
#include "kestrel/runtime/pubsub.hpp"
#include "kestrel_msgs/msg/ObstacleArray.h"
#include "kestrel_msgs/msg/Scan.h"
#include "nav_msgs/msg/Odometry.h"
#include "sensor_msgs/msg/CameraInfo.h"
#include "sensor_msgs/msg/Image.h"

namespace kestrel::perception {

class PerceptionProcess {
 public:
  // Throws ConfigError (one line naming file and key) for bad parameters.
  PerceptionProcess(runtime::Node& node, const Config& config);
  ~PerceptionProcess();  // stops the worker; logs the run's per-frame timing summary

 private:
  // A depth frame as it waits for the worker; buffers are swapped, not reallocated.
  struct Frame {
    std::int64_t stamp_ns = 0;
    std::uint32_t width = 0, height = 0, step = 0;
    std::vector<std::uint8_t> data;
    PinholeCamera camera;
    double received_steady_s = 0.0;
  };

  void on_image(const sensor_msgs::msg::Image& msg);
  void on_camera_info(const sensor_msgs::msg::CameraInfo& msg);
  void on_odometry(const nav_msgs::msg::Odometry& msg);
  void worker_loop();
  void process_frame(const Frame& frame);
  void publish_counters();
  // Counts under `counter` (if not empty) and reports the message as last_error, at most once a
  // second (a 30 Hz stream of bad frames is counted in full, logged once a second).
  void error(const std::string& counter, const std::string& message);
  void clear_stale_error();

  runtime::Node& node_;
  Perception perception_;
  double pose_wait_s_;
  runtime::Publisher<kestrel_msgs::msg::ObstacleArray> obstacles_pub_;
  runtime::Publisher<kestrel_msgs::msg::Scan> scan_pub_;

  // Shared between the DDS callbacks and the worker.
  std::mutex mutex_;
  std::condition_variable wake_;
  bool stop_ = false;
  bool mailbox_full_ = false;
  Frame mailbox_;
  std::vector<StampedPose> odometry_queue_;
  std::optional<PinholeCamera> camera_;
  SampleWindow arrival_age_ms_{1 << 16};  // depth stamp -> image received, for the exit summary

  // The worker's own.
  Frame work_;
  double newest_odometry_s_ = -1e300;
  uint64_t no_depth_frames_ = 0;  // frames without a single return since the last frame with one
  kestrel_msgs::msg::ObstacleArray obstacles_msg_;
  kestrel_msgs::msg::Scan scan_msg_;
  SampleWindow total_ms_{1 << 16};       // the run's per-frame processing times, for the exit summary
  SampleWindow cpu_ms_{1 << 16};
  SampleWindow stamp_to_publish_ms_{1 << 16};

  std::thread worker_;
  // Last: subscriptions start delivering once everything above exists.
  std::unique_ptr<runtime::Subscriber<sensor_msgs::msg::CameraInfo>> camera_info_sub_;
  std::unique_ptr<runtime::Subscriber<nav_msgs::msg::Odometry>> odometry_sub_;
  std::unique_ptr<runtime::Subscriber<sensor_msgs::msg::Image>> image_sub_;
};

}  // namespace kestrel::perception
