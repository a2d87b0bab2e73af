// The occupied voxels of the global map (OctoMap) as points, for export to point-cloud tools
// (kestrel-map-export writes them as PCD for CloudCompare / pcl_viewer). No PCL here.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <vector>

#include "kestrel/mapping/global_map.hpp"

namespace kestrel::mapping {

// The centre of every finest-resolution cell the map holds as occupied (log-odds at or above
// the map's threshold, OctoMap's rule), a pruned leaf of edge n cells giving its n^3 cells, in
// OctoMap's leaf order. World frame, metres. Throws std::length_error, before allocating, when
// there would be more than max_points (a huge pruned block).
std::vector<Eigen::Vector3f> occupied_voxel_centres(const GlobalMap& map, std::size_t max_points = 100'000'000);

}  // namespace kestrel::mapping
