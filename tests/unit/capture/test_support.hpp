// Fixtures for the capture tests: a scratch folder, a clock the test drives, a sink that keeps
// everything, and synthetic TUM-layout datasets with known content.
#pragma once

#include <stdlib.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "kestrel/capture/backend.hpp"
#include "kestrel/capture/replay_backend.hpp"

namespace kestrel::capture::test {

// A fresh folder under /tmp, removed with everything in it at the end of the test.
class ScratchDir {
 public:
  ScratchDir() {
    std::string tmpl = (std::filesystem::temp_directory_path() / "kestrel_capture_test_XXXXXX").string();
    path_ = ::mkdtemp(tmpl.data());
  }
  ~ScratchDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  const std::string& path() const { return path_; }
  std::string operator/(const std::string& name) const { return path_ + "/" + name; }

 private:
  std::string path_;
};

// Time passes only when the replay waits: every wait target is kept, so a test reads the schedule.
class FakeWaiter : public ReplayWaiter {
 public:
  explicit FakeWaiter(int64_t system_start_ns = 1'700'000'000'000'000'000) : system_start_ns_(system_start_ns) {}
  int64_t elapsed_ns() override { return now_ns; }
  int64_t system_now_ns() override { return system_start_ns_ + now_ns; }
  bool wait_until(int64_t t) override {
    waits.push_back(t);
    if (interrupted) return false;
    if (t > now_ns) now_ns = t;
    return true;
  }
  void interrupt() override { interrupted = true; }

  int64_t now_ns = 0;
  std::vector<int64_t> waits;
  bool interrupted = false;

 private:
  int64_t system_start_ns_;
};

struct CollectingSink : CaptureSink {
  void on_frame(const DepthFrame& f) override {
    frames.push_back(f);
    if (stop_after_frames > 0 && frames.size() == stop_after_frames && backend) backend->stop();
  }
  void on_pose(const PoseSample& p) override { poses.push_back(p); }
  void on_event(const CaptureEvent& e) override { events.push_back(e); }
  uint64_t count(const std::string& counter) const {
    uint64_t n = 0;
    for (const auto& e : events) n += e.counter == counter ? e.count : 0;
    return n;
  }
  std::vector<DepthFrame> frames;
  std::vector<PoseSample> poses;
  std::vector<CaptureEvent> events;
  std::size_t stop_after_frames = 0;
  DepthBackend* backend = nullptr;
};

inline void write_png16(const std::string& path, int width, int height, const std::vector<uint16_t>& pixels) {
  cv::Mat m(height, width, CV_16UC1, const_cast<uint16_t*>(pixels.data()));
  cv::imwrite(path, m);
}

inline void write_text(const std::string& path, const std::string& text) {
  std::ofstream(path) << text;
}

// A replay config for a folder with the test's camera.
inline ReplayConfig replay_config(const std::string& path, int width, int height) {
  ReplayConfig c;
  c.path = path;
  c.tum_camera.pinhole.width = width;
  c.tum_camera.pinhole.height = height;
  c.tum_camera.pinhole.fx = 525.0;
  c.tum_camera.pinhole.fy = 526.0;
  c.tum_camera.pinhole.cx = 319.5;
  c.tum_camera.pinhole.cy = 239.5;
  return c;
}

}  // namespace kestrel::capture::test
