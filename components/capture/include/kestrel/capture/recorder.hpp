// Writes what kestrel-capture publishes into a folder in Kestrel's recording layout
// (recording_format.hpp), on a thread of its own so that PNG encoding (several ms per 848x480
// frame) never delays publishing. A frame that finds the queue full is dropped and counted: the
// recording misses it, the live stream does not wait. A write error (disk full) is counted and
// the frame left out of the index, so the index only ever lists complete files.
//
// Thread safety: push() from one thread at a time; stats() from any thread.
#pragma once

#include <condition_variable>
#include <cstdint>
#include <deque>
#include <fstream>
#include <mutex>
#include <string>
#include <thread>

#include "kestrel/capture/depth_frame.hpp"

namespace kestrel::capture {

struct RecorderConfig {
  std::string dir;
  int png_compression = 1;  // [0, 9]: 1 is ~3x smaller than 0 at a fraction of 9's cost
  int queue_frames = 30;    // [1, 1000]: frames waiting to be written (1 s at 30 Hz)
  std::string source;       // one line for kestrel_depth.yaml ("realsense D455 123456789")
};

struct RecorderStats {
  uint64_t frames_written = 0;
  uint64_t frames_dropped = 0;  // queue full
  uint64_t poses_written = 0;
  uint64_t write_errors = 0;
  std::string last_error;
};

class Recorder {
 public:
  // Creates dir (and dir/depth) and the metadata file. Throws std::runtime_error naming the
  // folder if it cannot be created or already holds a recording.
  explicit Recorder(RecorderConfig config);
  ~Recorder();  // close()
  Recorder(const Recorder&) = delete;
  Recorder& operator=(const Recorder&) = delete;

  // Copies the frame into the queue; false if the queue was full (the frame is dropped, counted).
  bool push(const DepthFrame& frame);
  void push(const PoseSample& pose);
  // Writes everything queued, then stops the writer. Idempotent.
  void close();
  RecorderStats stats() const;
  const std::string& dir() const { return config_.dir; }

 private:
  struct Job {
    bool is_pose = false;
    DepthFrame frame;
    PoseSample pose;
  };
  void writer_loop();
  void write_frame(const DepthFrame& frame);
  void write_pose(const PoseSample& pose);
  void error(const std::string& message);

  RecorderConfig config_;
  std::ofstream depth_index_;
  std::ofstream odometry_index_;  // opened on the first pose
  uint64_t file_counter_ = 0;

  mutable std::mutex mutex_;
  std::condition_variable cv_;
  std::deque<Job> queue_;
  int frames_queued_ = 0;
  bool closing_ = false;
  RecorderStats stats_;
  std::thread writer_;
};

}  // namespace kestrel::capture
