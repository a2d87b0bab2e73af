#include "kestrel/evaluation/mot_eval.hpp"

#include <algorithm>

#include "kestrel/common/stats.hpp"

namespace kestrel::evaluation {

// One function (86 lines) on purpose: CLEAR-MOT's per-frame steps (1. keep last frame's
// correspondences, 2. greedy nearest pairs, 3. count) all read and write the same two
// correspondence vectors, and the order of the steps is the metric's definition.
std::vector<std::uint32_t> MotEvaluator::add_frame(const std::vector<TruthAgent>& agents,
                                                   const std::vector<Hypothesis>& hyps, FrameMatch* match) {
  ++frames_;
  const std::size_t na = agents.size(), nh = hyps.size();
  std::vector<int> hyp_of_agent(na, -1), agent_of_hyp(nh, -1);
  auto distance = [&](std::size_t a, std::size_t h) { return (agents[a].position - hyps[h].position).norm(); };

  // 1. Continuity: last frame's correspondences that still hold.
  for (std::size_t a = 0; a < na && continuity_; ++a) {
    if (!agents[a].visible) continue;
    const auto last = last_track_of_agent_.find(agents[a].id);
    if (last == last_track_of_agent_.end()) continue;
    for (std::size_t h = 0; h < nh; ++h) {
      if (agent_of_hyp[h] == -1 && hyps[h].track_id == last->second && distance(a, h) <= gate_m_) {
        hyp_of_agent[a] = static_cast<int>(h);
        agent_of_hyp[h] = static_cast<int>(a);
        break;
      }
    }
  }
  // 2. Greedy nearest pairs for the rest.
  struct Pair {
    double d;
    std::size_t a, h;
  };
  std::vector<Pair> pairs;
  for (std::size_t a = 0; a < na; ++a) {
    if (!agents[a].visible || hyp_of_agent[a] != -1) continue;
    for (std::size_t h = 0; h < nh; ++h) {
      if (agent_of_hyp[h] != -1) continue;
      const double d = distance(a, h);
      if (d <= gate_m_) pairs.push_back({d, a, h});
    }
  }
  std::sort(pairs.begin(), pairs.end(), [](const Pair& x, const Pair& y) {
    return x.d != y.d ? x.d < y.d : (x.a != y.a ? x.a < y.a : x.h < y.h);
  });
  for (const Pair& p : pairs) {
    if (hyp_of_agent[p.a] != -1 || agent_of_hyp[p.h] != -1) continue;
    hyp_of_agent[p.a] = static_cast<int>(p.h);
    agent_of_hyp[p.h] = static_cast<int>(p.a);
  }

  // 3. Count.
  std::vector<std::uint32_t> matched(na, 0);
  std::vector<bool> switched(na, false);
  for (std::size_t a = 0; a < na; ++a) {
    const TruthAgent& agent = agents[a];
    if (!agent.visible) continue;
    ++visible_;
    const int h = hyp_of_agent[a];
    if (h >= 0) {
      ++visible_matched_;
      matched[a] = hyps[h].track_id;
    }
    if (agent.eligible) {
      ++gt_;
      if (h < 0) {
        ++fn_;
      } else {
        ++tp_;
        position_errors_.push_back((hyps[h].position - agent.position).norm());
        velocity_errors_.push_back((hyps[h].velocity - agent.velocity).norm());
        const auto last = last_track_of_agent_.find(agent.id);
        if (last != last_track_of_agent_.end() && last->second != hyps[h].track_id) {
          ++idsw_;
          switched[a] = true;
        }
      }
    }
    if (h >= 0) last_track_of_agent_[agent.id] = hyps[h].track_id;
  }
  std::vector<FrameMatch::Kind> kinds(nh, FrameMatch::Kind::kMatched);
  for (std::size_t h = 0; h < nh; ++h) {
    if (agent_of_hyp[h] != -1) continue;
    bool dont_care = false;
    for (std::size_t a = 0; a < na; ++a) dont_care |= !agents[a].eligible && distance(a, h) <= gate_m_;
    kinds[h] = dont_care ? FrameMatch::Kind::kDontCare : FrameMatch::Kind::kFalsePositive;
    if (!dont_care) ++fp_;
  }
  if (match != nullptr) {
    match->hypothesis_of_agent = hyp_of_agent;
    match->hypothesis_kind = kinds;
    match->switched = switched;
  }
  return matched;
}

void MotEvaluator::add_static_clusters(std::uint64_t clusters, std::uint64_t called_dynamic) {
  static_clusters_ += clusters;
  static_dynamic_ += called_dynamic;
}

MotSummary MotEvaluator::summary() const {
  MotSummary s;
  s.frames = frames_;
  s.gt = gt_;
  s.tp = tp_;
  s.fn = fn_;
  s.fp = fp_;
  s.id_switches = idsw_;
  s.visible = visible_;
  s.visible_matched = visible_matched_;
  if (gt_ > 0) {
    s.mota = 1.0 - static_cast<double>(fn_ + fp_ + idsw_) / gt_;
    s.recall = static_cast<double>(tp_) / gt_;
  }
  if (tp_ + fp_ > 0) s.precision = static_cast<double>(tp_) / (tp_ + fp_);
  if (visible_ > 0) s.recall_all_visible = static_cast<double>(visible_matched_) / visible_;
  const Percentiles p = summarize(position_errors_), v = summarize(velocity_errors_);
  s.position_error_mean_m = p.mean;
  s.position_error_median_m = p.p50;
  s.position_error_p90_m = percentile(position_errors_, 0.9);
  s.velocity_error_mean_mps = v.mean;
  s.velocity_error_median_mps = v.p50;
  s.velocity_error_p90_mps = percentile(velocity_errors_, 0.9);
  s.static_cluster_frames = static_clusters_;
  s.static_called_dynamic = static_dynamic_;
  if (static_clusters_ > 0) s.false_dynamic_share = static_cast<double>(static_dynamic_) / static_clusters_;
  return s;
}

}  // namespace kestrel::evaluation
