// The one interface every depth source implements (capture issue, "What to build"): the
// librealsense D455 backend and the replay backend. kestrel-capture picks one by config
// (capture_config.hpp), runs it on a thread of its own and publishes what it hands on.
//
// Threads: run() blocks the calling thread and calls the sink from it, one call at a time.
// stop() and step() may be called from any thread.
#pragma once

#include <cstdint>
#include <string>

#include "kestrel/capture/depth_frame.hpp"

namespace kestrel::capture {

// Something the process should count and, if it is a problem, report (health's last_error,
// a log line). Counters are cumulative names such as "frames_skipped_corrupt", "reconnects".
struct CaptureEvent {
  std::string counter;  // empty: only a message
  std::string message;  // one line naming the file or device
  bool problem = true;  // false: news (connected, looped), logged at info level
  uint64_t count = 1;
};

class CaptureSink {
 public:
  virtual ~CaptureSink() = default;
  virtual void on_frame(const DepthFrame& frame) = 0;
  virtual void on_pose(const PoseSample& pose) = 0;  // replay with odometry only
  virtual void on_event(const CaptureEvent& event) = 0;
};

enum class RunEnd {
  kStopped,      // stop() was called
  kEndOfData,    // a replay without loop played its last item
};

class DepthBackend {
 public:
  virtual ~DepthBackend() = default;
  // One line: what this backend reads ("replay of /data/tum (tum, 798 frames)").
  virtual std::string describe() const = 0;
  // Produces frames until stop() or the end of the data. Data problems (a bad file, a lost
  // camera) are events, never exceptions.
  virtual RunEnd run(CaptureSink& sink) = 0;
  virtual void stop() = 0;
  // Stepped replay: lets `frames` more frames go. Returns false for backends that do not step.
  virtual bool step(int frames) { return false; }
};

}  // namespace kestrel::capture
