// Perception's obstacle list made from the simulator's exact agent states (map server issue:
// "its tests may feed those from the simulator's ground truth until perception lands"), so the
// map server's Re-Free (paper §III-C) can be judged before perception exists. Test and
// benchmark use only.
//
// Per scan, at its time t:
//   - a scan point belongs to an agent when it is within point_margin_m of the agent's true
//     surface (AgentState::signed_distance); its class becomes kDynamic if that agent is
//     classified dynamic, else kUnknown; every other point is kStatic;
//   - an agent is observed in the scan when at least min_points points belong to it;
//   - it is classified dynamic once it has been observed for classify_delay_s while its true
//     speed was at least dynamic_speed_mps (the paper's motion voting, v_d and xi), and stays so;
//   - the list holds every agent observed now (lost = false) and every agent observed within
//     the last lost_timeout_s (lost = true), each with its true ellipsoid at t (a cylinder as
//     its enclosing axis-aligned ellipsoid, no inflation) and as history the footprint box of
//     every observed frame within the last history_s, this one included: the union of the
//     agent's true bounding box and the box of its points, so every cell its points marked
//     is covered, as perception's cluster boxes are.
// Not thread safe. The World must outlive it.
#pragma once

#include <cstdint>
#include <deque>
#include <vector>

#include "kestrel/mapping/inputs.hpp"
#include "kestrel/sim/world.hpp"

namespace kestrel::evaluation {

struct TruthObstacleConfig {
  double point_margin_m = 0.15;
  int min_points = 5;
  double dynamic_speed_mps = 0.2;  // v_d (paper §V)
  double classify_delay_s = 0.3;   // xi (paper §V)
  double history_s = 1.0;          // config/perception.yaml tracking.history_s
  double lost_timeout_s = 1.0;     // t_d
  void validate() const;           // throws std::invalid_argument
};

class TruthObstacles {
 public:
  TruthObstacles(const sim::World& world, const TruthObstacleConfig& config);

  // Classifies scan->points_m (fills scan->classes) and returns the frame's obstacle list.
  // Frames must come in time order.
  mapping::ObstacleList update(mapping::Scan* scan, double t_s);

  // Points of the last update that belonged to an agent.
  std::size_t agent_points() const { return agent_points_; }

 private:
  struct Track {
    bool seen = false;
    double last_seen_s = 0.0;
    double moving_observed_s = 0.0;  // observed time while moving
    double last_moving_frame_s = -1.0;
    bool dynamic = false;
    std::deque<mapping::FootprintBox> history;
  };
  const sim::World* world_;
  TruthObstacleConfig config_;
  std::vector<Track> tracks_;
  double last_t_s_ = -1.0;
  std::size_t agent_points_ = 0;
};

}  // namespace kestrel::evaluation
