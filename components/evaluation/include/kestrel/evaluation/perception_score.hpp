// How well perception saw the moving agents during a flight, against exact truth: each
// obstacle perception reported as dynamic is matched to the nearest true agent at the
// obstacle's own time (within a gate); matched ones give position and velocity errors,
// unmatched ones are false dynamic detections. Per-frame, greedy nearest first, one agent per
// obstacle. Not thread safe.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "kestrel/common/stats.hpp"

namespace kestrel::evaluation {

struct ObservedObstacle {
  Eigen::Vector3d position_m, velocity_mps;
  bool dynamic = false;  // classified dynamic (finally)
};

struct TrueAgent {
  Eigen::Vector3d position_m, velocity_mps;
};

struct PerceptionScoreSummary {
  uint64_t frames = 0;
  uint64_t dynamic_reports = 0;   // obstacles reported dynamic
  uint64_t matched = 0;           // of which matched to an agent
  uint64_t false_dynamic = 0;     // of which matched to none
  Percentiles position_error_m;   // over matched reports
  Percentiles velocity_error_mps;
};

class PerceptionScore {
 public:
  explicit PerceptionScore(double gate_m = 1.0) : gate_m_(gate_m) {}
  void add_frame(const std::vector<ObservedObstacle>& obstacles, const std::vector<TrueAgent>& agents);
  PerceptionScoreSummary summary() const;

 private:
  double gate_m_;
  uint64_t frames_ = 0, reports_ = 0, false_ = 0;
  std::vector<double> pos_err_, vel_err_;
};

}  // namespace kestrel::evaluation
