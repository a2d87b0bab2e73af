// The solid shapes of the simulated world and their exact geometry: ray intersection,
// signed distance, bounding boxes and box overlap. These are the ground truth the depth
// renderer, the truth publisher and every benchmark are measured against.
//
// World frame (ENU, z up), metres. All shapes are closed solids: a ray that starts inside one
// hits it at t = 0, a touching (grazing) ray counts as a hit, a point on the surface has
// distance 0. Every function is pure and thread safe.
#pragma once

#include <string>

#include <Eigen/Core>

namespace kestrel::sim {

struct Aabb {
  Eigen::Vector3d min = Eigen::Vector3d::Constant(1e300);
  Eigen::Vector3d max = Eigen::Vector3d::Constant(-1e300);

  bool empty() const { return (min.array() > max.array()).any(); }
  void extend(const Eigen::Vector3d& p) { min = min.cwiseMin(p); max = max.cwiseMax(p); }
  void extend(const Aabb& b) { min = min.cwiseMin(b.min); max = max.cwiseMax(b.max); }
  bool overlaps(const Aabb& b) const { return (min.array() <= b.max.array()).all() && (b.min.array() <= max.array()).all(); }
  // Euclidean distance from p to the box (0 inside).
  double distance(const Eigen::Vector3d& p) const;
};

// origin + t * direction for t >= 0. direction need not be unit length: t is in units of
// |direction| (the depth renderer uses directions whose optical z is 1, so t is depth).
struct Ray {
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();
  Eigen::Vector3d direction = Eigen::Vector3d::UnitX();
};

// A box turned by yaw_rad about the world z axis (boxes and walls).
struct Box {
  Eigen::Vector3d center = Eigen::Vector3d::Zero();
  Eigen::Vector3d half_extents = Eigen::Vector3d::Constant(0.5);
  double yaw_rad = 0.0;
};

// A vertical cylinder from z_min to z_max (posts, trunks, cylinder-shaped agents).
struct Cylinder {
  Eigen::Vector2d center_xy = Eigen::Vector2d::Zero();
  double radius = 0.5;
  double z_min = 0.0;
  double z_max = 1.0;
};

// An ellipsoid with its axes along the world axes (people-sized agents).
struct Ellipsoid {
  Eigen::Vector3d center = Eigen::Vector3d::Zero();
  Eigen::Vector3d semi_axes = Eigen::Vector3d::Ones();
};

// The smallest t in [0, t_max] where the ray is on or inside the solid; false if none.
bool intersect(const Ray& ray, const Box& box, double t_max, double* t);
bool intersect(const Ray& ray, const Cylinder& cylinder, double t_max, double* t);
bool intersect(const Ray& ray, const Ellipsoid& ellipsoid, double t_max, double* t);
// The ground z = 0 as the half-space z <= 0.
bool intersect_floor(const Ray& ray, double t_max, double* t);

// Signed distance from p to the surface: positive outside, negative inside. Exact for boxes
// and cylinders; for ellipsoids by Eberly's robust bisection (converges to double precision).
double signed_distance(const Eigen::Vector3d& p, const Box& box);
double signed_distance(const Eigen::Vector3d& p, const Cylinder& cylinder);
double signed_distance(const Eigen::Vector3d& p, const Ellipsoid& ellipsoid);
// The closest surface point of an ellipsoid (from inside or outside), used by the distance.
Eigen::Vector3d closest_surface_point(const Eigen::Vector3d& p, const Ellipsoid& ellipsoid);

Aabb bounding_box(const Box& box);
Aabb bounding_box(const Cylinder& cylinder);
Aabb bounding_box(const Ellipsoid& ellipsoid);

// Whether the solid and the closed axis-aligned box share a point (exact).
bool overlaps(const Aabb& aabb, const Box& box);
bool overlaps(const Aabb& aabb, const Cylinder& cylinder);

// One static obstacle of a world: a box (boxes and walls) or a vertical cylinder.
struct StaticObstacle {
  enum class Kind { kBox, kCylinder };
  Kind kind = Kind::kBox;
  Box box;            // when kind == kBox
  Cylinder cylinder;  // when kind == kCylinder
  std::string key;    // where it came from, for messages: "static_obstacles.boxes[2]"

  static StaticObstacle make_box(const Box& b, std::string key);
  static StaticObstacle make_cylinder(const Cylinder& c, std::string key);
  Aabb bounds() const;
  double signed_distance(const Eigen::Vector3d& p) const;
  bool intersect(const Ray& ray, double t_max, double* t) const;
  bool overlaps(const Aabb& aabb) const;
};

}  // namespace kestrel::sim
