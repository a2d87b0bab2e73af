#include "kestrel/evaluation/perception_score.hpp"

namespace kestrel::evaluation {

void PerceptionScore::add_frame(const std::vector<ObservedObstacle>& obstacles, const std::vector<TrueAgent>& agents) {
  std::vector<TruthAgent> truth;
  truth.reserve(agents.size());
  for (std::size_t j = 0; j < agents.size(); ++j) {
    TruthAgent a;
    a.id = static_cast<std::uint32_t>(j);
    a.position = agents[j].position_m;
    a.velocity = agents[j].velocity_mps;
    a.visible = a.eligible = true;  // every agent counts: a report near none of them is false
    truth.push_back(a);
  }
  std::vector<Hypothesis> reports;
  for (const ObservedObstacle& o : obstacles) {
    if (o.dynamic) reports.push_back(Hypothesis{0, o.position_m, o.velocity_mps});
  }
  reports_ += reports.size();
  mot_.add_frame(truth, reports);
}

PerceptionScoreSummary PerceptionScore::summary() const {
  const MotSummary m = mot_.summary();
  PerceptionScoreSummary s;
  s.frames = m.frames;
  s.dynamic_reports = reports_;
  s.matched = m.tp;
  s.false_dynamic = m.fp;
  s.position_error_m = summarize(mot_.position_errors());
  s.velocity_error_mps = summarize(mot_.velocity_errors());
  return s;
}

}  // namespace kestrel::evaluation
