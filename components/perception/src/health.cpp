#include "kestrel/perception/health.hpp"

namespace kestrel::perception {

const char* to_string(FrameStatus s) {
  switch (s) {
    case FrameStatus::kOk: return "ok";
    case FrameStatus::kBadCameraInfo: return "bad_camera_info";
    case FrameStatus::kImageSizeMismatch: return "image_size_mismatch";
    case FrameStatus::kStampNotIncreasing: return "stamp_not_increasing";
    case FrameStatus::kNoOdometry: return "no_odometry";
    case FrameStatus::kPoseTooOld: return "pose_too_old";
    case FrameStatus::kPoseTooNew: return "pose_too_new";
    case FrameStatus::kPoseGap: return "pose_gap";
    case FrameStatus::kNoDepth: return "no_depth";
    case FrameStatus::kGarbageDepth: return "garbage_depth";
  }
  return "?";
}

std::uint64_t PerceptionHealth::dropped_total() const {
  std::uint64_t n = 0;
  for (std::uint64_t d : dropped) n += d;
  return n;
}

std::vector<std::pair<std::string, std::uint64_t>> PerceptionHealth::counters() const {
  std::vector<std::pair<std::string, std::uint64_t>> out = {
      {"frames_received", frames_received},
      {"frames_processed", frames_processed},
      {"frames_dropped", dropped_total()},
  };
  for (int s = 1; s <= static_cast<int>(FrameStatus::kGarbageDepth); ++s) {
    out.emplace_back(std::string("dropped_") + to_string(static_cast<FrameStatus>(s)), dropped[s]);
  }
  out.emplace_back("time_resets", time_resets);
  out.emplace_back("frames_without_reference", frames_without_reference);
  out.emplace_back("odometry_accepted", odometry_accepted);
  out.emplace_back("odometry_not_increasing", odometry_not_increasing);
  out.emplace_back("odometry_invalid", odometry_invalid);
  out.emplace_back("odometry_resets", odometry_resets);
  out.emplace_back("tracks_created", tracks_created);
  out.emplace_back("clusters_split", clusters_split);
  return out;
}

std::vector<std::pair<std::string, Percentiles>> PerceptionHealth::timings() const {
  return {{"project", project.summarize()}, {"filter", filter.summarize()},     {"cluster", cluster.summarize()},
          {"track", track.summarize()},     {"classify", classify.summarize()}, {"output", output.summarize()},
          {"total", total.summarize()}};
}

}  // namespace kestrel::perception
