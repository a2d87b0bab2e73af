#include "kestrel/mapping_export/occupied_voxels.hpp"

#include <stdexcept>
#include <string>

namespace kestrel::mapping {

std::vector<Eigen::Vector3f> occupied_voxel_centres(const GlobalMap& map, std::size_t max_points) {
  const Eigen::Vector3i lo = Eigen::Vector3i::Constant(GlobalMap::kMinKey);
  const Eigen::Vector3i hi = Eigen::Vector3i::Constant(GlobalMap::kMaxKey);
  const LogOddsModel& model = map.model();
  std::size_t total = 0;
  map.for_each_leaf(lo, hi, [&](const Eigen::Vector3i&, int edge, float log_odds) {
    if (model.occupied(log_odds)) total += static_cast<std::size_t>(edge) * edge * edge;
  });
  if (total > max_points) {
    throw std::length_error("the map holds " + std::to_string(total) + " occupied cells, more than the limit of " +
                            std::to_string(max_points) + " points");
  }
  const double res = map.config().resolution_m;
  std::vector<Eigen::Vector3f> centres;
  centres.reserve(total);
  map.for_each_leaf(lo, hi, [&](const Eigen::Vector3i& base, int edge, float log_odds) {
    if (!model.occupied(log_odds)) return;
    for (int z = 0; z < edge; ++z)
      for (int y = 0; y < edge; ++y)
        for (int x = 0; x < edge; ++x) {
          // Cell k covers [k * res, (k + 1) * res) (GlobalMap::key_of): its centre is (k + 0.5) * res.
          const Eigen::Array3d key = (base + Eigen::Vector3i(x, y, z)).cast<double>().array();
          centres.push_back(((key + 0.5) * res).matrix().cast<float>());
        }
  });
  return centres;
}

}  // namespace kestrel::mapping
