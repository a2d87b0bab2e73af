// 26-connected A* over the free (not inflated) voxels of a LocalGrid, confined to the box around
// the two end points grown by margin_m. EGO-Planner's way of finding a collision-free path around
// a colliding stretch of the initial trajectory, from which the static anchors are built
// (anchor_builder.hpp). Not thread safe (reuses its buffers).
#pragma once

#include <Eigen/Core>
#include <vector>

#include "kestrel/mapping/local_grid.hpp"

namespace kestrel::planning {

class GridAstar {
 public:
  // Returns false when either end is outside the grid or no path exists within the box or
  // max_expansions. *path receives voxel centres from `from`'s voxel to `to`'s voxel; the end
  // voxels themselves may be occupied (the search leaves and enters them).
  bool search(const mapping::LocalGrid& grid, const Eigen::Vector3d& from, const Eigen::Vector3d& to,
              double margin_m, bool unknown_is_occupied, int max_expansions, std::vector<Eigen::Vector3d>* path);

 private:
  std::vector<float> g_;
  std::vector<int> parent_;
  std::vector<uint32_t> stamp_;  // generation in which g_/parent_ were written
  std::vector<uint8_t> closed_;
  uint32_t generation_ = 0;
};

}  // namespace kestrel::planning
