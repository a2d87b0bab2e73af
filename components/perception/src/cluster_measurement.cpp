#include "kestrel/perception/cluster_measurement.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace kestrel::perception {

ClusterMeasurement measure_cluster(const std::vector<Eigen::Vector3f>& centroids,
                                   const std::vector<std::uint32_t>& counts,
                                   const std::vector<Eigen::Vector2f>& z_ranges,
                                   const std::vector<std::uint32_t>& members, const Eigen::Vector3d& sensor_origin,
                                   double stamp_s, const MeasurementConfig& config) {
  ClusterMeasurement m;
  double weight = 0.0;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector3d hi = -lo;
  for (std::uint32_t k : members) {
    const Eigen::Vector3d c = centroids[k].cast<double>();
    mean += counts[k] * c;
    weight += counts[k];
    lo = lo.cwiseMin(c);
    hi = hi.cwiseMax(c);
    lo.z() = std::min<double>(lo.z(), z_ranges[k].x());
    hi.z() = std::max<double>(hi.z(), z_ranges[k].y());
  }
  mean /= weight;

  Eigen::Vector2d ray = (mean - sensor_origin).head<2>();
  ray = ray.norm() > 1e-6 ? Eigen::Vector2d(ray.normalized()) : Eigen::Vector2d(1.0, 0.0);
  const Eigen::Vector2d lateral(-ray.y(), ray.x());
  double spread = 0.0;
  for (std::uint32_t k : members) {
    const double s = lateral.dot((centroids[k].cast<double>() - mean).head<2>());
    spread += counts[k] * s * s;
  }
  const double v = config.voxel_size_m;
  const double radius = std::sqrt(3.0 * (spread / weight + v * v / 12.0));

  double z_bottom = lo.z();
  const double z_top = hi.z();
  if (config.extend_to_floor && z_bottom <= config.floor_z_m + config.ground_cut_m + config.floor_touch_margin_m) {
    z_bottom = config.floor_z_m;
  }
  m.center.head<2>() = mean.head<2>() + config.surface_offset_ratio * radius * ray;
  m.center.z() = 0.5 * (z_bottom + z_top);
  m.size = Eigen::Vector2d(radius, 0.5 * (z_top - z_bottom));
  m.point_count = static_cast<std::uint32_t>(members.size());

  // The box of the points themselves (each voxel centroid stands for a cube of side v).
  lo.head<2>() -= Eigen::Vector2d::Constant(0.5 * v);
  hi.head<2>() += Eigen::Vector2d::Constant(0.5 * v);
  m.footprint.stamp_s = stamp_s;
  m.footprint.center = 0.5 * (lo + hi);
  m.footprint.half_extent = 0.5 * (hi - lo);
  return m;
}

}  // namespace kestrel::perception
