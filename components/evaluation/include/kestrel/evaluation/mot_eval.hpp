// Scoring tracked obstacles against ground truth for the Table I reproduction: CLEAR-MOT
// (Bernardin & Stiefelhagen 2008) per frame, plus position and velocity errors of the
// matched obstacles. Pure bookkeeping, no simulator: unit-tested on hand-made frames.
//
// Per frame the caller gives the true agents (with whether each is visible and whether it is
// eligible, i.e. has been visible long enough that a tracker should report it) and the
// hypotheses (published obstacles). Matching, in CLEAR-MOT's order:
//  1. an agent keeps last frame's hypothesis (same track id) if it is still within gate_m;
//  2. the remaining visible agents and hypotheses are paired greedily, closest pair first,
//     within gate_m (3D distance of the obstacle's centre to the agent's true centre).
// Only eligible agents count: GT, TP (matched), FN (not matched). A hypothesis that matched no
// agent is a false positive unless it lies within gate_m of a non-eligible agent (invisible or
// not yet eligible: a "don't care" region — a tracker may keep reporting an occluded agent).
// An identity switch is an eligible agent matched to a different track id than the last one
// it was matched to. MOTA = 1 - (FN + FP + IDSW) / GT.
#pragma once

#include <cstdint>
#include <map>
#include <vector>

#include <Eigen/Core>

namespace kestrel::evaluation {

struct TruthAgent {
  std::uint32_t id = 0;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // true centre
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
  bool visible = false;
  bool eligible = false;  // implies visible
};

struct Hypothesis {
  std::uint32_t track_id = 0;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
};

struct MotSummary {
  std::uint64_t frames = 0;
  std::uint64_t gt = 0, tp = 0, fn = 0, fp = 0, id_switches = 0;
  std::uint64_t visible = 0, visible_matched = 0;  // all visible agent-frames, eligible or not
  double mota = 0.0, recall = 0.0, precision = 0.0, recall_all_visible = 0.0;
  double position_error_mean_m = 0.0, position_error_median_m = 0.0, position_error_p90_m = 0.0;
  double velocity_error_mean_mps = 0.0, velocity_error_median_mps = 0.0, velocity_error_p90_mps = 0.0;
  std::uint64_t static_cluster_frames = 0, static_called_dynamic = 0;
  double false_dynamic_share = 0.0;
};

// How one frame was scored, for traces.
struct FrameMatch {
  std::vector<int> hypothesis_of_agent;  // index into hypotheses, -1: none
  enum class Kind { kMatched, kFalsePositive, kDontCare };
  std::vector<Kind> hypothesis_kind;
  std::vector<bool> switched;  // per agent: this match was an identity switch
};

class MotEvaluator {
 public:
  // continuity false: step 1 is skipped, every frame is matched greedily alone (for hypotheses
  // without stable track ids).
  explicit MotEvaluator(double gate_m, bool continuity = true) : gate_m_(gate_m), continuity_(continuity) {}

  // Returns, per agent (same order), the matched track id or 0; *match (optional) gets the details.
  std::vector<std::uint32_t> add_frame(const std::vector<TruthAgent>& agents, const std::vector<Hypothesis>& hypotheses,
                                       FrameMatch* match = nullptr);
  // Clusters of one frame that belong to no agent, and how many of them were called dynamic.
  void add_static_clusters(std::uint64_t clusters, std::uint64_t called_dynamic);

  MotSummary summary() const;
  // Of the matched eligible agent-frames, in order: |hypothesis - agent| for position and velocity.
  const std::vector<double>& position_errors() const { return position_errors_; }
  const std::vector<double>& velocity_errors() const { return velocity_errors_; }

 private:
  double gate_m_;
  bool continuity_;
  std::map<std::uint32_t, std::uint32_t> last_track_of_agent_;
  std::uint64_t frames_ = 0, gt_ = 0, tp_ = 0, fn_ = 0, fp_ = 0, idsw_ = 0, visible_ = 0, visible_matched_ = 0;
  std::uint64_t static_clusters_ = 0, static_dynamic_ = 0;
  std::vector<double> position_errors_, velocity_errors_;
};

}  // namespace kestrel::evaluation
