// A bounding volume hierarchy over axis-aligned boxes: the spatial index of the static world.
// The depth renderer culls the view frustum through it, ray casts and distance queries prune
// with it, so no query loops over all primitives.
//
// Built once (binned surface-area heuristic, leaves of up to 4 items); immutable and thread
// safe afterwards. Items are referred to by their index in the vector given to the constructor.
#pragma once

#include <cstdint>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "kestrel/sim/primitives.hpp"

namespace kestrel::sim {

class Bvh {
 public:
  Bvh() = default;
  explicit Bvh(const std::vector<Aabb>& item_boxes);

  std::size_t size() const { return items_.size(); }
  std::size_t node_count() const { return nodes_.size(); }

  // Calls hit(item, &t_max) for every item whose box the ray enters within [0, t_max], nearer
  // subtrees first; hit() tests the item itself and lowers t_max when it finds a closer hit.
  template <class HitFn>
  void raycast(const Ray& ray, double t_max, HitFn&& hit) const;

  // Calls visit(item) for every item whose box overlaps `box`.
  template <class VisitFn>
  void overlapping(const Aabb& box, VisitFn&& visit) const;

  // Calls visit(item) for every item whose box is not entirely outside one of the planes
  // (n, d): the inside of a plane is n.dot(x) + d >= 0. Conservative, as culling needs.
  template <class VisitFn>
  void inside_planes(const std::vector<Eigen::Vector4d>& planes, VisitFn&& visit) const;

  // Branch and bound for the item nearest to p: distance(item) is the item's (signed)
  // distance, which must be >= its box's distance outside the box. Returns the smallest value
  // (+inf when empty) and its item in *item (-1 when empty).
  template <class DistanceFn>
  double nearest(const Eigen::Vector3d& p, DistanceFn&& distance, int* item) const;

 private:
  // Traversal stacks hold at most depth + 1 entries; build() keeps the depth below 96.
  static constexpr int kStackSize = 128;
  struct Node {
    Aabb box;
    uint32_t first = 0;  // leaf: first index into items_; inner: index of the right child
    uint32_t count = 0;  // leaf: number of items; inner: 0 (left child is this + 1)
  };
  uint32_t build(std::vector<uint32_t>& items, const std::vector<Aabb>& boxes,
                 const std::vector<Eigen::Vector3d>& centroids, uint32_t begin, uint32_t end, int depth);
  static bool ray_box(const Aabb& b, const Eigen::Vector3d& o, const Eigen::Vector3d& inv_d, double t_max,
                      double* t_enter);

  std::vector<Node> nodes_;
  std::vector<uint32_t> items_;  // item indices in leaf order
  std::vector<Aabb> boxes_;      // their (padded) boxes, in the same order
};

// ---- implementation of the templates ----

template <class HitFn>
void Bvh::raycast(const Ray& ray, double t_max, HitFn&& hit) const {
  if (nodes_.empty()) return;
  const Eigen::Vector3d inv_d = ray.direction.cwiseInverse();
  uint32_t stack[kStackSize];
  int top = 0;
  double t_enter;
  if (!ray_box(nodes_[0].box, ray.origin, inv_d, t_max, &t_enter)) return;
  stack[top++] = 0;
  while (top > 0) {
    const Node& n = nodes_[stack[--top]];
    if (!ray_box(n.box, ray.origin, inv_d, t_max, &t_enter)) continue;
    if (n.count > 0) {
      for (uint32_t i = n.first; i < n.first + n.count; ++i)
        if (ray_box(boxes_[i], ray.origin, inv_d, t_max, &t_enter)) hit(static_cast<int>(items_[i]), &t_max);
      continue;
    }
    const uint32_t left = static_cast<uint32_t>(&n - nodes_.data()) + 1, right = n.first;
    double tl, tr;
    const bool hl = ray_box(nodes_[left].box, ray.origin, inv_d, t_max, &tl);
    const bool hr = ray_box(nodes_[right].box, ray.origin, inv_d, t_max, &tr);
    if (hl && hr) {  // push the farther first so the nearer is visited first
      stack[top++] = tl <= tr ? right : left;
      stack[top++] = tl <= tr ? left : right;
    } else if (hl) {
      stack[top++] = left;
    } else if (hr) {
      stack[top++] = right;
    }
  }
}

template <class VisitFn>
void Bvh::overlapping(const Aabb& box, VisitFn&& visit) const {
  if (nodes_.empty()) return;
  uint32_t stack[kStackSize];
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const uint32_t id = stack[--top];
    const Node& n = nodes_[id];
    if (!n.box.overlaps(box)) continue;
    if (n.count > 0) {
      for (uint32_t i = n.first; i < n.first + n.count; ++i)
        if (boxes_[i].overlaps(box)) visit(static_cast<int>(items_[i]));
    } else {
      stack[top++] = n.first;
      stack[top++] = id + 1;
    }
  }
}

template <class VisitFn>
void Bvh::inside_planes(const std::vector<Eigen::Vector4d>& planes, VisitFn&& visit) const {
  if (nodes_.empty()) return;
  auto outside = [&](const Aabb& b) {
    for (const auto& pl : planes) {
      // The box corner farthest along the plane normal.
      const Eigen::Vector3d c((pl.x() >= 0 ? b.max.x() : b.min.x()), (pl.y() >= 0 ? b.max.y() : b.min.y()),
                              (pl.z() >= 0 ? b.max.z() : b.min.z()));
      if (pl.head<3>().dot(c) + pl.w() < 0.0) return true;
    }
    return false;
  };
  uint32_t stack[kStackSize];
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const uint32_t id = stack[--top];
    const Node& n = nodes_[id];
    if (outside(n.box)) continue;
    if (n.count > 0) {
      for (uint32_t i = n.first; i < n.first + n.count; ++i)
        if (!outside(boxes_[i])) visit(static_cast<int>(items_[i]));
    } else {
      stack[top++] = n.first;
      stack[top++] = id + 1;
    }
  }
}

template <class DistanceFn>
double Bvh::nearest(const Eigen::Vector3d& p, DistanceFn&& distance, int* item) const {
  double best = 1e300;
  *item = -1;
  if (nodes_.empty()) return best;
  std::pair<double, uint32_t> stack[kStackSize];
  int top = 0;
  stack[top++] = {nodes_[0].box.distance(p), 0};
  while (top > 0) {
    const auto [bound, id] = stack[--top];
    if (bound >= best) continue;
    const Node& n = nodes_[id];
    if (n.count > 0) {
      for (uint32_t i = n.first; i < n.first + n.count; ++i) {
        const double d = distance(static_cast<int>(items_[i]));
        if (d < best) {
          best = d;
          *item = static_cast<int>(items_[i]);
        }
      }
      continue;
    }
    const double dl = nodes_[id + 1].box.distance(p), dr = nodes_[n.first].box.distance(p);
    if (dl <= dr) {  // nearer child on top
      stack[top++] = {dr, n.first};
      stack[top++] = {dl, id + 1};
    } else {
      stack[top++] = {dl, id + 1};
      stack[top++] = {dr, n.first};
    }
  }
  return best;
}

}  // namespace kestrel::sim
