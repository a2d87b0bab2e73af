// Dynamic-obstacle-avoiding kinodynamic A* (paper §IV-A, after Fast-Planner's kinodynamic A*).
//
// States are double-integrator (p, v) with a time; a node expands into motion primitives
// p(s) = p + v s + a s^2 / 2 for every sampled acceleration a (|a| <= a_max, a grid of
// acc_samples_per_axis values per axis) and every duration in primitive_durations_s. Edge cost
// (|a|^2 + rho) tau, so a path costs ∫|u|^2 + rho T (eq. 2); the heuristic is
// heuristic_weight * J(T*) of the closed-form OBVP to the goal (obvp.hpp; with the end velocity
// free for a local target, fixed for the final goal). The OBVP cubic to the goal is tried from
// every popped node (analytic expansion; for a goal at rest only within shot_distance_m of it,
// since a cubic cannot cruise and then brake, and primitives can); a local target is also
// reached by a node within goal_tolerance_m. After the first complete path, up to
// shot_refinement_expansions more nodes are expanded and the cheapest complete path is kept
// (total ∫|u|^2 + ρT). Without one, the search ends at the first node horizon_m from the start.
// Nodes are merged by (voxel of resolution_m, time slot of time_resolution_s).
//
// A primitive is valid when its samples (every check_step_m along it) stay inside the local grid,
// in the flight box (map bounds and altitude band), out of inflated (and, if configured, unknown) voxels, and out of every
// moving ellipsoid at the same time (eq. 3): sample time t0 + t_node + s against c_j(t0 + t_node + s).
// The time origin is the start state's time start_time_s, set for every search (static ones too).
//
// Not thread safe (reuses its node pool); one instance per planning thread.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <vector>

#include "kestrel/mapping/local_grid.hpp"
#include "kestrel/planning/kinodynamic_path.hpp"
#include "kestrel/planning/predicted_obstacles.hpp"

namespace kestrel::planning {

struct KinodynamicSearchConfig {
  double max_velocity_mps = 2.5;
  double max_acceleration_mps2 = 3.0;
  int acc_samples_per_axis = 5;                    // odd, >= 3: {-a_max, ..., 0, ..., a_max}
  std::vector<double> primitive_durations_s = {0.4, 0.8};
  double rho = 30.0;                               // time weight in ∫|u|^2 + rho T, m^2/s^4
  double heuristic_weight = 5.0;                   // >= 1; > 1 trades optimality for speed
  double resolution_m = 0.3;                       // node merging voxel
  double time_resolution_s = 0.0;                  // node merging time slot; 0 merges across time
  double horizon_m = 4.5;                          // a node this far from the start ends the search
  double goal_tolerance_m = 0.2;                   // a node this close to a local target ends the search
  double shot_distance_m = 100.0;                   // shots to a goal at rest start only this close to it
  int shot_refinement_expansions = 20;             // expansions after the first complete path, for a cheaper one
  double check_step_m = 0.1;                       // spacing of collision samples along a primitive
  int max_expansions = 400;
  int max_nodes = 30000;
  double min_altitude_m = 0.5;                     // the flight box: z in [min, max] ...
  double max_altitude_m = 2.0;
  Eigen::Vector2d box_min_xy = Eigen::Vector2d::Constant(-1e300);  // ... and x, y in [box_min_xy, box_max_xy]
  Eigen::Vector2d box_max_xy = Eigen::Vector2d::Constant(1e300);
  bool unknown_is_occupied = false;
  bool check_dynamic = true;                       // false: ablation without moving-ellipsoid checks
  void validate() const;                           // throws std::invalid_argument naming the field
};

struct SearchRequest {
  double start_time_s = 0.0;  // absolute time of the start state (clock of the obstacle stamps)
  Eigen::Vector3d start_position = Eigen::Vector3d::Zero();
  Eigen::Vector3d start_velocity = Eigen::Vector3d::Zero();
  Eigen::Vector3d start_acceleration = Eigen::Vector3d::Zero();
  Eigen::Vector3d goal_position = Eigen::Vector3d::Zero();
  Eigen::Vector3d goal_velocity = Eigen::Vector3d::Zero();
  bool free_end_velocity = false;  // a local target: arrive at any velocity (goal_velocity unused)
  double horizon_m = 0.0;          // > 0: replaces the configured horizon (an escape ends nearer)
  int max_expansions = 0;          // > 0: replaces the configured budget
  const mapping::LocalGrid* grid = nullptr;           // nullptr: no static map and no bounds
  const PredictedObstacles* obstacles = nullptr;      // nullptr: none
};

enum class SearchStatus { kReachedGoal, kReachedHorizon, kNoPath };
const char* to_string(SearchStatus s);

struct SearchResult {
  SearchStatus status = SearchStatus::kNoPath;
  KinodynamicPath path;
  int expansions = 0;
  int nodes = 0;
  int rejected_static = 0;   // primitives rejected by the grid, bounds or altitude band
  int rejected_dynamic = 0;  // primitives rejected by a moving ellipsoid
};

class KinodynamicSearch {
 public:
  explicit KinodynamicSearch(const KinodynamicSearchConfig& config);
  ~KinodynamicSearch();
  KinodynamicSearch(const KinodynamicSearch&) = delete;
  KinodynamicSearch& operator=(const KinodynamicSearch&) = delete;

  SearchResult search(const SearchRequest& request);

  // The validity test the search applies to one primitive that starts at t_rel after the
  // request's start time from state (p, v) with input a for tau seconds. *dynamic_hit (if
  // given) tells whether a moving ellipsoid (rather than the map) rejected it.
  bool primitive_free(const SearchRequest& request, double t_rel, const Eigen::Vector3d& p,
                      const Eigen::Vector3d& v, const Eigen::Vector3d& a, double tau,
                      bool* dynamic_hit = nullptr) const;

  const KinodynamicSearchConfig& config() const { return config_; }

 private:
  struct Impl;
  KinodynamicSearchConfig config_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace kestrel::planning
