// A motion that starts inside the map's inflation may leave it. The vehicle ends up within the
// inflation radius of an occupied voxel without touching it: a dodge pushed it toward a wall,
// it drifted in the wind, or the map newly saw a surface close by. Then every sample of every
// primitive from there was in an inflated voxel and the search found nothing ("search found no
// path (1 expansions, 44 primitives hit the map)"); the vehicle braked and stayed, and a walker
// coming along the corridor walked into it. The moving-obstacle rule (predicted_obstacles.hpp)
// is mirrored: inflated voxels do not block such a motion for up to kLeaveWithinS after its
// start, as long as it gets no nearer to an occupied voxel than it started (distance to the
// nearest occupied voxel's centre) and is never in an occupied voxel; once it is in a voxel
// that is not inflated it has left, and the inflation blocks it as usual from then on.
// Unknown voxels (with unknown_is_occupied) are not covered: they still block.
#pragma once

#include <Eigen/Core>

#include "kestrel/mapping/local_grid.hpp"

namespace kestrel::planning {

class StaticStart {
 public:
  static constexpr double kLeaveWithinS = 0.8;  // as PredictedObstacles::kLeaveWithinS

  StaticStart() = default;  // not inside anything
  // grid may be null (nothing is inside then).
  StaticStart(const mapping::LocalGrid* grid, const Eigen::Vector3d& start, double start_time_s);

  // Still leaving: the start was in an inflated voxel and no sample since has been outside it.
  bool leaving() const { return leaving_; }
  // A sample in an inflated voxel at p, t: true when it is allowed there (the rule above).
  bool allows(const Eigen::Vector3d& p, double t) const;
  // A sample outside the inflation was seen: the motion has left it.
  void left() { leaving_ = false; }
  double start_clearance_m() const { return start_clearance_m_; }

 private:
  const mapping::LocalGrid* grid_ = nullptr;
  bool leaving_ = false;
  double t0_ = 0.0;
  double start_clearance_m_ = 0.0;
};

// Distance from p to the centre of the nearest occupied voxel, searched out to max_m (max_m
// when there is none that near).
double occupied_clearance(const mapping::LocalGrid& grid, const Eigen::Vector3d& p, double max_m);

}  // namespace kestrel::planning
