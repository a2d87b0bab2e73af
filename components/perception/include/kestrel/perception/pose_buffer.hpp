// Buffered odometry and the vehicle pose at any stamp in between (paper §III: the cloud of
// a depth image is placed in the world with the camera pose at the image's stamp).
//
// Poses are T_world_body (ENU world, FLU body). A lookup between two samples interpolates
// linearly in position and by slerp in rotation; it fails when the two samples around the
// stamp are farther apart than max_gap_s (an odometry gap: interpolation would be a guess),
// or when the stamp lies outside the buffer. No extrapolation. Not thread safe.
#pragma once

#include <deque>

#include <Eigen/Geometry>

namespace kestrel::perception {

struct StampedPose {
  double stamp_s = 0.0;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();               // body origin in world, m
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();  // world <- body
};

class PoseBuffer {
 public:
  enum class Insert { kOk, kNotIncreasing, kInvalid };
  enum class Lookup { kOk, kEmpty, kTooOld, kTooNew, kGap };

  // max_gap_s > 0: the widest bracket a lookup may interpolate across.
  // history_s > 0: samples older than newest - history_s are discarded.
  PoseBuffer(double max_gap_s, double history_s);

  // Rejects a sample whose stamp is not after the newest one, or that is not finite
  // (the quaternion is renormalised; one whose norm is off by more than 1 % is invalid).
  Insert add(const StampedPose& pose);
  Lookup lookup(double stamp_s, Eigen::Isometry3d* T_world_body) const;

  void clear() { samples_.clear(); }
  bool empty() const { return samples_.empty(); }
  std::size_t size() const { return samples_.size(); }
  double oldest_stamp() const { return samples_.front().stamp_s; }  // precondition: !empty()
  double newest_stamp() const { return samples_.back().stamp_s; }   // precondition: !empty()

 private:
  double max_gap_s_;
  double history_s_;
  std::deque<StampedPose> samples_;
};

const char* to_string(PoseBuffer::Lookup result);

}  // namespace kestrel::perception
