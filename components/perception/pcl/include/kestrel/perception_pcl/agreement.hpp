// How far Kestrel's voxel filter and DBSCAN agree with the PCL reference (reference.hpp) on one
// frame, as the agreement tests assert and the benchmark reports. No PCL type here; part of
// kestrel_perception_pcl_reference.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <vector>

namespace kestrel::perception::pcl_bridge {

// Clusters renumbered by their lowest point index (noise, any negative label, becomes -1), so
// two labelings of the same partition compare equal element for element.
std::vector<int> canonical_labels(const std::vector<int>& labels);

// Core points of DBSCAN by its definition, O(n^2): at least min_points points q (p itself
// included) with |p - q|^2 <= eps^2, computed in float as Dbscan's kd-tree does.
std::vector<bool> core_points(const std::vector<Eigen::Vector3f>& points, double eps_m, int min_points);

// Adjusted Rand index (Hubert & Arabie 1985) of two labelings of the same points; every noise
// point (negative label) counts as a cluster of its own. 1 = identical partitions.
double adjusted_rand_index(const std::vector<int>& a, const std::vector<int>& b);

// Clusters (non-negative labels) of `a` whose point set is exactly a cluster of `b`.
int identical_clusters(const std::vector<int>& a, const std::vector<int>& b);

struct VoxelAgreement {
  std::size_t kestrel_voxels = 0, pcl_voxels = 0;
  std::size_t unmatched = 0;         // voxels (by index) in one output and not the other
  double max_centroid_diff_m = 0.0;  // over matched voxels, largest |Kestrel - PCL| coordinate
};
// Matches each PCL centroid to the nearest Kestrel centroid in its voxel (floor(c * (1/size)),
// float) or a neighbouring one (PCL's float sums can put a mean an ulp outside its voxel).
VoxelAgreement compare_voxels(const std::vector<Eigen::Vector3f>& kestrel, const std::vector<Eigen::Vector3f>& pcl,
                              double voxel_size_m);

}  // namespace kestrel::perception::pcl_bridge
