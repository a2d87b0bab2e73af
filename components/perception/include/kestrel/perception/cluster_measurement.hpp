// From a cluster's points to the centre and size the tracker measures (paper §III-A/C), with
// two corrections for what a depth camera cannot see:
//  - it sees only the front of a body: the centroid of a round body's visible half lies
//    (pi/4) R in front of its axis when the pixels sample it evenly across its width R on
//    either side, so the centre is put surface_offset_ratio * R behind the centroid along the
//    horizontal viewing ray, R estimated from the lateral spread (sqrt(3) sigma of an even
//    spread, plus the voxel's own share voxel^2 / 12);
//  - the ground cut hides its feet: a cluster reaching down to the cut stands on the floor,
//    so its vertical extent is taken down to floor_z_m.
// surface_offset_ratio = 0 and extend_to_floor = false give the plain centroid (the paper's
// baseline and, as far as the paper says, its own method).
#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "kestrel/perception/tracker.hpp"

namespace kestrel::perception {

struct MeasurementConfig {
  double surface_offset_ratio = 0.7853981633974483;  // pi / 4
  bool extend_to_floor = true;
  double floor_touch_margin_m = 0.1;  // above floor_z_m + ground_cut_m, still touching
  double floor_z_m = 0.0;
  double ground_cut_m = 0.15;
  double voxel_size_m = 0.1;
};

// members: indices into the voxel arrays (centroids, counts, z_ranges as VoxelFilter gives
// them). sensor_origin: the camera centre in the world.
ClusterMeasurement measure_cluster(const std::vector<Eigen::Vector3f>& centroids,
                                   const std::vector<std::uint32_t>& counts,
                                   const std::vector<Eigen::Vector2f>& z_ranges,
                                   const std::vector<std::uint32_t>& members, const Eigen::Vector3d& sensor_origin,
                                   double stamp_s, const MeasurementConfig& config);

}  // namespace kestrel::perception
