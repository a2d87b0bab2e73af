#include "kestrel/perception/cluster_measurement.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace kestrel::perception {
namespace {

// Within this many pixels of the image border a silhouette is cut by it (the sampling
// stride plus one).
constexpr double kBorderPx = 3.0;
// A side is blocked when at least this share of its edge points is.
constexpr double kBlockedShare = 0.3;

struct EdgeProbe {
  int tested = 0;
  int blocked = 0;
  bool is_blocked() const { return tested > 0 && blocked >= kBlockedShare * tested; }
};

// Looks one voxel beyond the point p (world) in image direction (du, dv): the border or a
// nearer surface there blocks this side of the silhouette.
void probe(const ViewContext& view, const Eigen::Vector3f& p, double du, double dv, double voxel, double margin,
           EdgeProbe* e) {
  const PinholeCamera& cam = *view.camera;
  const Eigen::Vector3d q = view.T_camera_world * p.cast<double>();
  if (q.z() <= 0.05) return;
  const double step = std::max(kBorderPx + 1.0, cam.fx * voxel / q.z());
  const double u = cam.fx * q.x() / q.z() + cam.cx + du * step;
  const double v = cam.fy * q.y() / q.z() + cam.cy + dv * step;
  ++e->tested;
  const long i = std::lround(u), j = std::lround(v);
  if (i < 0 || j < 0 || i >= cam.width || j >= cam.height) {
    ++e->blocked;
    return;
  }
  const std::uint16_t d = view.depth->at(static_cast<int>(i), static_cast<int>(j));
  if (d != 0 && 0.001 * d < q.z() - margin) ++e->blocked;
}

}  // namespace

ClusterMeasurement measure_cluster(const std::vector<Eigen::Vector3f>& centroids,
                                   const std::vector<std::uint32_t>& counts,
                                   const std::vector<Eigen::Vector2f>& z_ranges,
                                   const std::vector<std::uint32_t>& members, const Eigen::Vector3d& sensor_origin,
                                   double stamp_s, const MeasurementConfig& config, const ViewContext* view) {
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
  m.mean = mean;

  Eigen::Vector2d ray = (mean - sensor_origin).head<2>();
  ray = ray.norm() > 1e-6 ? Eigen::Vector2d(ray.normalized()) : Eigen::Vector2d(1.0, 0.0);
  m.ray = ray;
  const Eigen::Vector2d lateral(-ray.y(), ray.x());
  double spread = 0.0;
  m.s_min = std::numeric_limits<double>::infinity();
  m.s_max = -m.s_min;
  for (std::uint32_t k : members) {
    const double s = lateral.dot((centroids[k].cast<double>() - mean).head<2>());
    spread += counts[k] * s * s;
    m.s_min = std::min(m.s_min, s);
    m.s_max = std::max(m.s_max, s);
  }
  const double v = config.voxel_size_m;
  m.radius_seen = std::sqrt(3.0 * (spread / weight + v * v / 12.0));

  const bool aware = config.method == MeasurementConfig::Method::kVisibilityAware;
  m.grounded = aware && lo.z() <= config.floor_z_m + config.ground_cut_m + config.floor_touch_margin_m;
  m.z_bottom = m.grounded ? config.floor_z_m : lo.z();
  m.z_top = hi.z();

  if (aware && view != nullptr && view->depth != nullptr && view->camera != nullptr) {
    // The camera's image axes: u grows to the right of the view, i.e. toward -lateral.
    EdgeProbe left, right, top, bottom;
    for (std::uint32_t k : members) {
      const Eigen::Vector3f& p = centroids[k];
      const double s = lateral.dot((p.cast<double>() - mean).head<2>());
      if (s >= m.s_max - v) probe(*view, p, -1.0, 0.0, v, config.occluder_margin_m, &left);
      if (s <= m.s_min + v) probe(*view, p, +1.0, 0.0, v, config.occluder_margin_m, &right);
      if (p.z() >= hi.z() - v) probe(*view, p, 0.0, -1.0, v, config.occluder_margin_m, &top);
      if (!m.grounded && p.z() <= lo.z() + v) probe(*view, p, 0.0, +1.0, v, config.occluder_margin_m, &bottom);
    }
    m.blocked_left = left.is_blocked();
    m.blocked_right = right.is_blocked();
    m.blocked_top = top.is_blocked();
    m.blocked_bottom = bottom.is_blocked();
  }
  m.radius_valid = !m.blocked_left && !m.blocked_right;
  m.height_valid = !m.blocked_top && !m.blocked_bottom;
  m.point_count = static_cast<std::uint32_t>(members.size());

  // The box of the points themselves (each voxel centroid stands for a cube of side v).
  lo.head<2>() -= Eigen::Vector2d::Constant(0.5 * v);
  hi.head<2>() += Eigen::Vector2d::Constant(0.5 * v);
  m.footprint.stamp_s = stamp_s;
  m.footprint.center_m = 0.5 * (lo + hi);
  m.footprint.half_extent_m = 0.5 * (hi - lo);
  estimate_center(config, nullptr, &m);
  return m;
}

void estimate_center(const MeasurementConfig& config, const Eigen::Vector2d* prior, ClusterMeasurement* m) {
  const double base = config.noise_m * config.noise_m;
  if (config.method == MeasurementConfig::Method::kCentroid) {
    m->center = m->mean;
    m->size = Eigen::Vector2d(m->radius_seen, 0.5 * (m->z_top - m->z_bottom));
    m->covariance = Eigen::Matrix3d::Identity() * base;
    return;
  }
  const double recon = config.reconstructed_noise_m * config.reconstructed_noise_m;
  const double unseen = config.unobserved_noise_m * config.unobserved_noise_m;
  const double q = 0.25 * config.voxel_size_m;  // voxel centroids sit this far inside the true edge
  const Eigen::Vector2d lateral(-m->ray.y(), m->ray.x());

  // Lateral: from the whole width, or one radius in from the one free edge.
  double radius = m->radius_seen, offset = 0.0, var_lateral = base, var_depth = base;
  if (!m->radius_valid) {
    if (prior != nullptr) radius = std::max(radius, prior->x());
    if (prior != nullptr && m->blocked_left != m->blocked_right) {
      offset = m->blocked_left ? m->s_min - q + radius : m->s_max + q - radius;
      var_lateral = recon;
    } else {
      var_lateral = unseen;
    }
    var_depth = prior != nullptr ? recon : unseen;
  }
  // Vertical: between a free top and the floor (or a free bottom), else from one free end and
  // the prior half height.
  const bool top_free = !m->blocked_top, bottom_free = !m->blocked_bottom;
  double z = 0.5 * (m->z_bottom + m->z_top), half_height = 0.5 * (m->z_top - m->z_bottom), var_z = base;
  if (!(top_free && bottom_free)) {
    if (prior != nullptr && top_free) {
      z = m->z_top - prior->y();
      var_z = recon;
    } else if (prior != nullptr && bottom_free) {
      z = m->z_bottom + prior->y();
      var_z = recon;
    } else {
      var_z = unseen;
    }
    if (prior != nullptr) half_height = std::max(half_height, prior->y());
  }
  m->center.head<2>() = m->mean.head<2>() + offset * lateral + config.surface_offset_ratio * radius * m->ray;
  m->center.z() = z;
  m->size = Eigen::Vector2d(radius, half_height);
  Eigen::Vector3d l(lateral.x(), lateral.y(), 0.0), h(m->ray.x(), m->ray.y(), 0.0);
  m->covariance = var_lateral * l * l.transpose() + var_depth * h * h.transpose() +
                  var_z * Eigen::Vector3d::UnitZ() * Eigen::Vector3d::UnitZ().transpose();
}

}  // namespace kestrel::perception
