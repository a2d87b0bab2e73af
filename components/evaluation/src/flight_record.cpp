#include "kestrel/evaluation/flight_record.hpp"

#include <algorithm>
#include <limits>

namespace kestrel::evaluation {

void FlightRecord::add(const TruthPoint& p) { points_.push_back(p); }

void FlightRecord::start_flight(double t_s) {
  started_ = true;
  ended_ = false;
  start_s_ = t_s;
}

void FlightRecord::end_flight(double t_s) {
  if (!started_ || ended_) return;
  ended_ = true;
  end_s_ = t_s;
}

std::vector<TruthPoint> FlightRecord::flight_points() const {
  std::vector<TruthPoint> out;
  if (!started_) return out;
  for (const auto& p : points_) {
    if (p.t_s < start_s_) continue;
    if (ended_ && p.t_s > end_s_) break;
    out.push_back(p);
  }
  return out;
}

FlightSummary FlightRecord::summary() const {
  FlightSummary s;
  auto pts = flight_points();
  if (pts.empty()) return s;
  s.min_clearance_m = std::numeric_limits<double>::infinity();
  uint32_t collisions_before = 0;
  for (const auto& p : points_) {
    if (p.t_s >= start_s_) break;
    collisions_before = p.collisions;
  }
  double goal_t = -1.0;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const auto& p = pts[i];
    s.min_clearance_m = std::min(s.min_clearance_m, p.clearance_m);
    s.max_speed_mps = std::max(s.max_speed_mps, p.velocity_mps.norm());
    s.collisions = p.collisions - std::min(p.collisions, collisions_before);
    if (i > 0 && goal_t < 0.0) s.path_length_m += (p.position_m - pts[i - 1].position_m).norm();
    if (p.goal_reached && goal_t < 0.0) goal_t = p.t_s;
  }
  s.goal_reached = goal_t >= 0.0;
  s.flight_time_s = (s.goal_reached ? goal_t : pts.back().t_s) - start_s_;
  s.mean_speed_mps = s.flight_time_s > 0.0 ? s.path_length_m / s.flight_time_s : 0.0;
  return s;
}

}  // namespace kestrel::evaluation
