#include "perception_process.hpp"

#include <chrono>
#include <cmath>
#include <sstream>

#include <spdlog/spdlog.h>

#include "kestrel/common/clock.hpp"
#include "kestrel/perception/perception_config.hpp"
#include "kestrel/runtime/convert.hpp"
#include "kestrel/runtime/topics.hpp"
#include "perception_messages.hpp"

namespace kestrel::perception {
namespace {

std::string stamp_text(std::int64_t ns) {
  std::ostringstream os;
  os.setf(std::ios::fixed);
  os.precision(3);
  os << 1e-9 * static_cast<double>(ns);
  return os.str();
}

runtime::SubscriberOptions immediate() { return runtime::SubscriberOptions{runtime::Delivery::Immediate, 0}; }

}  // namespace

PerceptionProcess::PerceptionProcess(runtime::Node& node, const Config& config)
    : node_(node),
      perception_(load_perception_config(config)),
      pose_wait_s_(perception_.config().pose_max_gap_s),
      obstacles_pub_(node, topics::perception_obstacles),
      scan_pub_(node, topics::perception_scan) {
  // The runtime rejects unread keys after start-up; checking here stops before any thread or
  // subscription exists, so a typo in the file leaves nothing half started.
  config.finish();
  worker_ = std::thread([this] { worker_loop(); });
  node_.every(std::chrono::seconds(1), [this] { clear_stale_error(); });

  camera_info_sub_ = std::make_unique<runtime::Subscriber<sensor_msgs::msg::CameraInfo>>(
      node, topics::depth_camera_info,
      runtime::Subscriber<sensor_msgs::msg::CameraInfo>::Callback(
          [this](const sensor_msgs::msg::CameraInfo& m, const runtime::SampleMeta&) { on_camera_info(m); }),
      immediate());
  odometry_sub_ = std::make_unique<runtime::Subscriber<nav_msgs::msg::Odometry>>(
      node, topics::odometry,
      runtime::Subscriber<nav_msgs::msg::Odometry>::Callback(
          [this](const nav_msgs::msg::Odometry& m, const runtime::SampleMeta&) { on_odometry(m); }),
      immediate());
  image_sub_ = std::make_unique<runtime::Subscriber<sensor_msgs::msg::Image>>(
      node, topics::depth_image,
      runtime::Subscriber<sensor_msgs::msg::Image>::Callback(
          [this](const sensor_msgs::msg::Image& m, const runtime::SampleMeta&) { on_image(m); }),
      immediate());

  const PerceptionConfig& c = perception_.config();
  spdlog::info("depth {}..{} m every {} px, voxel {} m, DBSCAN eps {} m / {} pts, delta {} s, v_d {} m/s; "
               "publishing {} tracks",
               c.projection.min_depth_m, c.projection.max_depth_m, c.projection.pixel_stride, c.filter.voxel_size_m,
               c.cluster.eps_m, c.cluster.min_points, c.classify.reference_delay_s, c.classify.voting.dynamic_speed_mps,
               c.output.publish == OutputConfig::Publish::kAll ? "all" : "dynamic");
}

PerceptionProcess::~PerceptionProcess() {
  image_sub_.reset();
  odometry_sub_.reset();
  camera_info_sub_.reset();
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  if (worker_.joinable()) worker_.join();
  const Percentiles total = total_ms_.summarize();
  const Percentiles cpu = cpu_ms_.summarize();
  const Percentiles lag = stamp_to_publish_ms_.summarize();
  const Percentiles arrival = arrival_age_ms_.summarize();  // the worker has stopped; the subscriptions are gone
  const PerceptionHealth& h = perception_.health();
  spdlog::info("at exit: {} images, {} frames processed, {} dropped by the pipeline, {} unprocessed, {} without "
               "camera_info; per frame total p50 {:.2f} / p99 {:.2f} / max {:.2f} ms (thread CPU p50 {:.2f} / p99 {:.2f} "
               "ms), depth stamp -> image here p50 {:.2f} / p99 {:.2f} ms -> published p50 {:.2f} / p99 {:.2f} ms over {} frames",
               node_.health().counter("images_received"), h.frames_processed, h.dropped_total(),
               node_.health().counter("dropped_unprocessed"), node_.health().counter("dropped_no_camera_info"), total.p50,
               total.p99, total.max, cpu.p50, cpu.p99, arrival.p50, arrival.p99, lag.p50, lag.p99, total.count);
}

// ---- DDS threads: copy, count, never wait for the pipeline ----

void PerceptionProcess::on_image(const sensor_msgs::msg::Image& msg) {
  runtime::Health& h = node_.health();
  h.count("images_received");
  // How old a frame is when it reaches us: the camera's (simulator's) render and transport share
  // of the depth-to-obstacles latency.
  const double age_ms = 1e-6 * static_cast<double>(runtime::now_ns() - runtime::to_ns(msg.header().stamp()));
  h.record_ms("depth_age_on_arrival", age_ms);
  const std::string why = msgs::depth_encoding_problem(msg);
  if (!why.empty()) {
    error("dropped_bad_encoding", "depth image " + stamp_text(runtime::to_ns(msg.header().stamp())) + ": " + why);
    return;
  }
  bool overwritten = false;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    arrival_age_ms_.add(age_ms);
    if (!camera_) {
      h.count("dropped_no_camera_info");
      return;
    }
    overwritten = mailbox_full_;
    mailbox_.stamp_ns = runtime::to_ns(msg.header().stamp());
    mailbox_.width = msg.width();
    mailbox_.height = msg.height();
    mailbox_.step = msg.step();
    mailbox_.data.assign(msg.data().begin(), msg.data().end());  // reuses the buffer's capacity
    mailbox_.camera = *camera_;
    mailbox_.received_steady_s = steady_s();
    mailbox_full_ = true;
  }
  if (overwritten) h.count("dropped_unprocessed");
  wake_.notify_one();
}

void PerceptionProcess::on_camera_info(const sensor_msgs::msg::CameraInfo& msg) {
  std::string why;
  const std::optional<PinholeCamera> camera = msgs::to_camera(msg, &why);
  if (!camera) {
    // Keep the intrinsics we have: one bad message does not make the camera unknown.
    error("camera_info_invalid", why);
    return;
  }
  bool changed = false;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    changed = !camera_ || camera_->width != camera->width || camera_->height != camera->height ||
              camera_->fx != camera->fx || camera_->fy != camera->fy || camera_->cx != camera->cx ||
              camera_->cy != camera->cy;
    camera_ = camera;
  }
  if (changed) {
    node_.health().count("camera_info_changes");
    spdlog::info("camera {}x{}, fx {} fy {} cx {} cy {} px", camera->width, camera->height, camera->fx, camera->fy,
                 camera->cx, camera->cy);
  }
}

void PerceptionProcess::on_odometry(const nav_msgs::msg::Odometry& msg) {
  node_.health().count("odometry_received");
  {
    std::lock_guard<std::mutex> lock(mutex_);
    odometry_queue_.push_back(msgs::to_pose(msg));
  }
  wake_.notify_one();
}

// ---- the worker: owns perception_ ----

void PerceptionProcess::worker_loop() {
  std::vector<StampedPose> odometry;
  bool have_frame = false;  // work_ holds a frame not yet processed
  for (;;) {
    {
      std::unique_lock<std::mutex> lock(mutex_);
      const auto ready = [&] { return stop_ || !odometry_queue_.empty() || (!have_frame && mailbox_full_); };
      if (have_frame) {
        const double wait_s = work_.received_steady_s + pose_wait_s_ - steady_s();
        if (wait_s > 0.0) wake_.wait_for(lock, std::chrono::duration<double>(wait_s), ready);
      } else {
        wake_.wait(lock, ready);
      }
      if (stop_) return;
      odometry.swap(odometry_queue_);
      if (!have_frame && mailbox_full_) {
        std::swap(work_, mailbox_);
        mailbox_full_ = false;
        have_frame = true;
      }
    }
    if (!odometry.empty()) {
      const PerceptionHealth& h = perception_.health();
      const std::uint64_t invalid = h.odometry_invalid, backwards = h.odometry_not_increasing;
      for (const StampedPose& p : odometry) {
        const std::uint64_t accepted = h.odometry_accepted;
        perception_.add_odometry(p);
        if (h.odometry_accepted > accepted) newest_odometry_s_ = p.stamp_s;
      }
      if (h.odometry_invalid > invalid) {
        error("", "vehicle/odometry: " + std::to_string(h.odometry_invalid - invalid) +
                      " sample(s) with a non-finite pose or a quaternion not of unit norm rejected");
      }
      if (h.odometry_not_increasing > backwards) {
        error("", "vehicle/odometry: " + std::to_string(h.odometry_not_increasing - backwards) +
                      " sample(s) not after the newest one rejected");
      }
      odometry.clear();
      publish_counters();
    }
    if (!have_frame) continue;
    // The odometry sample after the stamp is normally on its way (it is sent at 100 Hz, the
    // image took a few ms to render and send): wait for it rather than drop the frame as too new.
    const double stamp_s = 1e-9 * static_cast<double>(work_.stamp_ns);
    if (!(stamp_s <= newest_odometry_s_) && steady_s() < work_.received_steady_s + pose_wait_s_) continue;
    if (steady_s() - work_.received_steady_s > 1e-3) {
      node_.health().record_ms("odometry_wait", 1e3 * (steady_s() - work_.received_steady_s));
    }
    process_frame(work_);
    have_frame = false;
    publish_counters();
  }
}

void PerceptionProcess::process_frame(const Frame& f) {
  runtime::Health& health = node_.health();
  DepthImageView view;
  view.stamp_s = 1e-9 * static_cast<double>(f.stamp_ns);
  // Sizes beyond any camera's become 0, which the library's size check refuses.
  view.width = f.width <= 16384 ? static_cast<int>(f.width) : 0;
  view.height = f.height <= 16384 ? static_cast<int>(f.height) : 0;
  view.step_bytes = f.step;
  view.data = reinterpret_cast<const std::uint16_t*>(f.data.data());
  view.size_bytes = f.data.size();

  const FrameStatus status = perception_.process(view, f.camera);
  // A frame without a single return is what the camera gives on the ground (it sits in the floor
  // plane) or facing open space: counted every time, reported when such a run begins, and its
  // end logged, not every frame of it.
  if (status == FrameStatus::kNoDepth) {
    if (no_depth_frames_++ == 0) {
      error("", "depth frame " + stamp_text(f.stamp_ns) +
                    " dropped: no_depth (frames without a return are counted, not logged, until depth returns)");
    }
    return;
  }
  if (status == FrameStatus::kOk && no_depth_frames_ > 0) {
    spdlog::info("depth returns again after {} frames without any", no_depth_frames_);
    no_depth_frames_ = 0;
  }
  if (status != FrameStatus::kOk) {
    std::ostringstream why;
    why << "depth frame " << stamp_text(f.stamp_ns) << " dropped: " << to_string(status);
    if (status == FrameStatus::kImageSizeMismatch) {
      why << " (image " << f.width << "x" << f.height << ", step " << f.step << ", " << f.data.size()
          << " bytes; camera_info " << f.camera.width << "x" << f.camera.height << ")";
    } else if (status == FrameStatus::kPoseTooNew || status == FrameStatus::kPoseGap ||
               status == FrameStatus::kPoseTooOld || status == FrameStatus::kStampNotIncreasing) {
      why.setf(std::ios::fixed);
      why.precision(3);
      why << " (newest odometry " << newest_odometry_s_ << ")";
    }
    error("", why.str());
    return;
  }

  const double cpu0 = thread_cpu_ms();
  const auto t0 = SteadyClock::now();
  msgs::to_msg(perception_.obstacles(), f.stamp_ns, &obstacles_msg_);
  // The planner waits for obstacles; the map pairs them with the scan by frame_index in either order.
  const bool obstacles_ok = obstacles_pub_.publish(obstacles_msg_);
  msgs::to_msg(perception_.scan(), f.stamp_ns,
               msgs::max_ray_length_m(f.camera, perception_.config().projection.max_depth_m) + 0.01, &scan_msg_);
  const bool scan_ok = scan_pub_.publish(scan_msg_);
  const double publish_ms = ms_since(t0);
  const double publish_cpu_ms = thread_cpu_ms() - cpu0;
  if (!obstacles_ok || !scan_ok) error("publish_failed", "DDS refused to write perception/obstacles or perception/scan");

  const StageTimes& s = perception_.health().last;
  health.record_ms("project", s.project_ms);
  health.record_ms("filter", s.filter_ms);
  health.record_ms("cluster", s.cluster_ms);
  health.record_ms("track", s.track_ms);
  health.record_ms("classify", s.classify_ms);
  health.record_ms("output", s.output_ms);
  health.record_ms("publish", publish_ms);
  const double total = s.total_ms + publish_ms;
  const double cpu = perception_.health().last_cpu.total_ms + publish_cpu_ms;
  health.record_ms("total", total);
  health.record_ms("total_cpu", cpu);
  const double lag_ms = 1e-6 * static_cast<double>(runtime::now_ns() - f.stamp_ns);
  health.record_ms("stamp_to_publish", lag_ms);
  total_ms_.add(total);
  cpu_ms_.add(cpu);
  stamp_to_publish_ms_.add(lag_ms);
}

void PerceptionProcess::publish_counters() {
  runtime::Health& h = node_.health();
  for (const auto& [name, value] : perception_.health().counters()) h.set_counter(name, value);
}

void PerceptionProcess::error(const std::string& counter, const std::string& message) {
  node_.health().data_error(counter, message, steady_s());
}

void PerceptionProcess::clear_stale_error() {
  node_.health().clear_data_error_if_quiet(steady_s());  // Running again after 10 s without errors
}

}  // namespace kestrel::perception
