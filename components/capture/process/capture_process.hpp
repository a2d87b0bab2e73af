// kestrel-capture's process (capture issue, item 3): a thin shell around a DepthBackend.
//   out: camera/depth/image_rect_raw (sensor_msgs/Image 16UC1 mm, host-local), camera/depth/camera_info
//        (same stamp), vehicle/odometry (replay with replay.odometry.publish only)
//   health: frames_dropped and its parts, reconnects, stalls, skipped files; timings latency
//           (stamp -> published, live stamps only), late (replay behind schedule), publish
//   --record-dir DIR writes everything published into DIR (recording_format.hpp).
//
// Threads: the backend runs on a capture thread that also publishes (one writer per topic,
// no hand-over, no queue to overflow); stepped replay reads stdin on a thread of its own; the
// recorder writes on its own. The node's loop only runs the 1 Hz recorder report.
#pragma once

#include <atomic>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include "kestrel/capture/backend.hpp"
#include "kestrel/capture/capture_config.hpp"
#include "kestrel/capture/recorder.hpp"
#include "kestrel/common/config.hpp"
#include "kestrel/runtime/node.hpp"
#include "kestrel/runtime/pubsub.hpp"
#include "nav_msgs/msg/Odometry.h"
#include "sensor_msgs/msg/CameraInfo.h"
#include "sensor_msgs/msg/Image.h"
#include "step_input.hpp"

namespace kestrel::capture::process {

class CaptureProcess : public CaptureSink {
 public:
  // Throws ConfigError for bad parameters, a folder that cannot be replayed, a backend this build
  // lacks, or a record folder that cannot be used.
  CaptureProcess(runtime::Node& node, const Config& config, const std::string& record_dir);
  ~CaptureProcess() override;  // stops the backend, drains the recorder

  void on_frame(const DepthFrame& frame) override;
  void on_pose(const PoseSample& pose) override;
  void on_event(const CaptureEvent& event) override;

 private:
  void capture_loop();
  bool wait_for_subscriber();
  void report_recorder();

  runtime::Node& node_;
  CaptureConfig config_;
  std::unique_ptr<DepthBackend> backend_;
  std::unique_ptr<Recorder> recorder_;
  runtime::Publisher<sensor_msgs::msg::Image> image_pub_;
  runtime::Publisher<sensor_msgs::msg::CameraInfo> info_pub_;
  std::unique_ptr<runtime::Publisher<nav_msgs::msg::Odometry>> odometry_pub_;
  sensor_msgs::msg::Image image_;  // reused: its 814 KB buffer is allocated once
  bool live_stamps_ = false;       // stamps are system-clock times: latency is meaningful

  uint64_t recorder_errors_reported_ = 0;

  std::atomic<uint64_t> frames_published_{0};
  std::atomic<bool> stopping_{false};
  std::thread capture_thread_;
  std::unique_ptr<StepInput> steps_;  // last: steps go to a running backend
};

}  // namespace kestrel::capture::process
