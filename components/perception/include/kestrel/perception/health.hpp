// What the perception library tells the process's health report: per-stage timings and
// counters of dropped frames (by reason) and rejected odometry. Names are stable strings
// (they become kestrel_msgs/Counter and Timing names).
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "kestrel/common/stats.hpp"

namespace kestrel::perception {

// Why a frame was not processed; kOk when it was.
enum class FrameStatus {
  kOk,
  kBadCameraInfo,       // intrinsics not finite/positive
  kImageSizeMismatch,   // image size differs from camera info, or the buffer is short
  kStampNotIncreasing,  // not finite, or not after the previous frame (a jump back > time_reset_s resets instead)
  kNoOdometry,          // pose buffer empty
  kPoseTooOld,          // stamp before the buffered odometry
  kPoseTooNew,          // stamp after the newest odometry: the caller may retry later
  kPoseGap,             // odometry samples around the stamp too far apart
  kNoDepth,             // not a single return
  kGarbageDepth,        // rough almost everywhere: not a picture of a scene
};

const char* to_string(FrameStatus status);

// Milliseconds spent in each stage of one frame.
struct StageTimes {
  double project_ms = 0.0;   // checks, pose, back-projection, reference copy
  double filter_ms = 0.0;    // voxel grid
  double cluster_ms = 0.0;   // DBSCAN, merged-cluster splits, cluster measurement
  double track_ms = 0.0;     // propagation, association, update
  double classify_ms = 0.0;  // voting (every filtered point) and tallies, class consistency
  double output_ms = 0.0;    // scan and obstacles
  double total_ms = 0.0;
};

struct PerceptionHealth {
  std::uint64_t frames_received = 0;
  std::uint64_t frames_processed = 0;
  std::uint64_t dropped[10] = {};  // indexed by FrameStatus (kOk unused)
  std::uint64_t time_resets = 0;
  std::uint64_t frames_without_reference = 0;  // processed, but no frame delta earlier to vote against
  std::uint64_t odometry_accepted = 0;
  std::uint64_t odometry_not_increasing = 0;
  std::uint64_t odometry_invalid = 0;
  std::uint64_t odometry_resets = 0;  // odometry stamp jumped back > time_reset_s: buffer cleared
  std::uint64_t tracks_created = 0;
  std::uint64_t clusters_split = 0;
  std::uint64_t manoeuvres = 0;      // track updates whose innovation showed a manoeuvre  // merged clusters a dynamic track's body was split out of

  StageTimes last;      // wall-clock times of the last processed frame
  StageTimes last_cpu;  // the same in this thread's CPU time (what the stages cost on a busy machine)
  // Recent processed frames, per stage (ms).
  SampleWindow project{1024}, filter{1024}, cluster{1024}, track{1024}, classify{1024}, output{1024}, total{1024};

  std::uint64_t dropped_total() const;
  // ("frames_received", n), ("dropped_pose_gap", n), ... every counter, zeros included.
  std::vector<std::pair<std::string, std::uint64_t>> counters() const;
  // ("project", percentiles), ... every stage.
  std::vector<std::pair<std::string, Percentiles>> timings() const;
};

}  // namespace kestrel::perception
