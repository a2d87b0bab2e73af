// Depth from an MCAP recording (`kestrel record`, a flight's flight.mcap) for the replay backend:
// the frames of <vehicle>/camera/depth/image_rect_raw, each with the intrinsics of the latest
// camera/depth/camera_info at or before it, and vehicle/odometry as poses. The index is read once
// (summary, then the messages' stamps); a frame's pixels are decoded when it is due, from its
// chunk (the last chunk read is kept, so a chunk of several frames is read once).
// Messages are CDR decoded with the generated message types (Fast CDR only: no DDS here).
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "kestrel/capture/depth_frame.hpp"
#include "kestrel/capture/index_problem.hpp"

namespace kestrel::capture {

class McapDepthSource {
 public:
  struct Frame {
    int64_t stamp_ns = 0;  // the image's header stamp
    CameraModel camera;
    std::string where;  // "<file>: offset <chunk> +<record>" for messages about it
    std::size_t chunk = 0;
    uint64_t offset_in_chunk = 0;
  };

  // Reads the file's summary and indexes its depth frames (and poses when want_poses). A message
  // that does not decode goes to problems (counted by the replay); throws std::runtime_error naming
  // the file when it cannot be replayed at all (not MCAP, no usable summary, no depth channel).
  McapDepthSource(const std::string& path, bool want_poses, std::vector<IndexProblem>* problems);
  ~McapDepthSource();

  const std::vector<Frame>& frames() const { return frames_; }
  const std::vector<PoseSample>& poses() const { return poses_; }
  const std::string& topic() const { return topic_; }
  // Frame i's millimetres into depth_mm; "" on success, else why not (the replay counts it as
  // corrupt). Not thread safe (one replay thread).
  std::string load(std::size_t i, std::vector<uint16_t>* depth_mm);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::vector<Frame> frames_;
  std::vector<PoseSample> poses_;
  std::string topic_;
};

// True if the file starts with the MCAP magic (replay.format auto).
bool is_mcap_file(const std::string& path);

}  // namespace kestrel::capture
