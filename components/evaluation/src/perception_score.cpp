#include "kestrel/evaluation/perception_score.hpp"

#include <algorithm>
#include <tuple>

namespace kestrel::evaluation {

void PerceptionScore::add_frame(const std::vector<ObservedObstacle>& obstacles, const std::vector<TrueAgent>& agents) {
  ++frames_;
  std::vector<std::tuple<double, std::size_t, std::size_t>> pairs;  // distance, obstacle, agent
  std::vector<std::size_t> dynamic;
  for (std::size_t i = 0; i < obstacles.size(); ++i) {
    if (!obstacles[i].dynamic) continue;
    dynamic.push_back(i);
    for (std::size_t j = 0; j < agents.size(); ++j) {
      double d = (obstacles[i].position_m - agents[j].position_m).norm();
      if (d <= gate_m_) pairs.emplace_back(d, i, j);
    }
  }
  reports_ += dynamic.size();
  std::sort(pairs.begin(), pairs.end());
  std::vector<bool> obstacle_used(obstacles.size(), false), agent_used(agents.size(), false);
  for (const auto& [d, i, j] : pairs) {
    if (obstacle_used[i] || agent_used[j]) continue;
    obstacle_used[i] = agent_used[j] = true;
    pos_err_.push_back(d);
    vel_err_.push_back((obstacles[i].velocity_mps - agents[j].velocity_mps).norm());
  }
  for (std::size_t i : dynamic)
    if (!obstacle_used[i]) ++false_;
}

PerceptionScoreSummary PerceptionScore::summary() const {
  PerceptionScoreSummary s;
  s.frames = frames_;
  s.dynamic_reports = reports_;
  s.matched = pos_err_.size();
  s.false_dynamic = false_;
  s.position_error_m = summarize(pos_err_);
  s.velocity_error_mps = summarize(vel_err_);
  return s;
}

}  // namespace kestrel::evaluation
