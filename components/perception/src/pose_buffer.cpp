#include "kestrel/perception/pose_buffer.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace kestrel::perception {

PoseBuffer::PoseBuffer(double max_gap_s, double history_s) : max_gap_s_(max_gap_s), history_s_(history_s) {
  if (!(max_gap_s > 0.0) || !(history_s > 0.0)) {
    throw std::invalid_argument("PoseBuffer: max_gap_s and history_s must be positive");
  }
}

PoseBuffer::Insert PoseBuffer::add(const StampedPose& pose) {
  const double qn = pose.orientation.norm();
  if (!std::isfinite(pose.stamp_s) || !pose.position.allFinite() || !std::isfinite(qn) ||
      std::abs(qn - 1.0) > 0.01) {
    return Insert::kInvalid;
  }
  if (!samples_.empty() && !(pose.stamp_s > samples_.back().stamp_s)) return Insert::kNotIncreasing;
  StampedPose p = pose;
  p.orientation.normalize();
  samples_.push_back(p);
  while (samples_.size() > 2 && samples_.front().stamp_s < p.stamp_s - history_s_) samples_.pop_front();
  return Insert::kOk;
}

PoseBuffer::Lookup PoseBuffer::lookup(double t, Eigen::Isometry3d* T_world_body) const {
  if (samples_.empty()) return Lookup::kEmpty;
  if (t < samples_.front().stamp_s) return Lookup::kTooOld;
  if (t > samples_.back().stamp_s) return Lookup::kTooNew;
  // First sample strictly after t; the bracket is [it - 1, it] (or t is the last sample).
  auto it = std::upper_bound(samples_.begin(), samples_.end(), t,
                             [](double s, const StampedPose& p) { return s < p.stamp_s; });
  const StampedPose* a;
  const StampedPose* b;
  if (it == samples_.end()) {
    a = b = &samples_.back();
  } else {
    b = &*it;
    a = &*(it - 1);
  }
  double w = 0.0;
  if (a != b && t > a->stamp_s) {  // exactly on a sample needs no bracket
    const double span = b->stamp_s - a->stamp_s;
    if (span > max_gap_s_) return Lookup::kGap;
    w = (t - a->stamp_s) / span;
  }
  T_world_body->setIdentity();
  T_world_body->translation() = (1.0 - w) * a->position + w * b->position;
  T_world_body->linear() = a->orientation.slerp(w, b->orientation).toRotationMatrix();
  return Lookup::kOk;
}

const char* to_string(PoseBuffer::Lookup r) {
  switch (r) {
    case PoseBuffer::Lookup::kOk: return "ok";
    case PoseBuffer::Lookup::kEmpty: return "no odometry yet";
    case PoseBuffer::Lookup::kTooOld: return "older than the odometry buffer";
    case PoseBuffer::Lookup::kTooNew: return "newer than the newest odometry";
    case PoseBuffer::Lookup::kGap: return "odometry gap";
  }
  return "?";
}

}  // namespace kestrel::perception
