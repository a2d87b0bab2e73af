#include "kestrel/evaluation/truth_msg.hpp"

#include "kestrel/runtime/convert.hpp"

namespace kestrel::evaluation {

TruthSample from_msg(const kestrel_msgs::msg::SimTruth& m) {
  TruthSample s;
  s.stamp_s = runtime::to_seconds(m.header().stamp());
  s.sim_time_s = m.sim_time_s();
  s.agents_time_s = m.agents_time_s();
  s.agents_moving = m.agents_moving();
  s.position_m = runtime::from_msg(m.vehicle_pose().position());
  s.attitude = runtime::from_msg(m.vehicle_pose().orientation());
  s.velocity_mps = runtime::from_msg(m.vehicle_velocity());
  s.collisions = m.collisions();
  s.clearance_m = m.clearance_m();
  s.min_clearance_m = m.min_clearance_m();
  s.agents.reserve(m.agents().size());
  for (const auto& a : m.agents())
    s.agents.push_back({a.id(), runtime::from_msg(a.position()), runtime::from_msg(a.velocity()), runtime::from_msg(a.semi_axes())});
  return s;
}

}  // namespace kestrel::evaluation
