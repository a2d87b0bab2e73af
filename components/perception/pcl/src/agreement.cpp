#include "kestrel/perception_pcl/agreement.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <tuple>
#include <unordered_map>

namespace kestrel::perception::pcl_bridge {
namespace {

double pairs(double n) { return n * (n - 1.0) / 2.0; }

// Noise points become clusters of their own, numbered after every real cluster.
std::vector<int> with_noise_as_singletons(const std::vector<int>& labels) {
  int next = 0;
  for (int l : labels) next = std::max(next, l + 1);
  std::vector<int> out(labels);
  for (int& l : out) {
    if (l < 0) l = next++;
  }
  return out;
}

using VoxelKey = std::tuple<int, int, int>;

VoxelKey voxel_of(const Eigen::Vector3f& c, float inverse) {
  return {static_cast<int>(std::floor(c.x() * inverse)), static_cast<int>(std::floor(c.y() * inverse)),
          static_cast<int>(std::floor(c.z() * inverse))};
}

}  // namespace

std::vector<int> canonical_labels(const std::vector<int>& labels) {
  std::unordered_map<int, int> renumbered;
  std::vector<int> out(labels.size(), -1);
  for (std::size_t i = 0; i < labels.size(); ++i) {
    if (labels[i] < 0) continue;
    auto [it, added] = renumbered.emplace(labels[i], static_cast<int>(renumbered.size()));
    out[i] = it->second;
  }
  return out;
}

std::vector<bool> core_points(const std::vector<Eigen::Vector3f>& points, double eps_m, int min_points) {
  const auto eps_sq = static_cast<float>(eps_m * eps_m);
  std::vector<bool> core(points.size(), false);
  for (std::size_t i = 0; i < points.size(); ++i) {
    int n = 0;
    for (const Eigen::Vector3f& q : points) {
      const float dx = points[i].x() - q.x(), dy = points[i].y() - q.y(), dz = points[i].z() - q.z();
      if (dx * dx + dy * dy + dz * dz <= eps_sq && ++n >= min_points) break;
    }
    core[i] = n >= min_points;
  }
  return core;
}

double adjusted_rand_index(const std::vector<int>& a_in, const std::vector<int>& b_in) {
  const std::vector<int> a = with_noise_as_singletons(a_in), b = with_noise_as_singletons(b_in);
  std::map<std::pair<int, int>, double> joint;
  std::map<int, double> rows, cols;
  for (std::size_t i = 0; i < a.size(); ++i) {
    ++joint[{a[i], b[i]}];
    ++rows[a[i]];
    ++cols[b[i]];
  }
  double index = 0.0, sum_rows = 0.0, sum_cols = 0.0;
  for (const auto& [key, n] : joint) index += pairs(n);
  for (const auto& [key, n] : rows) sum_rows += pairs(n);
  for (const auto& [key, n] : cols) sum_cols += pairs(n);
  const double expected = sum_rows * sum_cols / std::max(1.0, pairs(static_cast<double>(a.size())));
  const double maximum = 0.5 * (sum_rows + sum_cols);
  if (maximum == expected) return 1.0;  // both all singletons or both one cluster: identical
  return (index - expected) / (maximum - expected);
}

int identical_clusters(const std::vector<int>& a, const std::vector<int>& b) {
  // A cluster of a is identical to one of b when all its points carry one b label and that b
  // cluster has no other points.
  std::map<int, int> a_size, b_size, a_to_b;
  std::map<int, bool> a_single;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (b[i] >= 0) ++b_size[b[i]];
    if (a[i] < 0) continue;
    ++a_size[a[i]];
    auto [it, added] = a_to_b.emplace(a[i], b[i]);
    if (added)
      a_single[a[i]] = b[i] >= 0;
    else if (it->second != b[i])
      a_single[a[i]] = false;
  }
  int same = 0;
  for (const auto& [c, size] : a_size) {
    if (a_single[c] && b_size[a_to_b[c]] == size) ++same;
  }
  return same;
}

VoxelAgreement compare_voxels(const std::vector<Eigen::Vector3f>& kestrel, const std::vector<Eigen::Vector3f>& pcl,
                              double voxel_size_m) {
  const auto inverse = static_cast<float>(1.0 / voxel_size_m);
  VoxelAgreement r;
  r.kestrel_voxels = kestrel.size();
  r.pcl_voxels = pcl.size();
  std::map<VoxelKey, Eigen::Vector3f> ours;
  for (const Eigen::Vector3f& c : kestrel) ours.emplace(voxel_of(c, inverse), c);
  // A PCL centroid may lie one ulp outside its voxel (float sums): its match is the nearest
  // Kestrel centroid in its voxel or a neighbour, each taken once.
  std::size_t matched = 0;
  for (const Eigen::Vector3f& c : pcl) {
    const auto [kx, ky, kz] = voxel_of(c, inverse);
    auto best = ours.end();
    float best_d = std::numeric_limits<float>::infinity();
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz) {
          const auto it = ours.find({kx + dx, ky + dy, kz + dz});
          if (it == ours.end() || (it->second - c).norm() >= best_d) continue;
          best = it;
          best_d = (it->second - c).norm();
        }
    if (best == ours.end()) continue;
    ++matched;
    r.max_centroid_diff_m =
        std::max(r.max_centroid_diff_m, static_cast<double>((best->second - c).cwiseAbs().maxCoeff()));
    ours.erase(best);
  }
  r.unmatched = (kestrel.size() - matched) + (pcl.size() - matched);
  return r;
}

}  // namespace kestrel::perception::pcl_bridge
