// Internal: ray-primitive kernels specialised for one camera pose (the depth renderer's inner
// loop). Everything that depends only on the pose and the primitive is computed once per frame:
// pixel (u, v) looks along d = R (a, b, 1), so in a primitive's own frame the direction is
// affine in the pixel's normalised coordinates, dl = m0 a + (m1 b + m2), and the origin is a
// constant. Slabs are crossed in inverse depth (w = 1 / t = dl_k / (plane - ol_k)), so a box
// costs one division per pixel and a quadric one square root and one or two divisions.
// t is the ray parameter of d, i.e. the optical z. The renderer's rasterised and brute-force
// paths share these kernels (bit-identical results); World::raycast's generic kernels agree to
// rounding.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Core>

#include "kestrel/sim/agents.hpp"
#include "kestrel/sim/primitives.hpp"

namespace kestrel::sim {

class FrameKernel {
 public:
  enum class Kind { kBox, kCylinder, kEllipsoid, kContainsCamera };

  static FrameKernel of(const StaticObstacle& o, const Eigen::Matrix3d& R, const Eigen::Vector3d& cam) {
    if (o.kind == StaticObstacle::Kind::kBox) return box(o.box, R, cam);
    return cylinder(o.cylinder, R, cam);
  }
  static FrameKernel of(const AgentState& a, const Eigen::Matrix3d& R, const Eigen::Vector3d& cam) {
    if (a.shape == AgentShape::kCylinder) return cylinder(a.cylinder(), R, cam);
    return ellipsoid(a.ellipsoid(), R, cam);
  }

  Kind kind() const { return kind_; }

  // The part of the local direction that is constant along image row b.
  struct Row {
    double x, y, z;
  };
  Row row(double b) const { return {m1_.x() * b + m2_.x(), m1_.y() * b + m2_.y(), m1_.z() * b + m2_.z()}; }

  // Depth of the hit of pixel column a on row r, if any; K must be kind() (the caller
  // dispatches once per primitive, not per pixel).
  template <Kind K>
  bool depth(double a, const Row& r, double* t) const {
    const double dx = m0_.x() * a + r.x, dy = m0_.y() * a + r.y, dz = m0_.z() * a + r.z;
    if constexpr (K == Kind::kBox) {
      double entry = kInf, exit = 0.0;
      axis(0, dx, &entry, &exit);
      axis(1, dy, &entry, &exit);
      axis(2, dz, &entry, &exit);
      if (!(entry > 0.0) || entry < exit) return false;
      *t = 1.0 / entry;
      return true;
    } else if constexpr (K == Kind::kCylinder) {
      double entry = kInf, exit = 0.0;
      const double A = dx * dx + dy * dy, B = ol_.x() * dx + ol_.y() * dy;
      if (c_ > 0.0) {  // outside the infinite cylinder: must come toward it
        if (B >= 0.0) return false;
        const double disc = B * B - A * c_;
        if (disc < 0.0) return false;
        const double q = -B + std::sqrt(disc);
        entry = q * inv_c_;
        exit = A / q;
      } else {
        const double q = -B + std::sqrt(B * B - A * c_);
        if (q > 0.0) exit = A / q;
      }
      axis(2, dz, &entry, &exit);
      if (!(entry > 0.0) || entry < exit) return false;
      *t = 1.0 / entry;
      return true;
    } else if constexpr (K == Kind::kEllipsoid) {
      const double B = ol_.x() * dx + ol_.y() * dy + ol_.z() * dz;
      if (B >= 0.0) return false;
      const double disc = B * B - (dx * dx + dy * dy + dz * dz) * c_;
      if (disc < 0.0) return false;
      *t = c_ / (-B + std::sqrt(disc));
      return true;
    } else {
      *t = 0.0;
      return true;
    }
  }

 private:
  static constexpr double kInf = std::numeric_limits<double>::infinity();
  enum class Side { kAbove, kBelow, kInside };

  // Folds one slab into the entry (smallest near-plane w) and exit (largest far-plane w).
  void axis(int k, double d, double* entry, double* exit) const {
    const double wa = d * inv_hi_[k], wb = d * inv_lo_[k];  // planes hi and lo
    switch (side_[k]) {
      case Side::kAbove:
        *entry = std::min(*entry, wa);
        *exit = std::max(*exit, wb);
        break;
      case Side::kBelow:
        *entry = std::min(*entry, wb);
        *exit = std::max(*exit, wa);
        break;
      default:
        *exit = std::max(*exit, std::max(wa, wb));
    }
  }

  void set_slab(int k, double lo, double hi) {
    const double o = ol_[k];
    side_[k] = o > hi ? Side::kAbove : (o < lo ? Side::kBelow : Side::kInside);
    // A camera exactly on a face plane would divide by zero; a femtometre changes nothing.
    const double dh = (hi - o) != 0.0 ? hi - o : 1e-15, dl = (lo - o) != 0.0 ? lo - o : -1e-15;
    inv_hi_[k] = 1.0 / dh;
    inv_lo_[k] = 1.0 / dl;
  }

  // Local frame: rows of Q (world -> local, 3x3) and origin offset.
  void set_frame(const Eigen::Matrix3d& Q, const Eigen::Vector3d& origin_local, const Eigen::Matrix3d& R) {
    const Eigen::Matrix3d M = Q * R;
    m0_ = M.col(0);
    m1_ = M.col(1);
    m2_ = M.col(2);
    ol_ = origin_local;
  }

  static FrameKernel box(const Box& b, const Eigen::Matrix3d& R, const Eigen::Vector3d& cam) {
    FrameKernel k;
    k.kind_ = Kind::kBox;
    const double c = std::cos(b.yaw_rad), s = std::sin(b.yaw_rad);
    Eigen::Matrix3d Q;
    Q << c, s, 0, -s, c, 0, 0, 0, 1;
    k.set_frame(Q, Q * (cam - b.center), R);
    bool inside = true;
    for (int i = 0; i < 3; ++i) {
      k.set_slab(i, -b.half_extents[i], b.half_extents[i]);
      inside = inside && k.side_[i] == Side::kInside;
    }
    if (inside) k.kind_ = Kind::kContainsCamera;
    return k;
  }

  static FrameKernel cylinder(const Cylinder& cy, const Eigen::Matrix3d& R, const Eigen::Vector3d& cam) {
    FrameKernel k;
    k.kind_ = Kind::kCylinder;
    const double s = 1.0 / cy.radius;  // the side becomes the unit circle
    Eigen::Matrix3d Q = Eigen::Matrix3d::Identity();
    Q(0, 0) = Q(1, 1) = s;
    k.set_frame(Q, Eigen::Vector3d((cam.x() - cy.center_xy.x()) * s, (cam.y() - cy.center_xy.y()) * s, cam.z()), R);
    k.c_ = k.ol_.x() * k.ol_.x() + k.ol_.y() * k.ol_.y() - 1.0;
    k.inv_c_ = k.c_ > 0.0 ? 1.0 / k.c_ : 0.0;
    k.set_slab(2, cy.z_min, cy.z_max);
    if (k.c_ <= 0.0 && k.side_[2] == Side::kInside) k.kind_ = Kind::kContainsCamera;
    return k;
  }

  static FrameKernel ellipsoid(const Ellipsoid& e, const Eigen::Matrix3d& R, const Eigen::Vector3d& cam) {
    FrameKernel k;
    k.kind_ = Kind::kEllipsoid;
    const Eigen::Vector3d inv = e.semi_axes.cwiseInverse();  // the ellipsoid becomes the unit sphere
    const Eigen::Matrix3d Q = inv.asDiagonal();
    k.set_frame(Q, (cam - e.center).cwiseProduct(inv), R);
    k.c_ = k.ol_.squaredNorm() - 1.0;
    if (k.c_ <= 0.0) k.kind_ = Kind::kContainsCamera;
    return k;
  }

  Kind kind_ = Kind::kBox;
  Eigen::Vector3d m0_, m1_, m2_, ol_;
  double inv_hi_[3] = {0, 0, 0}, inv_lo_[3] = {0, 0, 0};
  Side side_[3] = {Side::kInside, Side::kInside, Side::kInside};
  double c_ = 0.0, inv_c_ = 0.0;  // quadrics: |ol|^2 - 1 (scaled), and its inverse
};

}  // namespace kestrel::sim
