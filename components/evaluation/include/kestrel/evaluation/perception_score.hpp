// How well perception saw the moving agents during a flight, against exact truth: each
// obstacle perception reported as dynamic is matched to the nearest true agent at the
// obstacle's own time (within a gate); matched ones give position and velocity errors,
// unmatched ones are false dynamic detections. Per-frame, greedy nearest first, one agent per
// obstacle: the CLEAR-MOT matcher (mot_eval.hpp) without its frame-to-frame continuity, every
// agent counted. Not thread safe.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "kestrel/common/stats.hpp"
#include "kestrel/evaluation/mot_eval.hpp"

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
  explicit PerceptionScore(double gate_m = 1.0) : mot_(gate_m, /*continuity=*/false) {}
  void add_frame(const std::vector<ObservedObstacle>& obstacles, const std::vector<TrueAgent>& agents);
  PerceptionScoreSummary summary() const;

 private:
  MotEvaluator mot_;
  uint64_t reports_ = 0;
};

}  // namespace kestrel::evaluation
