// The kinodynamic search's result as a function of time: a chain of constant-acceleration
// motion primitives from the start state, optionally closed by the OBVP cubic to the goal
// (the analytic expansion). Times are relative to the path's start (t = 0 at the start state).
#pragma once

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "kestrel/planning/obvp.hpp"

namespace kestrel::planning {

struct KinodynamicPath {
  struct Primitive {
    Eigen::Vector3d position;      // at the primitive's start
    Eigen::Vector3d velocity;      // at the primitive's start
    Eigen::Vector3d acceleration;  // constant input, m/s^2
    double duration_s;
  };
  std::vector<Primitive> primitives;
  std::optional<ObvpCubic> shot;  // follows the primitives when the search reached the goal analytically
  Eigen::Vector3d start_acceleration = Eigen::Vector3d::Zero();  // the caller's start acceleration

  double duration() const;
  bool empty() const { return primitives.empty() && !shot; }
  // State at t in [0, duration()] (clamped). Acceleration is the piecewise input.
  void state_at(double t, Eigen::Vector3d* p, Eigen::Vector3d* v, Eigen::Vector3d* a) const;
  Eigen::Vector3d position_at(double t) const;
};

}  // namespace kestrel::planning
