// PCL's VoxelGrid and EuclideanClusterExtraction (on a pcl::search::KdTree), behind the same
// shapes as Kestrel's VoxelFilter and Dbscan, as the reference they are tested and benchmarked
// against (components/perception/README.md, "PCL"). Target kestrel_perception_pcl_reference;
// no PCL type appears here, so a test or benchmark including this header compiles fast.
//
// Where they must agree:
// - PclVoxelGrid vs VoxelFilter: both cut space into cubes aligned to the world origin,
//   index = floor(x * (1/size)) in float; a voxel is kept with >= min_points_per_voxel points
//   and becomes their mean. Same voxels, exactly, when the two inverse sizes are the same float
//   (float(1.0 / size) == 1.0f / float(size): true for 0.05, 0.1, 0.2, 0.25); centroids equal
//   within float summation error (PCL sums in float, Kestrel in double). PCL orders its output
//   by voxel index, Kestrel by first hit.
// - PclEuclideanClusters vs Dbscan: Euclidean clusters are the connected components of the
//   "within tolerance" graph, kept if min_size <= size. DBSCAN's clusters are the components of
//   the same graph restricted to core points (>= min_points within eps, itself included), plus
//   border points. So: with min_points 1 and min_size 1 the partitions are identical; in
//   general, Euclidean clustering of the core points alone gives exactly DBSCAN's partition of
//   the core points. FLANN counts a neighbour at distance < tolerance, nanoflann here <= eps: they
//   differ only for a pair exactly eps apart (in float).
//
// PCL's VoxelGrid indexes voxels in an int32 over the cloud's bounding box and, past
// 2^31 - 1 voxels, warns and returns its input unfiltered; PclVoxelGrid throws instead.
// Not thread safe; buffers and PCL objects are reused between calls.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <vector>

#include "kestrel/perception/dbscan.hpp"
#include "kestrel/perception/voxel_filter.hpp"

namespace kestrel::perception::pcl_bridge {

class PclVoxelGrid {
 public:
  explicit PclVoxelGrid(const VoxelFilterConfig& config);  // throws std::invalid_argument
  ~PclVoxelGrid();

  // Throws std::invalid_argument (the extent and voxel count) when PCL's index would overflow.
  void filter(const std::vector<Eigen::Vector3f>& points, std::vector<Eigen::Vector3f>* centroids);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

class PclEuclideanClusters {
 public:
  // tolerance_m > 0, min_size >= 1; no upper size limit.
  PclEuclideanClusters(double tolerance_m, int min_size);  // throws std::invalid_argument
  ~PclEuclideanClusters();

  // (*labels)[i] is the cluster of points[i] or Dbscan::kNoise (in no kept cluster). Returns the
  // count. Clusters are numbered in the order of their lowest point index (PCL's own order,
  // largest first, is not kept: Dbscan numbers by first point too).
  int cluster(const std::vector<Eigen::Vector3f>& points, std::vector<int>* labels);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace kestrel::perception::pcl_bridge
