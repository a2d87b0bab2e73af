#include "kestrel/evaluation/truth_track.hpp"

#include <algorithm>
#include <cmath>

namespace kestrel::evaluation {

Eigen::Isometry3d TruthSample::T_world_body() const {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = attitude.toRotationMatrix();
  T.translation() = position_m;
  return T;
}

bool TruthTrack::add(TruthSample s) {
  if (!samples_.empty() && !(s.stamp_s > samples_.back().stamp_s)) return false;
  samples_.push_back(std::move(s));
  return true;
}

std::optional<TruthSample> TruthTrack::at(double stamp_s) const {
  // The first sample at or after stamp_s, and the one before it.
  const auto b = std::lower_bound(samples_.begin(), samples_.end(), stamp_s,
                                  [](const TruthSample& s, double t) { return s.stamp_s < t; });
  if (b == samples_.end()) return std::nullopt;
  if (b->stamp_s == stamp_s) return *b;
  if (b == samples_.begin()) return std::nullopt;
  const TruthSample& a = *(b - 1);
  if (b->stamp_s - a.stamp_s > max_gap_s_ || a.agents.size() != b->agents.size()) return std::nullopt;
  for (std::size_t i = 0; i < a.agents.size(); ++i)
    if (a.agents[i].id != b->agents[i].id) return std::nullopt;
  const double w = (stamp_s - a.stamp_s) / (b->stamp_s - a.stamp_s);
  const TruthSample& nearer = w < 0.5 ? a : *b;
  TruthSample r = nearer;  // counts, clearances and velocities of the nearer sample
  r.stamp_s = stamp_s;
  r.sim_time_s = a.sim_time_s + w * (b->sim_time_s - a.sim_time_s);
  r.agents_time_s = a.agents_time_s + w * (b->agents_time_s - a.agents_time_s);
  r.position_m = a.position_m + w * (b->position_m - a.position_m);
  r.attitude = a.attitude.slerp(w, b->attitude);
  for (std::size_t i = 0; i < a.agents.size(); ++i)
    r.agents[i].position_m = a.agents[i].position_m + w * (b->agents[i].position_m - a.agents[i].position_m);
  return r;
}

std::optional<TruthSample> TruthTrack::nearest(double stamp_s) const {
  if (samples_.empty()) return std::nullopt;
  const auto b = std::lower_bound(samples_.begin(), samples_.end(), stamp_s,
                                  [](const TruthSample& s, double t) { return s.stamp_s < t; });
  if (b == samples_.end()) return samples_.back();
  if (b == samples_.begin()) return *b;
  const TruthSample& a = *(b - 1);
  return stamp_s - a.stamp_s <= b->stamp_s - stamp_s ? a : *b;
}

void TruthTrack::drop_before(double stamp_s) {
  while (samples_.size() >= 2 && samples_[1].stamp_s <= stamp_s) samples_.pop_front();
}

}  // namespace kestrel::evaluation
