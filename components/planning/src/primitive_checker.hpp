// The search's motion checker: a motion primitive's samples against the box, the local map's
// inflation (read in place, the search's hot loop) and the predicted moving obstacles, with the
// leaving rules for a start inside either (StaticStart, PredictedObstacles::StartInside).
// Private to the planning library: KinodynamicSearch uses it for its own motions and for
// primitive_free.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "kestrel/mapping/local_grid.hpp"
#include "kestrel/planning/kinodynamic_search.hpp"
#include "kestrel/planning/predicted_obstacles.hpp"
#include "kestrel/planning/static_start.hpp"

namespace kestrel::planning::detail {

// The grid's bitsets read in place (the search's hot loop; LocalGrid's own queries are out of
// line). Same voxel convention as LocalGrid.
struct GridView {
  const mapping::LocalGrid* grid = nullptr;
  Eigen::Vector3d origin;
  double inv_res = 1.0;
  int nx = 0, ny = 0, nz = 0;
  const uint8_t* inflated = nullptr;
  const uint8_t* unknown = nullptr;
  bool unknown_is_occupied = false;

  GridView(const mapping::LocalGrid* g, bool unknown_occ) : grid(g), unknown_is_occupied(unknown_occ) {
    if (!g) return;
    origin = g->origin();
    inv_res = 1.0 / g->resolution();
    nx = g->size().x();
    ny = g->size().y();
    nz = g->size().z();
    inflated = g->inflated_bits().data();
    unknown = g->unknown_bits().data();
  }
  // False outside the grid (or for NaN).
  bool index(const Eigen::Vector3d& p, Eigen::Vector3i* i) const {
    const Eigen::Vector3d r = (p - origin) * inv_res;
    if (!(r.x() >= 0.0 && r.y() >= 0.0 && r.z() >= 0.0 && r.x() < nx && r.y() < ny && r.z() < nz)) return false;
    *i = Eigen::Vector3i(static_cast<int>(r.x()), static_cast<int>(r.y()), static_cast<int>(r.z()));
    return true;
  }
  bool inside(const Eigen::Vector3i& i) const {
    return i.x() >= 0 && i.y() >= 0 && i.z() >= 0 && i.x() < nx && i.y() < ny && i.z() < nz;
  }
  std::size_t bit(const Eigen::Vector3i& i) const {
    return static_cast<std::size_t>(i.x()) +
           static_cast<std::size_t>(nx) * (static_cast<std::size_t>(i.y()) +
                                           static_cast<std::size_t>(ny) * static_cast<std::size_t>(i.z()));
  }
  bool unknown_bit(const Eigen::Vector3i& i) const {
    const std::size_t b = bit(i);
    return (unknown[b >> 3] >> (b & 7)) & 1;
  }
  bool blocked(const Eigen::Vector3i& i) const {
    const std::size_t b = bit(i);
    if ((inflated[b >> 3] >> (b & 7)) & 1) return true;
    return unknown_is_occupied && ((unknown[b >> 3] >> (b & 7)) & 1);
  }
};

struct Checker {
  const KinodynamicSearchConfig& cfg;
  const SearchRequest& req;
  GridView view;

  PredictedObstacles::StartInside started_inside;  // moving obstacles the start is in: it may leave them
  StaticStart static_start;                        // the map's inflation the start is in: likewise

  Checker(const KinodynamicSearchConfig& c, const SearchRequest& r)
      : cfg(c), req(r), view(r.grid, c.unknown_is_occupied), static_start(r.grid, r.start_position, r.start_time_s) {
    if (cfg.check_dynamic && req.obstacles)
      started_inside = req.obstacles->start_inside(req.start_position, req.start_time_s);
  }
  // The leaving rule for a motion from this node: the start's own (the root's motions only; a
  // child node is where a motion from the root arrived, outside the inflation or not at all).
  StaticStart leaving_from(double t_rel) const { return t_rel <= 0.0 ? static_start : StaticStart{}; }

  // The sample's voxel (*idx receives it).
  bool static_free(const Eigen::Vector3d& p, Eigen::Vector3i* idx) const {
    if (!in_box(p)) return false;
    if (!req.grid) return true;
    if (!view.index(p, idx)) return false;  // the local map cannot vouch for it
    return !view.blocked(*idx);
  }
  // static_free and chord_free for the next sample of a motion that may be leaving the inflation
  // it started in (*leaving; its state advances): a blocked sample is allowed while leaving, and
  // the chord is not checked from a sample that was allowed so (samples are at most a voxel apart).
  bool static_step(StaticStart* leaving, const Eigen::Vector3d& prev, const Eigen::Vector3i& prev_idx,
                   const Eigen::Vector3d& p, double t_abs, Eigen::Vector3i* idx) const {
    const bool was_leaving = leaving->leaving();
    if (static_free(p, idx)) {
      leaving->left();
      return was_leaving || chord_free(prev, prev_idx, p, *idx);
    }
    return was_leaving && in_box(p) && view.index(p, idx) &&
           !(cfg.unknown_is_occupied && view.unknown_bit(*idx)) && leaving->allows(p, t_abs);
  }
  bool in_box(const Eigen::Vector3d& p) const {
    return p.z() >= cfg.min_altitude_m && p.z() <= cfg.max_altitude_m && p.x() >= cfg.box_min_xy.x() &&
           p.x() <= cfg.box_max_xy.x() && p.y() >= cfg.box_min_xy.y() && p.y() <= cfg.box_max_xy.y();
  }
  // The chord between two consecutive free samples, so that no inflated voxel corner slips
  // between them. Samples are at most a voxel apart per axis; when their voxels differ in more
  // than one axis, every voxel of the box they span is required free (a superset of those the
  // chord crosses); farther apart, the exact traversal decides.
  bool chord_free(const Eigen::Vector3d& a, const Eigen::Vector3i& ia, const Eigen::Vector3d& b,
                  const Eigen::Vector3i& ib) const {
    if (!req.grid) return true;
    const Eigen::Vector3i d = ib - ia;
    const Eigen::Vector3i ad = d.cwiseAbs();
    if (ad.sum() <= 1) return true;
    if (ad.maxCoeff() > 1) return req.grid->segment_free(a, b, cfg.unknown_is_occupied);
    for (int x = 0; x <= ad.x(); ++x)
      for (int y = 0; y <= ad.y(); ++y)
        for (int z = 0; z <= ad.z(); ++z) {
          const Eigen::Vector3i v(ia.x() + x * d.x(), ia.y() + y * d.y(), ia.z() + z * d.z());
          if (v != ia && v != ib && view.inside(v) && view.blocked(v)) return false;
        }
    return true;
  }
  bool dynamic_free(const Eigen::Vector3d& p, double t_abs, const std::vector<int>* subset) const {
    if (!cfg.check_dynamic || !req.obstacles) return true;
    return !req.obstacles->blocks(p, t_abs, started_inside, subset);
  }
  // 0 free, 1 static, 2 dynamic.
  int primitive(double t_rel, const Eigen::Vector3d& p0, const Eigen::Vector3d& v0, const Eigen::Vector3d& a,
                double tau, const std::vector<int>* subset) const {
    const double length = v0.norm() * tau + 0.5 * a.norm() * tau * tau;
    const int k_max = std::max(1, static_cast<int>(std::ceil(length / cfg.check_step_m)));
    Eigen::Vector3d prev = p0;
    Eigen::Vector3i prev_idx(0, 0, 0), idx(0, 0, 0);
    if (req.grid) view.index(p0, &prev_idx);
    StaticStart leaving = leaving_from(t_rel);
    for (int k = 1; k <= k_max; ++k) {
      const double s = tau * k / k_max;
      const Eigen::Vector3d p = p0 + v0 * s + 0.5 * a * s * s;
      if (!static_step(&leaving, prev, prev_idx, p, req.start_time_s + t_rel + s, &idx)) return 1;
      prev = p;
      prev_idx = idx;
      if (!dynamic_free(p, req.start_time_s + t_rel + s, subset)) return 2;
    }
    return 0;
  }
};

}  // namespace kestrel::planning::detail
