// The simulator's ground truth (sim/truth) as a time series a judge asks at any stamp: the
// vehicle's pose and every agent's state interpolated between the two samples that bracket the
// stamp (positions linear, attitude slerp; velocities those of the nearer sample — at a walker's
// turn interpolating would invent a slow walker), refused across a gap wider than max_gap_s or
// when the two samples list different agents; or simply the sample nearest in time. Stamps are
// the samples' header stamps (the system clock, as every stamp of the stack). Not thread safe.
#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <deque>
#include <optional>
#include <vector>

namespace kestrel::evaluation {

struct AgentTruth {
  std::uint32_t id = 0;
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();  // centre
  Eigen::Vector3d velocity_mps = Eigen::Vector3d::Zero();
  Eigen::Vector3d semi_axes_m = Eigen::Vector3d::Zero();
};

struct TruthSample {
  double stamp_s = 0.0;      // header stamp
  double sim_time_s = 0.0;
  double agents_time_s = 0.0;  // the agents' own clock (0 until they walk)
  bool agents_moving = false;
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();
  Eigen::Quaterniond attitude = Eigen::Quaterniond::Identity();  // world <- body
  Eigen::Vector3d velocity_mps = Eigen::Vector3d::Zero();
  std::uint32_t collisions = 0;
  double clearance_m = 0.0, min_clearance_m = 0.0;
  std::vector<AgentTruth> agents;

  Eigen::Isometry3d T_world_body() const;
};

class TruthTrack {
 public:
  explicit TruthTrack(double max_gap_s = 0.1) : max_gap_s_(max_gap_s) {}

  // Samples come in time order; one not after the newest is ignored (returns false).
  bool add(TruthSample s);
  // Interpolated at stamp_s (inclusive of the bracketing samples' stamps); none outside the
  // track, across a gap wider than max_gap_s, or when the agents differ.
  std::optional<TruthSample> at(double stamp_s) const;
  // The sample nearest in time to stamp_s (none when the track is empty).
  std::optional<TruthSample> nearest(double stamp_s) const;
  // Forgets samples older than stamp_s (keeps the one bracketing it).
  void drop_before(double stamp_s);

  bool empty() const { return samples_.empty(); }
  const TruthSample& newest() const { return samples_.back(); }
  const std::deque<TruthSample>& samples() const { return samples_; }

 private:
  double max_gap_s_;
  std::deque<TruthSample> samples_;
};

}  // namespace kestrel::evaluation
