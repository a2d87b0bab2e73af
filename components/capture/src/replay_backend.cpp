#include "kestrel/capture/replay_backend.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>

#include "kestrel/capture/depth_png.hpp"
#include "kestrel/capture/recording_format.hpp"
#include "kestrel/capture/tum_dataset.hpp"

namespace kestrel::capture {
namespace {

namespace fs = std::filesystem;

// Poses farther than this outside the depth frames' time span are not needed to interpolate a
// frame's pose and are not played (motion capture often runs long before and after the camera).
constexpr int64_t kPoseMarginNs = 1'000'000'000;

class SteadyWaiter : public ReplayWaiter {
 public:
  int64_t elapsed_ns() override {
    return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now() - t0_).count();
  }
  int64_t system_now_ns() override {
    return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::system_clock::now().time_since_epoch())
        .count();
  }
  bool wait_until(int64_t t_ns) override {
    std::unique_lock<std::mutex> lock(mutex_);
    cv_.wait_until(lock, t0_ + std::chrono::nanoseconds(t_ns), [this] { return interrupted_; });
    return !interrupted_;
  }
  void interrupt() override {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      interrupted_ = true;
    }
    cv_.notify_all();
  }

 private:
  const std::chrono::steady_clock::time_point t0_ = std::chrono::steady_clock::now();
  std::mutex mutex_;
  std::condition_variable cv_;
  bool interrupted_ = false;
};

const char* format_name(ReplayFormat f) {
  switch (f) {
    case ReplayFormat::kTum: return "tum";
    case ReplayFormat::kKestrel: return "kestrel";
    case ReplayFormat::kMcap: return "mcap";
    case ReplayFormat::kAuto: break;
  }
  return "auto";
}

std::string first_problem(const std::vector<IndexProblem>& problems) {
  return problems.empty() ? std::string("the file has no data lines")
                          : std::to_string(problems.size()) + " lines skipped; first: " + problems.front().message;
}

}  // namespace

std::unique_ptr<ReplayWaiter> make_steady_waiter() { return std::make_unique<SteadyWaiter>(); }

void ReplayConfig::validate() const {
  if (path.empty()) throw std::invalid_argument("path: empty (the folder to replay)");
  if (!(rate_factor > 0.0 && rate_factor <= 100.0)) throw std::invalid_argument("rate_factor: must be in (0, 100]");
  if (!(tum_depth_units_per_metre > 0.0) || !std::isfinite(tum_depth_units_per_metre)) {
    throw std::invalid_argument("tum.depth_units_per_metre: must be positive");
  }
  const PinholeCamera& c = tum_camera.pinhole;
  if (c.width <= 0 || c.height <= 0 || !(c.fx > 0.0) || !(c.fy > 0.0)) {
    throw std::invalid_argument("tum.camera: width, height, fx and fy must be positive");
  }
  if (!(odometry_lead_s >= 0.0 && odometry_lead_s <= 1.0)) throw std::invalid_argument("odometry.lead_s: must be in [0, 1]");
}

ReplayBackend::ReplayBackend(ReplayConfig config, std::unique_ptr<ReplayWaiter> waiter)
    : config_(std::move(config)), waiter_(waiter ? std::move(waiter) : make_steady_waiter()) {
  config_.validate();
  const std::string& root = config_.path;
  std::error_code ec;
  if (!fs::exists(root, ec)) throw ReplayError("replay folder '" + root + "' does not exist");
  format_ = config_.format;
  if (format_ == ReplayFormat::kAuto && fs::is_regular_file(root, ec) && is_mcap_file(root)) format_ = ReplayFormat::kMcap;
  if (format_ != ReplayFormat::kMcap && !fs::is_directory(root, ec)) {
    throw ReplayError("replay folder '" + root + "' is not a folder");
  }
  if (format_ == ReplayFormat::kAuto) {
    const bool tum = fs::exists(root + "/depth.txt", ec);
    const bool kestrel = fs::exists(root + "/" + kRecordingMetaFile, ec);
    if (tum && kestrel) {
      throw ReplayError("replay folder '" + root + "' holds both depth.txt and " + kRecordingMetaFile +
                        "; set replay.format to tum or kestrel");
    }
    if (!tum && !kestrel) {
      throw ReplayError("replay folder '" + root + "' holds neither depth.txt (TUM layout) nor " +
                        kRecordingMetaFile + " (a Kestrel recording)");
    }
    format_ = tum ? ReplayFormat::kTum : ReplayFormat::kKestrel;
  }
  if (format_ == ReplayFormat::kTum) {
    load_tum();
  } else if (format_ == ReplayFormat::kMcap) {
    load_mcap();
  } else {
    load_kestrel();
  }
  build_schedule();
}

ReplayBackend::~ReplayBackend() = default;

void ReplayBackend::load_tum() {
  const std::string root = config_.path;
  const std::string index = root + "/depth.txt";
  std::vector<TumDepthEntry> entries;
  try {
    entries = read_tum_depth_index(index, &problems_);
  } catch (const std::runtime_error& e) {
    throw ReplayError(e.what());
  }
  if (entries.empty()) throw ReplayError(index + ": no usable frame line (" + first_problem(problems_) + ")");
  for (const auto& e : entries) frames_.push_back({e.stamp_ns, e.file, e.where, config_.tum_camera});
  units_ = std::make_unique<DepthUnitConverter>(config_.tum_depth_units_per_metre);
  source_ = "groundtruth.txt";
  if (config_.publish_odometry) {
    const std::string gt = root + "/groundtruth.txt";
    std::vector<TumPose> poses;
    try {
      poses = read_tum_trajectory(gt, &problems_);
    } catch (const std::runtime_error& e) {
      throw ReplayError(std::string(e.what()) + " (replay.odometry.publish is true)");
    }
    if (poses.empty()) throw ReplayError(gt + ": no usable pose line");
    poses_ = groundtruth_to_odometry(poses, config_.groundtruth);
  }
}

void ReplayBackend::load_kestrel() {
  const std::string root = config_.path;
  Recording rec;
  try {
    rec = read_recording(root, &problems_);
  } catch (const std::runtime_error& e) {
    throw ReplayError(e.what());
  }
  if (rec.frames.empty()) {
    throw ReplayError(root + "/" + kRecordingDepthIndex + ": no usable frame row (" + first_problem(problems_) + ")");
  }
  for (auto& r : rec.frames) frames_.push_back({r.stamp_ns, r.file, r.where, r.camera});
  units_ = std::make_unique<DepthUnitConverter>(1000.0);
  source_ = kRecordingOdometryIndex;
  if (config_.publish_odometry) {
    if (rec.poses.empty()) {
      throw ReplayError(root + "/" + kRecordingOdometryIndex +
                        ": missing or without usable rows (replay.odometry.publish is true)");
    }
    poses_ = std::move(rec.poses);
  }
}

void ReplayBackend::load_mcap() {
  try {
    mcap_ = std::make_unique<McapDepthSource>(config_.path, config_.publish_odometry, &problems_);
  } catch (const std::runtime_error& e) {
    throw ReplayError(e.what());
  }
  const auto& frames = mcap_->frames();
  if (frames.empty()) throw ReplayError(config_.path + ": no depth frame decodes (" + first_problem(problems_) + ")");
  for (std::size_t i = 0; i < frames.size(); ++i) {
    frames_.push_back({frames[i].stamp_ns, "", frames[i].where, frames[i].camera, i});
  }
  units_ = std::make_unique<DepthUnitConverter>(1000.0);  // recorded as published: millimetres
  source_ = "vehicle/odometry";
  if (config_.publish_odometry) poses_ = mcap_->poses();
}

void ReplayBackend::build_schedule() {
  const int64_t first_frame = frames_.front().recorded_ns;
  const int64_t last_frame = frames_.back().recorded_ns;
  std::vector<PoseSample> kept;
  for (const auto& p : poses_) {
    if (p.stamp_ns >= first_frame - kPoseMarginNs && p.stamp_ns <= last_frame + kPoseMarginNs) kept.push_back(p);
  }
  poses_ = std::move(kept);
  if (config_.publish_odometry && poses_.empty()) {
    throw ReplayError("replay folder '" + config_.path + "': no pose within 1 s of the depth frames' time span");
  }
  int64_t origin = first_frame, last = last_frame;
  if (!poses_.empty()) {
    origin = std::min(origin, poses_.front().stamp_ns);
    last = std::max(last, poses_.back().stamp_ns);
  }
  std::vector<int64_t> stamps;
  stamps.reserve(frames_.size());
  for (const auto& f : frames_) stamps.push_back(f.recorded_ns);
  timeline_ = std::make_unique<ReplayTimeline>(origin, last - origin + nominal_interval_ns(stamps), config_.rate_factor);

  const int64_t lead_ns = std::llround(config_.odometry_lead_s * 1e9);
  schedule_.clear();
  for (std::size_t i = 0; i < poses_.size(); ++i) {
    schedule_.push_back({true, i, timeline_->due_ns(poses_[i].stamp_ns, 0) - lead_ns});
  }
  for (std::size_t i = 0; i < frames_.size(); ++i) {
    schedule_.push_back({false, i, timeline_->due_ns(frames_[i].recorded_ns, 0)});
  }
  // In due order; a pose due together with a frame goes first (it is what the frame's pose lookup needs).
  std::stable_sort(schedule_.begin(), schedule_.end(), [](const Item& a, const Item& b) {
    return a.order_ns != b.order_ns ? a.order_ns < b.order_ns : (a.is_pose && !b.is_pose);
  });
}

std::string ReplayBackend::describe() const {
  std::string s = "replay of '" + config_.path + "' (" + format_name(format_) + " layout, " +
                  std::to_string(frames_.size()) + " frames";
  if (config_.pacing == ReplayPacing::kStepped) {
    s += ", stepped";
  } else {
    char rate[32];
    std::snprintf(rate, sizeof rate, "%gx", config_.rate_factor);
    s += std::string(", ") + rate + " recorded speed";
  }
  if (config_.loop) s += ", looping";
  s += config_.stamps == StampMode::kRecorded ? ", recorded stamps" : ", shifted stamps";
  if (!poses_.empty()) s += ", odometry from " + source_ + " (" + std::to_string(poses_.size()) + " poses)";
  if (!problems_.empty()) s += ", " + std::to_string(problems_.size()) + " index lines skipped";
  return s + ")";
}

bool ReplayBackend::load_frame(const Entry& e, DepthFrame* frame, CaptureSink& sink) {
  if (mcap_) {
    const std::string why = mcap_->load(e.mcap_frame, &frame->depth_mm);
    if (!why.empty()) {
      sink.on_event({"frames_skipped_corrupt", why});
      return false;
    }
    frame->camera = e.camera;
    frame->origin = e.where;
    return true;
  }
  const std::string path = config_.path + "/" + e.file;
  DepthPng png = read_depth_png(path);
  switch (png.status) {
    case PngStatus::kOk:
      break;
    case PngStatus::kMissing:
    case PngStatus::kUnreadable:
      sink.on_event({"frames_skipped_missing", e.where + ": " + png.message});
      return false;
    case PngStatus::kCorrupt:
      sink.on_event({"frames_skipped_corrupt", e.where + ": " + png.message});
      return false;
    case PngStatus::kWrongFormat:
      sink.on_event({"frames_skipped_format", e.where + ": " + png.message});
      return false;
  }
  const PinholeCamera& c = e.camera.pinhole;
  if (png.width != c.width || png.height != c.height) {
    sink.on_event({"frames_skipped_format", e.where + ": " + path + ": " + std::to_string(png.width) + "x" +
                                                std::to_string(png.height) + " image, the camera is " +
                                                std::to_string(c.width) + "x" + std::to_string(c.height)});
    return false;
  }
  frame->camera = e.camera;
  frame->origin = e.file;
  frame->depth_mm.resize(png.pixels.size());
  const std::size_t out = units_->convert(png.pixels.data(), png.pixels.size(), frame->depth_mm.data());
  if (out > 0) {
    sink.on_event({"pixels_out_of_range", e.where + ": " + std::to_string(out) +
                                              " pixels deeper than 65.535 m set to 0 (invalid)", true, out});
  }
  return true;
}

bool ReplayBackend::wait_for_step() {
  std::unique_lock<std::mutex> lock(step_mutex_);
  waiting_for_step_ = true;
  step_cv_.wait(lock, [this] { return stop_.load() || step_credits_ > 0; });
  waiting_for_step_ = false;
  if (stop_) return false;
  --step_credits_;
  return true;
}

bool ReplayBackend::step(int frames) {
  if (config_.pacing != ReplayPacing::kStepped) return false;
  {
    std::lock_guard<std::mutex> lock(step_mutex_);
    step_credits_ += std::max(0, frames);
  }
  step_cv_.notify_all();
  return true;
}

void ReplayBackend::stop() {
  stop_ = true;
  {
    std::lock_guard<std::mutex> lock(step_mutex_);
  }
  step_cv_.notify_all();
  waiter_->interrupt();
}

RunEnd ReplayBackend::run(CaptureSink& sink) {
  for (const auto& p : problems_) sink.on_event({p.counter, p.message});
  const int64_t start_system_ns = waiter_->system_now_ns();
  const int64_t t0 = waiter_->elapsed_ns();  // due offsets count from here
  const int64_t lead_ns = std::llround(config_.odometry_lead_s * 1e9);
  const bool stepped = config_.pacing == ReplayPacing::kStepped;
  uint64_t sequence = 0;
  DepthFrame frame;
  for (int pass = 0;; ++pass) {
    for (const Item& item : schedule_) {
      if (stop_) return RunEnd::kStopped;
      if (item.is_pose) {
        PoseSample pose = poses_[item.index];
        const int64_t recorded = pose.stamp_ns;
        if (!stepped && !waiter_->wait_until(t0 + timeline_->due_ns(recorded, pass) - lead_ns)) return RunEnd::kStopped;
        pose.stamp_ns = timeline_->stamp_ns(recorded, pass, config_.stamps, start_system_ns);
        sink.on_pose(pose);
        continue;
      }
      const Entry& e = frames_[item.index];
      if (!load_frame(e, &frame, sink)) continue;  // counted; a step is spent only on a frame that goes out
      const int64_t due = t0 + timeline_->due_ns(e.recorded_ns, pass);
      if (stepped ? !wait_for_step() : !waiter_->wait_until(due)) return RunEnd::kStopped;
      frame.sequence = sequence++;
      frame.stamp_ns = timeline_->stamp_ns(e.recorded_ns, pass, config_.stamps, start_system_ns);
      frame.captured_ns = waiter_->system_now_ns();
      frame.late_ns = stepped ? 0 : std::max<int64_t>(0, waiter_->elapsed_ns() - due);
      sink.on_frame(frame);
    }
    if (!config_.loop) return RunEnd::kEndOfData;
    sink.on_event({"loops", "replay of '" + config_.path + "' starts pass " + std::to_string(pass + 2), false});
  }
}

}  // namespace kestrel::capture
