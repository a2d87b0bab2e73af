#include "kestrel/perception/depth_projection.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>

namespace kestrel::perception {

ProjectionStats project_depth(const DepthImageView& depth, const PinholeCamera& camera,
                              const Eigen::Isometry3d& T_world_camera, const ProjectionConfig& config,
                              std::vector<Eigen::Vector3f>* points_world) {
  ProjectionStats stats;
  points_world->clear();
  const int stride = std::max(1, config.pixel_stride);
  const auto min_mm = static_cast<std::uint32_t>(std::ceil(config.min_depth_m * 1000.0));
  const auto max_mm = static_cast<std::uint32_t>(std::floor(config.max_depth_m * 1000.0));
  const float z_ground = static_cast<float>(config.floor_z_m + config.ground_cut_m);

  // p_world = t + z * (x(u) * c0 + y(v) * c1 + c2), with c = columns of R_world_camera:
  // the per-row part is computed once per row, the rest is three multiply-adds per pixel.
  const Eigen::Matrix3f R = T_world_camera.linear().cast<float>();
  const Eigen::Vector3f t = T_world_camera.translation().cast<float>();
  const Eigen::Vector3f c0 = R.col(0);
  std::vector<float> x_of_u;
  x_of_u.reserve(depth.width / stride + 1);
  for (int u = 0; u < depth.width; u += stride) {
    x_of_u.push_back(static_cast<float>((u - camera.cx) / camera.fx));
  }
  points_world->reserve(x_of_u.size() * (depth.height / stride + 1));

  for (int v = 0; v < depth.height; v += stride) {
    const Eigen::Vector3f row = static_cast<float>((v - camera.cy) / camera.fy) * R.col(1) + R.col(2);
    const auto* line = reinterpret_cast<const std::uint16_t*>(reinterpret_cast<const std::uint8_t*>(depth.data) +
                                                              static_cast<std::size_t>(v) * depth.step_bytes);
    std::uint32_t previous = 0;
    for (std::size_t k = 0; k < x_of_u.size(); ++k) {
      const std::uint32_t d = line[k * stride];
      ++stats.sampled;
      if (d == 0) {
        ++stats.no_return;
        previous = 0;
        continue;
      }
      if (previous != 0) {
        ++stats.neighbour_pairs;
        const std::uint32_t jump = d > previous ? d - previous : previous - d;
        const double limit = std::max<double>(config.jump_min_mm, config.jump_ratio * std::min(d, previous));
        if (jump > limit) ++stats.rough_pairs;
      }
      previous = d;
      if (d < min_mm || d > max_mm) {
        ++stats.out_of_range;
        continue;
      }
      const float z = 0.001f * static_cast<float>(d);
      const Eigen::Vector3f p = t + z * (x_of_u[k] * c0 + row);
      if (p.z() < z_ground) {
        ++stats.ground;
        continue;
      }
      points_world->push_back(p);
    }
  }
  stats.kept = points_world->size();
  return stats;
}

}  // namespace kestrel::perception
