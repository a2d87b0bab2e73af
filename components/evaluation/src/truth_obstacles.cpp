#include "kestrel/evaluation/truth_obstacles.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace kestrel::evaluation {

using mapping::PointClass;

void TruthObstacleConfig::validate() const {
  const auto fail = [](const std::string& what) { throw std::invalid_argument("TruthObstacleConfig: " + what); };
  if (!(point_margin_m >= 0.0)) fail("point_margin_m must be >= 0");
  if (min_points < 1) fail("min_points must be >= 1");
  if (!(dynamic_speed_mps >= 0.0) || !(classify_delay_s >= 0.0)) fail("dynamic_speed_mps, classify_delay_s must be >= 0");
  if (!(history_s >= 0.0) || !(lost_timeout_s >= 0.0)) fail("history_s, lost_timeout_s must be >= 0");
}

TruthObstacles::TruthObstacles(const sim::World& world, const TruthObstacleConfig& config)
    : world_(&world), config_(config), tracks_(world.agent_count()) {
  config_.validate();
}

mapping::ObstacleList TruthObstacles::update(mapping::Scan* scan, double t_s) {
  const std::vector<sim::AgentState> agents = world_->agent_states(t_s);
  const std::size_t n_agents = agents.size();
  const std::size_t n = scan->points_m.size();
  std::vector<int> owner(n, -1);
  std::vector<int> count(n_agents, 0);
  std::vector<sim::Aabb> point_box(n_agents);
  agent_points_ = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3d p = scan->points_m[i].cast<double>();
    for (std::size_t a = 0; a < n_agents; ++a) {
      const sim::AgentState& s = agents[a];
      // Cheap rejection by the bounding sphere, then the exact surface distance.
      if ((p - s.position).norm() > s.semi_axes.maxCoeff() + config_.point_margin_m) continue;
      if (s.signed_distance(p) > config_.point_margin_m) continue;
      owner[i] = static_cast<int>(a);
      ++count[a];
      point_box[a].extend(p);
      ++agent_points_;
      break;
    }
  }

  const double dt = last_t_s_ < 0.0 ? 0.0 : t_s - last_t_s_;
  last_t_s_ = t_s;
  mapping::ObstacleList list;
  list.frame_index = scan->frame_index;
  list.stamp_s = scan->stamp_s;
  for (std::size_t a = 0; a < n_agents; ++a) {
    Track& tr = tracks_[a];
    const sim::AgentState& s = agents[a];
    const bool observed = count[a] >= config_.min_points;
    if (observed) {
      const bool moving = s.velocity.head<2>().norm() >= config_.dynamic_speed_mps;
      if (moving) {
        tr.moving_observed_s = tr.last_moving_frame_s >= 0.0 ? tr.moving_observed_s + dt : 0.0;
        tr.last_moving_frame_s = t_s;
        if (tr.moving_observed_s + 1e-9 >= config_.classify_delay_s) tr.dynamic = true;
      } else {
        tr.last_moving_frame_s = -1.0;
      }
      tr.seen = true;
      tr.last_seen_s = t_s;
      sim::Aabb box;
      box.extend(s.position - s.semi_axes);
      box.extend(s.position + s.semi_axes);
      box.extend(point_box[a]);
      mapping::FootprintBox f;
      f.stamp_s = scan->stamp_s;
      f.center_m = 0.5 * (box.min + box.max);
      f.half_extent_m = 0.5 * (box.max - box.min);
      tr.history.push_back(f);
    } else {
      tr.last_moving_frame_s = -1.0;
    }
    while (!tr.history.empty() && tr.history.front().stamp_s < scan->stamp_s - config_.history_s - 1e-9) {
      tr.history.pop_front();
    }
    if (!tr.seen || t_s - tr.last_seen_s > config_.lost_timeout_s + 1e-9) continue;
    mapping::TrackedObstacle ob;
    ob.id = static_cast<std::uint32_t>(a);
    ob.classification = tr.dynamic ? PointClass::kDynamic : PointClass::kUnknown;
    ob.class_final = tr.dynamic;
    ob.lost = !observed;
    ob.ellipsoid = s.moving_ellipsoid(scan->stamp_s);
    ob.history.assign(tr.history.begin(), tr.history.end());
    list.obstacles.push_back(std::move(ob));
  }

  scan->classes.assign(n, PointClass::kStatic);
  for (std::size_t i = 0; i < n; ++i) {
    if (owner[i] < 0) continue;
    scan->classes[i] = tracks_[static_cast<std::size_t>(owner[i])].dynamic ? PointClass::kDynamic : PointClass::kUnknown;
  }
  return list;
}

}  // namespace kestrel::evaluation
