#include "kestrel/capture/recorder.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <stdexcept>

#include "kestrel/capture/depth_png.hpp"
#include "kestrel/capture/recording_format.hpp"

namespace kestrel::capture {
namespace {

namespace fs = std::filesystem;

constexpr std::size_t kMaxQueuedPoses = 10000;  // 100 s at 100 Hz: poses are small

std::string utc_now() {
  const std::time_t t = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

// A YAML double-quoted scalar.
std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

}  // namespace

Recorder::Recorder(RecorderConfig config) : config_(std::move(config)) {
  if (config_.png_compression < 0 || config_.png_compression > 9) {
    throw std::invalid_argument("record.png_compression must be in [0, 9]");
  }
  if (config_.queue_frames < 1) throw std::invalid_argument("record.queue_frames must be >= 1");
  const std::string& dir = config_.dir;
  std::error_code ec;
  if (fs::exists(dir + "/" + kRecordingDepthIndex, ec) || fs::exists(dir + "/" + kRecordingMetaFile, ec)) {
    throw std::runtime_error("record folder '" + dir + "' already holds a recording; give a new folder");
  }
  fs::create_directories(dir + "/" + kRecordingFramesDir, ec);
  if (ec) throw std::runtime_error("record folder '" + dir + "': cannot create: " + ec.message());
  {
    std::ofstream meta(dir + "/" + kRecordingMetaFile);
    meta << "# A Kestrel depth recording (components/capture/README.md, \"Recording layout\").\n"
         << "format: kestrel-depth\nversion: 1\ndepth_unit: mm\nsource: " << quoted(config_.source)
         << "\ncreated_utc: " << quoted(utc_now()) << "\n";
    if (!meta) throw std::runtime_error(dir + "/" + kRecordingMetaFile + ": cannot write: " + std::strerror(errno));
  }
  depth_index_.open(dir + "/" + kRecordingDepthIndex);
  if (!depth_index_) throw std::runtime_error(dir + "/" + kRecordingDepthIndex + ": cannot create");
  depth_index_ << depth_index_header() << "\n" << std::flush;
  writer_ = std::thread([this] { writer_loop(); });
}

Recorder::~Recorder() { close(); }

bool Recorder::push(const DepthFrame& frame) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (closing_) return false;
    if (frames_queued_ >= config_.queue_frames) {
      ++stats_.frames_dropped;
      return false;
    }
    Job job;
    job.frame = frame;
    queue_.push_back(std::move(job));
    ++frames_queued_;
  }
  cv_.notify_one();
  return true;
}

void Recorder::push(const PoseSample& pose) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (closing_ || queue_.size() >= kMaxQueuedPoses + static_cast<std::size_t>(config_.queue_frames)) return;
    Job job;
    job.is_pose = true;
    job.pose = pose;
    queue_.push_back(std::move(job));
  }
  cv_.notify_one();
}

void Recorder::close() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    closing_ = true;
  }
  cv_.notify_one();
  if (writer_.joinable()) writer_.join();
}

RecorderStats Recorder::stats() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return stats_;
}

void Recorder::writer_loop() {
  while (true) {
    Job job;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      cv_.wait(lock, [this] { return closing_ || !queue_.empty(); });
      if (queue_.empty()) return;  // closing and drained
      job = std::move(queue_.front());
      queue_.pop_front();
      if (!job.is_pose) --frames_queued_;
    }
    if (job.is_pose) {
      write_pose(job.pose);
    } else {
      write_frame(job.frame);
    }
  }
}

void Recorder::write_frame(const DepthFrame& f) {
  const PinholeCamera& c = f.camera.pinhole;
  if (static_cast<std::size_t>(c.width) * c.height != f.depth_mm.size() || f.depth_mm.empty()) {
    error("frame " + std::to_string(f.sequence) + ": " + std::to_string(f.depth_mm.size()) +
          " pixels for a " + std::to_string(c.width) + "x" + std::to_string(c.height) + " camera; not recorded");
    return;
  }
  char name[64];
  std::snprintf(name, sizeof name, "%s/%06llu_%lld.png", kRecordingFramesDir,
                static_cast<unsigned long long>(file_counter_++), static_cast<long long>(f.stamp_ns));
  const std::string why = write_depth_png(config_.dir + "/" + name, c.width, c.height, f.depth_mm.data(),
                                          config_.png_compression);
  if (!why.empty()) {
    error(why);
    return;
  }
  RecordedFrameRow row;
  row.sequence = f.sequence;
  row.stamp_ns = f.stamp_ns;
  row.file = name;
  row.camera = f.camera;
  depth_index_ << format_depth_row(row) << "\n" << std::flush;
  if (!depth_index_) {
    error(config_.dir + "/" + kRecordingDepthIndex + ": write failed");
    depth_index_.clear();
    return;
  }
  std::lock_guard<std::mutex> lock(mutex_);
  ++stats_.frames_written;
}

void Recorder::write_pose(const PoseSample& p) {
  if (!odometry_index_.is_open()) {
    odometry_index_.open(config_.dir + "/" + kRecordingOdometryIndex);
    if (!odometry_index_) {
      error(config_.dir + "/" + kRecordingOdometryIndex + ": cannot create");
      return;
    }
    odometry_index_ << odometry_index_header() << "\n";
  }
  odometry_index_ << format_odometry_row(p) << "\n" << std::flush;
  if (!odometry_index_) {
    error(config_.dir + "/" + kRecordingOdometryIndex + ": write failed");
    odometry_index_.clear();
    return;
  }
  std::lock_guard<std::mutex> lock(mutex_);
  ++stats_.poses_written;
}

void Recorder::error(const std::string& message) {
  std::lock_guard<std::mutex> lock(mutex_);
  ++stats_.write_errors;
  stats_.last_error = message;
}

}  // namespace kestrel::capture
