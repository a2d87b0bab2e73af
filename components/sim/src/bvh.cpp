#include "kestrel/sim/bvh.hpp"

#include <algorithm>
#include <array>
#include <limits>

namespace kestrel::sim {

namespace {

constexpr uint32_t kMaxLeafSize = 4;
constexpr int kBins = 12;
constexpr int kMedianSplitDepth = 64;  // below this depth splits are balanced (depth <= 64 + 32)

double half_area(const Aabb& b) {
  if (b.empty()) return 0.0;
  const Eigen::Vector3d e = b.max - b.min;
  return e.x() * e.y() + e.y() * e.z() + e.z() * e.x();
}

}  // namespace

Bvh::Bvh(const std::vector<Aabb>& item_boxes) {
  if (item_boxes.empty()) return;
  items_.resize(item_boxes.size());
  // Boxes grow by a few ulps so that rounding in the slab test can never cull a ray that only
  // grazes an item (the item's own test decides; the tree must stay conservative).
  std::vector<Aabb> padded(item_boxes);
  std::vector<Eigen::Vector3d> centroids(item_boxes.size());
  for (std::size_t i = 0; i < item_boxes.size(); ++i) {
    items_[i] = static_cast<uint32_t>(i);
    const Eigen::Vector3d pad =
        (padded[i].min.cwiseAbs().cwiseMax(padded[i].max.cwiseAbs()).array() * 1e-12 + 1e-12).matrix();
    padded[i].min -= pad;
    padded[i].max += pad;
    centroids[i] = 0.5 * (item_boxes[i].min + item_boxes[i].max);
  }
  nodes_.reserve(2 * item_boxes.size());
  build(items_, padded, centroids, 0, static_cast<uint32_t>(items_.size()), 0);
  boxes_.reserve(items_.size());
  for (uint32_t item : items_) boxes_.push_back(padded[item]);
}

uint32_t Bvh::build(std::vector<uint32_t>& items, const std::vector<Aabb>& boxes,
                    const std::vector<Eigen::Vector3d>& centroids, uint32_t begin, uint32_t end, int depth) {
  const uint32_t id = static_cast<uint32_t>(nodes_.size());
  nodes_.push_back(Node{});
  Aabb box, cbox;
  for (uint32_t i = begin; i < end; ++i) {
    box.extend(boxes[items[i]]);
    cbox.extend(centroids[items[i]]);
  }
  nodes_[id].box = box;
  const uint32_t n = end - begin;
  if (n <= kMaxLeafSize) {
    nodes_[id].first = begin;
    nodes_[id].count = n;
    return id;
  }
  int axis;
  (cbox.max - cbox.min).maxCoeff(&axis);
  const double lo = cbox.min[axis], extent = cbox.max[axis] - cbox.min[axis];
  uint32_t mid = begin + n / 2;
  bool use_median = extent <= 0.0 || depth >= kMedianSplitDepth;
  if (!use_median) {
    // Binned surface-area heuristic along the widest centroid axis.
    std::array<Aabb, kBins> bin_box;
    std::array<uint32_t, kBins> bin_count{};
    auto bin_of = [&](uint32_t item) {
      int b = static_cast<int>(kBins * (centroids[item][axis] - lo) / extent);
      return std::min(std::max(b, 0), kBins - 1);
    };
    for (uint32_t i = begin; i < end; ++i) {
      const int b = bin_of(items[i]);
      bin_box[b].extend(boxes[items[i]]);
      ++bin_count[b];
    }
    std::array<double, kBins - 1> left_cost{};
    Aabb acc;
    uint32_t count = 0;
    for (int b = 0; b < kBins - 1; ++b) {
      acc.extend(bin_box[b]);
      count += bin_count[b];
      left_cost[b] = half_area(acc) * count;
    }
    acc = Aabb{};
    count = 0;
    double best = std::numeric_limits<double>::infinity();
    int best_split = -1;
    for (int b = kBins - 1; b > 0; --b) {
      acc.extend(bin_box[b]);
      count += bin_count[b];
      const double cost = left_cost[b - 1] + half_area(acc) * count;
      if (cost < best && count > 0 && count < n) {
        best = cost;
        best_split = b;
      }
    }
    if (best_split < 0) {
      use_median = true;
    } else {
      mid = static_cast<uint32_t>(
          std::partition(items.begin() + begin, items.begin() + end,
                         [&](uint32_t item) { return bin_of(item) < best_split; }) -
          items.begin());
      if (mid == begin || mid == end) use_median = true;
    }
  }
  if (use_median) {
    mid = begin + n / 2;
    std::nth_element(items.begin() + begin, items.begin() + mid, items.begin() + end,
                     [&](uint32_t a, uint32_t b) { return centroids[a][axis] < centroids[b][axis]; });
  }
  build(items, boxes, centroids, begin, mid, depth + 1);  // left child is id + 1
  const uint32_t right = build(items, boxes, centroids, mid, end, depth + 1);
  nodes_[id].first = right;
  nodes_[id].count = 0;
  return id;
}

bool Bvh::ray_box(const Aabb& b, const Eigen::Vector3d& o, const Eigen::Vector3d& inv_d, double t_max,
                  double* t_enter) {
  double t0 = 0.0, t1 = t_max;
  for (int k = 0; k < 3; ++k) {
    double ta = (b.min[k] - o[k]) * inv_d[k], tb = (b.max[k] - o[k]) * inv_d[k];
    // A zero direction component gives +-inf, or NaN when the origin lies on the slab's face:
    // then the ray runs inside the face plane and the slab does not constrain it.
    if (ta != ta || tb != tb) continue;
    if (ta > tb) std::swap(ta, tb);
    if (ta > t0) t0 = ta;
    if (tb < t1) t1 = tb;
    if (t0 > t1) return false;
  }
  *t_enter = t0;
  return true;
}

}  // namespace kestrel::sim
