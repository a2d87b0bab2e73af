// The voxel truth a map built in simulation is judged by (map server issue, item 1: "against
// the simulator's true world ... over the space the camera observed"). Voxel (ix, iy, iz) is
// the cube resolution * [ix, ix+1) x [iy, iy+1) x [iz, iz+1), the maps' own lattice. Over a
// box of keys it keeps four flags per voxel, each defined exactly:
//   kStatic       the closed cube shares a point with a static obstacle (World::static_occupied_box
//                 via rasterize_static_overlap, exact);
//   kSwept        at some frame time an agent's true shape, dilated by sweep_margin_m, shared a
//                 point with the cube (exact: ellipsoids by scaling to a sphere, cylinders by
//                 sim::overlaps) — "where an agent walked";
//   kSeenSurface  a true (noise-free) surface point of some frame lay in the cube: the pixel's
//                 true depth in [min_depth_m, max_depth_m] and the point at or above the ground
//                 cut, i.e. a return perception keeps;
//   kSeenFree     at some frame the cube's centre, at optical depth z in (min_depth_m,
//                 max_depth_m], projected into a pixel (rounded) whose true surface is a kept
//                 return (as above) deeper than z + half the cube's diagonal: the pixel's ray
//                 crosses the cube wholly in front of the surface.
// "Observed" = kSeenSurface or kSeenFree. kSeenSurfaceInGrid / kSeenFreeInGrid are the same
// restricted to observations made while the voxel was inside a given key box (a moving local
// grid: a map cannot know what it saw while it was outside it). Not thread safe.
#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Geometry>

#include "kestrel/common/camera.hpp"
#include "kestrel/evaluation/depth_scan.hpp"
#include "kestrel/sim/depth_camera.hpp"
#include "kestrel/sim/world.hpp"

namespace kestrel::evaluation {

// Whether the agent's true shape, grown by dilate_m (ellipsoid semi-axes + d; cylinder radius
// + d and height + d at both ends), shares a point with the closed box. Exact.
bool agent_overlaps_box(const sim::AgentState& agent, const sim::Aabb& box, double dilate_m = 0.0);

class VoxelTruth {
 public:
  enum Flag : std::uint8_t {
    kStatic = 1,
    kSwept = 2,
    kSeenSurface = 4,
    kSeenFree = 8,
    kSeenSurfaceInGrid = 16,
    kSeenFreeInGrid = 32
  };
  struct KeyRange {
    Eigen::Vector3i lo, hi;  // inclusive
    bool contains(const Eigen::Vector3i& k) const { return (k.array() >= lo.array()).all() && (k.array() <= hi.array()).all(); }
  };

  // Keys key_lo .. key_hi inclusive. Marks kStatic at once.
  VoxelTruth(const sim::World& world, double resolution_m, const Eigen::Vector3i& key_lo, const Eigen::Vector3i& key_hi,
             double sweep_margin_m);

  void add_agents(const std::vector<sim::AgentState>& agents);
  // true_depth_m: the frame's noise-free depth (DepthFrame::true_depth_m, +inf = none).
  // grid: where the map's local grid is at this frame (sets the *InGrid flags), or nullptr.
  void add_view(const std::vector<float>& true_depth_m, const PinholeCamera& camera,
                const Eigen::Isometry3d& T_world_camera, const DepthScanConfig& limits, const KeyRange* grid = nullptr);

  bool contains(const Eigen::Vector3i& key) const {
    return (key.array() >= key_lo_.array()).all() && (key.array() <= key_hi_.array()).all();
  }
  std::uint8_t flags(const Eigen::Vector3i& key) const { return flags_[index(key)]; }
  const Eigen::Vector3i& key_lo() const { return key_lo_; }
  const Eigen::Vector3i& key_hi() const { return key_hi_; }
  double resolution() const { return resolution_; }
  // The 26 neighbours or the voxel itself are kStatic (for a one-voxel tolerance).
  bool near_static(const Eigen::Vector3i& key) const;
  std::size_t voxel_count() const { return flags_.size(); }
  // Whether any of the agents (dilated by sweep_margin_m) overlaps the voxel now.
  bool agent_here(const std::vector<sim::AgentState>& agents, const Eigen::Vector3i& key) const;

 private:
  std::size_t index(const Eigen::Vector3i& key) const {
    const Eigen::Vector3i l = key - key_lo_;
    return static_cast<std::size_t>(l.x()) + static_cast<std::size_t>(size_.x()) *
                                                 (static_cast<std::size_t>(l.y()) + static_cast<std::size_t>(size_.y()) * l.z());
  }
  sim::Aabb box_of(const Eigen::Vector3i& key) const;

  double resolution_;
  Eigen::Vector3i key_lo_, key_hi_, size_;
  double sweep_margin_m_;
  std::vector<std::uint8_t> flags_;
};

}  // namespace kestrel::evaluation
