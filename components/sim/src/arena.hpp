// Internal: the agents' floor plan (xy bounds and static footprints) and the search for the
// first contact of a disc moving on a parabola p0 + v t + a t^2 / 2.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "kestrel/sim/agents.hpp"

namespace kestrel::sim {

struct Footprint {
  bool circle = true;
  Eigen::Vector2d center = Eigen::Vector2d::Zero();
  double radius = 0.0;                             // circle
  Eigen::Vector2d half = Eigen::Vector2d::Zero();  // rectangle, in its own axes
  double c = 1.0, s = 0.0;                         // rectangle yaw
  double z_min = 0.0, z_max = 0.0;
  Eigen::Vector2d min_xy, max_xy;  // bounding rectangle

  // Signed distance in the plane and its gradient (the outward normal at the closest point).
  double sdf(const Eigen::Vector2d& p, Eigen::Vector2d* gradient) const;
};

Footprint footprint_of(const StaticObstacle& obstacle);
// The gap between two footprints in the plane: exact when apart, negative when they overlap.
double footprint_gap(const Footprint& a, const Footprint& b);

struct AgentArena::Impl {
  Eigen::Vector2d min_xy, max_xy;
  std::vector<Footprint> footprints;
};

struct Contact {
  double tau = 0.0;                               // time from the start of the motion
  Eigen::Vector2d normal = Eigen::Vector2d::Zero();  // unit, pointing back into free space
};

// The first time tau in [0, duration] at which a disc of radius_m (height height_m) moving on the
// parabola leaves free space: crosses a bound line (exactly, by the quadratic formula) or
// touches a footprint (sampled every <= 2 cm of travel, then bisected to ~1e-12 s; a graze
// deeper than ~0.2 mm cannot be missed between samples). tau is the last free instant.
bool first_contact(const AgentArena::Impl& arena, double radius_m, double height_m, const Eigen::Vector2d& p0,
                   const Eigen::Vector2d& v, const Eigen::Vector2d& a, double duration, Contact* contact);

}  // namespace kestrel::sim
