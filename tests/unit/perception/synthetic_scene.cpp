#include "synthetic_scene.hpp"

#include <cmath>
#include <limits>

namespace kestrel::perception::test {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Slab test: smallest s > 0 with o + s d inside the box.
double hit_box(const Box& b, const Eigen::Vector3d& o, const Eigen::Vector3d& d) {
  double t0 = 0.0, t1 = kInf;
  for (int a = 0; a < 3; ++a) {
    if (std::abs(d[a]) < 1e-12) {
      if (o[a] < b.lo[a] || o[a] > b.hi[a]) return kInf;
      continue;
    }
    double ta = (b.lo[a] - o[a]) / d[a], tb = (b.hi[a] - o[a]) / d[a];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
    if (t0 > t1) return kInf;
  }
  return t0 > 0.0 ? t0 : kInf;
}

double hit_cylinder(const Cylinder& c, const Eigen::Vector3d& o, const Eigen::Vector3d& d) {
  double best = kInf;
  // Side: |(o + s d)_xy - c|^2 = r^2.
  const Eigen::Vector2d oc = o.head<2>() - c.center;
  const Eigen::Vector2d dx = d.head<2>();
  const double A = dx.squaredNorm(), B = 2 * oc.dot(dx), C = oc.squaredNorm() - c.radius * c.radius;
  if (A > 1e-12) {
    const double disc = B * B - 4 * A * C;
    if (disc >= 0) {
      for (double s : {(-B - std::sqrt(disc)) / (2 * A), (-B + std::sqrt(disc)) / (2 * A)}) {
        const double z = o.z() + s * d.z();
        if (s > 0 && z >= c.z_lo && z <= c.z_hi) best = std::min(best, s);
      }
    }
  }
  // Caps.
  if (std::abs(d.z()) > 1e-12) {
    for (double zc : {c.z_lo, c.z_hi}) {
      const double s = (zc - o.z()) / d.z();
      if (s > 0 && (o.head<2>() + s * dx - c.center).norm() <= c.radius) best = std::min(best, s);
    }
  }
  return best;
}

}  // namespace

double Scene::depth_at(const PinholeCamera& cam, const Eigen::Isometry3d& T, double u, double v) const {
  const Eigen::Vector3d o = T.translation();
  const Eigen::Vector3d d = T.linear() * cam.ray(u, v);  // optical z = 1, so s is the depth
  double s = kInf;
  if (floor && d.z() < -1e-12) s = std::min(s, -o.z() / d.z());
  for (const Box& b : boxes) s = std::min(s, hit_box(b, o, d));
  for (const Cylinder& c : cylinders) s = std::min(s, hit_cylinder(c, o, d));
  if (!(s < kInf) || s * d.norm() > max_range_m) return 0.0;
  return s;
}

std::vector<std::uint16_t> Scene::render(const PinholeCamera& cam, const Eigen::Isometry3d& T) const {
  std::vector<std::uint16_t> img(static_cast<std::size_t>(cam.width) * cam.height, 0);
  for (int j = 0; j < cam.height; ++j) {
    for (int i = 0; i < cam.width; ++i) {
      const double z = depth_at(cam, T, i, j);
      const long mm = std::lround(z * 1000.0);
      img[static_cast<std::size_t>(j) * cam.width + i] = mm > 65535 ? 0 : static_cast<std::uint16_t>(mm);
    }
  }
  return img;
}

Eigen::Isometry3d level_camera(const Eigen::Vector3d& position, double yaw_rad) {
  Eigen::Isometry3d T_world_body = Eigen::Isometry3d::Identity();
  T_world_body.linear() = Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  T_world_body.translation() = position;
  return T_world_body * kestrel::camera_extrinsic(Eigen::Vector3d::Zero(), 0, 0, 0);
}

}  // namespace kestrel::perception::test
