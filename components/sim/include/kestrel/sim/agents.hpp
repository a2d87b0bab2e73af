// Moving agents (people-sized ellipsoids or cylinders) with exact ground truth: the position,
// velocity and extent of every agent at any time t. The moving obstacles of paper §V (Table I
// walkers; Table II agents moving with constant velocity and reversing at the map bounds).
//
// Agents walk on the floor (centre height = half their height) in the xy plane. Every motion is
// precomputed as a piecewise polynomial (constant velocity or constant acceleration pieces) from
// the spec and its seed alone, so a query at t is exact and the same for the same spec, whatever
// the order of queries. Agents bounce (mirror reflection of velocity and acceleration) off the
// world bounds and the footprints of static obstacles lower than their height, as a disc of
// their footprint radius; they pass through each other. Units: metres, seconds, world frame.
#pragma once

#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <variant>
#include <vector>

#include <Eigen/Core>

#include "kestrel/common/ellipsoid.hpp"
#include "kestrel/sim/primitives.hpp"

namespace kestrel::sim {

enum class AgentShape { kEllipsoid, kCylinder };

// Straight at constant velocity, bouncing at the bounds and obstacles (the paper's benchmark).
struct ConstantVelocityMotion {
  Eigen::Vector2d velocity_mps = Eigen::Vector2d::Zero();
};
// Straight legs between waypoints at a constant speed, standing dwell_s at each one; cyclic
// goes last -> first, otherwise back and forth. No bouncing: legs must be free (validated).
struct WaypointMotion {
  std::vector<Eigen::Vector2d> waypoints;  // the agent starts at waypoints[0]
  double speed_mps = 1.0;
  double dwell_s = 0.0;
  bool cyclic = false;
};
// Constant-velocity walking for go_s, standing still for stop_s, repeated; phase_s is where in
// that cycle the agent is at t = 0. The standstill exercises the map's Re-Free.
struct StopAndGoMotion {
  Eigen::Vector2d velocity_mps = Eigen::Vector2d::Zero();
  double go_s = 3.0;
  double stop_s = 2.0;
  double phase_s = 0.0;
};
// A new random acceleration (uniform direction, magnitude in [accel_min, accel_max]) every
// segment_s, drawn so that the speed stays in [speed_min, speed_max] over the segment; when no
// draw of 32 satisfies that, the segment is unaccelerated (counted in accel_fallbacks()).
struct RandomAccelerationMotion {
  Eigen::Vector2d initial_velocity_mps = Eigen::Vector2d::Zero();
  double accel_min_mps2 = 1.0;
  double accel_max_mps2 = 5.0;
  double speed_min_mps = 0.3;
  double speed_max_mps = 3.0;
  double segment_s = 0.5;
  uint64_t seed = 1;
};
using Motion = std::variant<ConstantVelocityMotion, WaypointMotion, StopAndGoMotion, RandomAccelerationMotion>;

struct AgentSpec {
  AgentShape shape = AgentShape::kEllipsoid;
  Eigen::Vector3d size_m = Eigen::Vector3d(0.6, 0.6, 1.8);  // full extents x, y, z
  Eigen::Vector2d start_xy = Eigen::Vector2d::Zero();       // ignored for WaypointMotion
  Motion motion = ConstantVelocityMotion{};
  std::string key;  // where it came from, for messages

  double footprint_radius() const { return 0.5 * size_m.head<2>().maxCoeff(); }
};

struct AgentState {
  AgentShape shape = AgentShape::kEllipsoid;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // centre
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
  Eigen::Vector3d semi_axes = Eigen::Vector3d::Ones();  // cylinder: (radius, radius, half height)

  Ellipsoid ellipsoid() const { return {position, semi_axes}; }
  Cylinder cylinder() const;
  // The agent as the planner's moving ellipsoid at `stamp`. A cylinder gives the smallest
  // axis-aligned ellipsoid containing it: semi-axes (sqrt(3/2) r, sqrt(3/2) r, sqrt(3) h/2).
  MovingEllipsoid moving_ellipsoid(double stamp) const;
  double signed_distance(const Eigen::Vector3d& p) const;
  bool intersect(const Ray& ray, double t_max, double* t) const;
};

// The floor plan agents walk in: xy bounds and the footprints of the static obstacles.
// Immutable, cheap to copy (shared).
class AgentArena {
 public:
  AgentArena(const Eigen::Vector2d& min_xy, const Eigen::Vector2d& max_xy,
             const std::vector<StaticObstacle>& obstacles);
  // Distance from a disc (centre p, radius r, standing from the floor up to height_m) to the
  // nearest footprint or bound it would bounce off; negative when overlapping.
  double clearance(const Eigen::Vector2d& p, double radius_m, double height_m) const;
  struct Impl;
  const Impl& impl() const { return *impl_; }

 private:
  std::shared_ptr<const Impl> impl_;
};

class Agent {
 public:
  Agent(AgentSpec spec, AgentArena arena);
  ~Agent();
  Agent(const Agent&) = delete;
  Agent& operator=(const Agent&) = delete;

  // Exact state at t (t < 0 reads as t = 0). Thread safe: motion beyond what is precomputed is
  // extended under a lock, deterministically.
  AgentState state(double t) const;
  // Centre positions from t0 to t1: every corner of the motion plus points every <= 0.1 s on
  // accelerated pieces (for drawing).
  std::vector<Eigen::Vector3d> path(double t0, double t1) const;
  const AgentSpec& spec() const { return spec_; }
  // Segments of the random-acceleration model that found no feasible acceleration so far.
  int accel_fallbacks() const;

  struct Piece {  // p(t) = p0 + v (t - t0) + a (t - t0)^2 / 2 on [t0, next piece's t0)
    double t0;
    Eigen::Vector2d p0, v, a;
  };
  class Generator;  // produces pieces in time order (src/agent_motion.cpp)

 private:
  void extend_to(double t) const;  // requires mutex_ held
  AgentSpec spec_;
  mutable std::mutex mutex_;
  mutable std::vector<Piece> pieces_;
  mutable double covered_until_s_ = 0.0;
  std::unique_ptr<Generator> generator_;
};

}  // namespace kestrel::sim
