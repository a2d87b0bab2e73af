#include "capture_process.hpp"

#include <chrono>

#include <spdlog/spdlog.h>

#include "capture_messages.hpp"
#include "kestrel/common/clock.hpp"
#include "kestrel/runtime/topics.hpp"

namespace kestrel::capture::process {
namespace {

constexpr double kReportPeriodS = 1.0; // problems are all counted, reported (and logged) at most this often
constexpr double kMatchSettleS = 0.5;  // after the readers matched: time for them to match this writer back
constexpr double kExitLingerS = 0.5;   // replay.at_end exit: time for the last samples to reach the readers

bool is_frame_drop(const std::string& counter) {
  return counter == "frames_dropped_device" || counter.rfind("frames_skipped_", 0) == 0;
}

}  // namespace

CaptureProcess::CaptureProcess(runtime::Node& node, const Config& config, const std::string& record_dir)
    : node_(node),
      config_(CaptureConfig::from_config(config)),
      backend_(make_backend(config_, config)),
      image_pub_(node, topics::depth_image),
      info_pub_(node, topics::depth_camera_info) {
  live_stamps_ = config_.backend == BackendKind::kRealSense || config_.replay.stamps == StampMode::kShifted;
  if (config_.backend == BackendKind::kReplay && config_.replay.publish_odometry) {
    odometry_pub_ = std::make_unique<runtime::Publisher<nav_msgs::msg::Odometry>>(node, topics::odometry);
  }
  if (!record_dir.empty()) {
    RecorderConfig rc = config_.record;
    rc.dir = record_dir;
    rc.source = backend_->describe();
    try {
      recorder_ = std::make_unique<Recorder>(rc);
    } catch (const std::exception& e) {
      throw ConfigError(std::string("--record-dir: ") + e.what());
    }
    node_.every(std::chrono::seconds(1), [this] { report_recorder(); });
    spdlog::info("recording into '{}'", record_dir);
  }
  for (const char* c : {"frames_dropped", "reconnects", "stalls"}) node_.health().set_counter(c, 0);
  spdlog::info("{}", backend_->describe());
  capture_thread_ = std::thread([this] { capture_loop(); });
  if (config_.backend == BackendKind::kReplay && config_.replay.pacing == ReplayPacing::kStepped) {
    spdlog::info("stepped replay: one frame per line on stdin (a number for that many, q to quit)");
    steps_ = std::make_unique<StepInput>([this](int n) { backend_->step(n); }, [this] { node_.request_stop(0); });
  }
}

CaptureProcess::~CaptureProcess() {
  stopping_ = true;
  steps_.reset();
  backend_->stop();
  if (capture_thread_.joinable()) capture_thread_.join();
  runtime::Health& h = node_.health();
  std::string problems;
  for (const char* c : {"frames_dropped_device", "frames_skipped_missing", "frames_skipped_corrupt", "frames_skipped_format",
                        "frames_publish_failed", "index_lines_unparsable", "index_lines_out_of_order", "reconnects",
                        "stalls", "disconnects"}) {
    if (h.counter(c) > 0) problems += std::string(", ") + c + " " + std::to_string(h.counter(c));
  }
  spdlog::info("published {} frames{}", frames_published_.load(), problems);
  if (recorder_) {
    recorder_->close();
    report_recorder();
    const RecorderStats s = recorder_->stats();
    spdlog::info("recording '{}' closed: {} frames, {} poses written; {} frames dropped, {} write errors",
                 recorder_->dir(), s.frames_written, s.poses_written, s.frames_dropped, s.write_errors);
  }
}

bool CaptureProcess::wait_for_subscriber() {
  if (config_.backend != BackendKind::kReplay || config_.wait_for_subscriber_s <= 0.0) return true;
  // Every topic this replay publishes, so that a reader started alongside misses nothing.
  auto matched = [this] {
    return image_pub_.matched_subscribers() > 0 && info_pub_.matched_subscribers() > 0 &&
           (!odometry_pub_ || odometry_pub_->matched_subscribers() > 0);
  };
  const double until = steady_s() + config_.wait_for_subscriber_s;
  while (!stopping_ && !matched() && steady_s() < until) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  if (stopping_) return false;
  if (matched()) {
    // Matching is seen by each side on its own: the writer knows the reader before the reader has
    // matched the writer, and a best-effort reader drops samples from a writer it does not know yet.
    const double settle_until = steady_s() + kMatchSettleS;
    while (!stopping_ && steady_s() < settle_until) std::this_thread::sleep_for(std::chrono::milliseconds(10));
    spdlog::info("subscribers matched; playing");
  } else {
    spdlog::warn("not every published topic has a subscriber after {} s (replay.wait_for_subscriber_s); playing anyway",
                 config_.wait_for_subscriber_s);
  }
  return true;
}

void CaptureProcess::capture_loop() {
  if (!wait_for_subscriber()) return;
  RunEnd end = RunEnd::kStopped;
  try {
    end = backend_->run(*this);
  } catch (const std::exception& e) {
    // A backend reports data problems as events; an exception here is a bug. Say so and stop.
    spdlog::error("capture backend failed: {}", e.what());
    node_.health().report_error(std::string("capture backend failed: ") + e.what());
    node_.request_stop(1);
    return;
  }
  if (end == RunEnd::kEndOfData) {
    if (config_.exit_at_end) {
      // Best-effort samples still on their way are lost when the participant goes: the last frame
      // was, now and then, before this pause.
      const double linger_until = steady_s() + kExitLingerS;
      while (!stopping_ && steady_s() < linger_until) std::this_thread::sleep_for(std::chrono::milliseconds(10));
      spdlog::info("replay finished; exiting (replay.at_end: exit)");
      node_.request_stop(0);
    } else {
      spdlog::info("replay finished; idle (replay.at_end: idle)");
    }
  }
}

void CaptureProcess::on_frame(const DepthFrame& frame) {
  const auto t0 = SteadyClock::now();
  fill_image(frame, config_.frame_id, &image_);
  const bool image_ok = image_pub_.publish(image_);
  const bool info_ok = info_pub_.publish(make_camera_info(frame.camera, frame.stamp_ns, config_.frame_id));
  runtime::Health& h = node_.health();
  h.record_ms("publish", ms_since(t0));
  if (live_stamps_) h.record_ms("latency", 1e-6 * static_cast<double>(runtime::now_ns() - frame.stamp_ns));
  if (config_.backend == BackendKind::kReplay && config_.replay.pacing == ReplayPacing::kRecorded) {
    h.record_ms("late", 1e-6 * static_cast<double>(frame.late_ns));
  }
  if (!image_ok || !info_ok) {
    h.count("frames_dropped");
    h.count("frames_publish_failed");
  }
  ++frames_published_;
  if (recorder_) recorder_->push(frame);
  h.clear_data_error_if_quiet(steady_s());  // running again after 10 s without problems
}

void CaptureProcess::on_pose(const PoseSample& pose) {
  if (odometry_pub_) odometry_pub_->publish(make_odometry(pose));
  if (recorder_) recorder_->push(pose);
}

void CaptureProcess::on_event(const CaptureEvent& e) {
  runtime::Health& h = node_.health();
  bool first_of_kind = false;
  if (!e.counter.empty()) {
    first_of_kind = h.counter(e.counter) == 0;
    h.count(e.counter, e.count);
    if (is_frame_drop(e.counter)) h.count("frames_dropped", e.count);
  }
  if (!e.problem) {
    spdlog::info("{}", e.message);
    return;
  }
  // Counted above (an event may stand for several); data_error also counts "errors" and reports
  // (and logs) at most once per kReportPeriodS.
  const bool reported = h.data_error("", e.message, steady_s(), kReportPeriodS);
  if (first_of_kind && !reported) spdlog::warn("{}", e.message);  // the first of each kind is always logged
}

void CaptureProcess::report_recorder() {
  const RecorderStats s = recorder_->stats();
  runtime::Health& h = node_.health();
  h.set_counter("record_frames_written", s.frames_written);
  h.set_counter("record_frames_dropped", s.frames_dropped);
  h.set_counter("record_write_errors", s.write_errors);
  if (s.write_errors > recorder_errors_reported_) {
    recorder_errors_reported_ = s.write_errors;
    h.report_error("recording: " + s.last_error);
  }
}

}  // namespace kestrel::capture::process
