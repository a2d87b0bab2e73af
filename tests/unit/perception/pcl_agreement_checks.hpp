// The agreement between Kestrel's voxel filter / DBSCAN and PCL's VoxelGrid / Euclidean
// clustering that must hold on any frame (kestrel/perception_pcl/reference.hpp), as gtest
// checks shared by the synthetic and the simulated-frame tests.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <map>
#include <tuple>
#include <vector>

#include "kestrel/perception/dbscan.hpp"
#include "kestrel/perception/voxel_filter.hpp"
#include "kestrel/perception_pcl/agreement.hpp"
#include "kestrel/perception_pcl/reference.hpp"

namespace kestrel::perception::test {

// Both voxel grids against the exact answer computed here in double: the same voxels (index
// floor(x * (1/size)) in float, as both compute it, with >= min points), each centroid within
// the float summation bound of the exact mean: Kestrel (double sums) within one float ulp of
// the coordinate, PCL (float sums) within n * 2^-24 * max|x| + one ulp. Returns the largest
// |Kestrel - PCL| centroid coordinate difference.
inline double expect_voxels_agree(const std::vector<Eigen::Vector3f>& points, const VoxelFilterConfig& config) {
  const auto inverse = static_cast<float>(1.0 / config.voxel_size_m);
  EXPECT_EQ(inverse, 1.0f / static_cast<float>(config.voxel_size_m)) << "PCL's 1/size differs from Kestrel's";
  struct Exact {
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    double max_abs = 0.0;
    int n = 0;
  };
  std::map<std::tuple<int, int, int>, Exact> exact;
  auto key = [&](const Eigen::Vector3f& p) {
    return std::make_tuple(static_cast<int>(std::floor(p.x() * inverse)), static_cast<int>(std::floor(p.y() * inverse)),
                           static_cast<int>(std::floor(p.z() * inverse)));
  };
  for (const Eigen::Vector3f& p : points) {
    Exact& e = exact[key(p)];
    e.sum += p.cast<double>();
    e.max_abs = std::max(e.max_abs, static_cast<double>(p.cwiseAbs().maxCoeff()));
    ++e.n;
  }
  for (auto it = exact.begin(); it != exact.end();) {
    it = it->second.n < config.min_points_per_voxel ? exact.erase(it) : std::next(it);
  }

  VoxelFilter ours(config);
  pcl_bridge::PclVoxelGrid reference(config);
  std::vector<Eigen::Vector3f> ours_out, pcl_out;
  std::vector<std::uint32_t> counts;
  ours.filter(points, &ours_out, &counts);
  reference.filter(points, &pcl_out);
  EXPECT_EQ(ours_out.size(), exact.size());
  EXPECT_EQ(pcl_out.size(), exact.size());
  const double ulp = std::ldexp(1.0, -23);
  // Each output centroid belongs to the voxel whose exact mean is nearest, looked for in the
  // voxel the centroid lies in and its neighbours: PCL's float sums can put a mean one ulp
  // outside its voxel (a box face at y = -0.8: six points at -0.8f average to -0.80000007).
  auto check = [&](const std::vector<Eigen::Vector3f>& out, bool float_sums, const char* who) {
    std::map<std::tuple<int, int, int>, int> used;
    for (const Eigen::Vector3f& c : out) {
      const auto [kx, ky, kz] = key(c);
      const Exact* best = nullptr;
      std::tuple<int, int, int> best_key;
      double best_d = 1e30;
      for (int dx = -1; dx <= 1; ++dx)
        for (int dy = -1; dy <= 1; ++dy)
          for (int dz = -1; dz <= 1; ++dz) {
            const auto it = exact.find({kx + dx, ky + dy, kz + dz});
            if (it == exact.end()) continue;
            const double d = (c.cast<double>() - it->second.sum / it->second.n).norm();
            if (d < best_d) best = &it->second, best_key = it->first, best_d = d;
          }
      ASSERT_NE(best, nullptr) << who << " centroid (" << c.transpose() << ") near no voxel of the input";
      EXPECT_EQ(++used[best_key], 1) << who << " gives voxel " << std::get<0>(best_key) << " " << std::get<1>(best_key)
                                     << " " << std::get<2>(best_key) << " twice";
      const Exact& e = *best;
      const double bound = (float_sums ? e.n * ulp / 2 : 0.0) * e.max_abs + ulp * e.max_abs;
      EXPECT_LE((c.cast<double>() - e.sum / e.n).cwiseAbs().maxCoeff(), bound)
          << who << " voxel of " << e.n << " points: centroid " << c.transpose() << ", exact mean "
          << (e.sum / e.n).transpose();
    }
  };
  check(ours_out, false, "Kestrel");
  check(pcl_out, true, "PCL");
  const pcl_bridge::VoxelAgreement a = pcl_bridge::compare_voxels(ours_out, pcl_out, config.voxel_size_m);
  EXPECT_EQ(a.unmatched, 0u);
  return a.max_centroid_diff_m;
}

struct ClusterComparison {
  int dbscan_clusters = 0, euclidean_clusters = 0;  // Euclidean with min_size = min_points
  int identical = 0;                                // Euclidean clusters that are a DBSCAN cluster
  double ari = 0.0;                                 // the two, noise as singletons
};

// What must hold between Dbscan(eps, min_points) and PCL's Euclidean clustering (tolerance eps):
// 1. Euclidean clustering of DBSCAN's core points alone is DBSCAN's partition of its core
//    points, exactly (both are the components of the eps graph over the core points).
// 2. Every DBSCAN cluster lies inside one Euclidean component of all points (min_size 1).
// 3. DBSCAN's border points lie within eps of a core point of their own cluster; its noise
//    points within eps of no core point.
// No pair of points may lie exactly eps apart (FLANN counts < eps, Dbscan <= eps): checked.
inline ClusterComparison expect_clusters_agree(const std::vector<Eigen::Vector3f>& points, double eps, int min_points) {
  const auto eps_sq = static_cast<float>(eps * eps);
  auto dist_sq = [](const Eigen::Vector3f& a, const Eigen::Vector3f& b) {
    const float dx = a.x() - b.x(), dy = a.y() - b.y(), dz = a.z() - b.z();
    return dx * dx + dy * dy + dz * dz;
  };
  Dbscan dbscan({eps, min_points});
  std::vector<int> labels;
  ClusterComparison r;
  r.dbscan_clusters = dbscan.cluster(points, &labels);
  const std::vector<bool> core = pcl_bridge::core_points(points, eps, min_points);

  std::vector<Eigen::Vector3f> core_pts;
  std::vector<int> core_labels;
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (!core[i]) continue;
    core_pts.push_back(points[i]);
    core_labels.push_back(labels[i]);
    EXPECT_GE(labels[i], 0) << "core point " << i << " is noise";
  }
  pcl_bridge::PclEuclideanClusters euclid_all(eps, 1);
  std::vector<int> core_euclid;
  euclid_all.cluster(core_pts, &core_euclid);
  EXPECT_EQ(pcl_bridge::canonical_labels(core_euclid), pcl_bridge::canonical_labels(core_labels))
      << "the core points' partitions differ";

  std::vector<int> components;
  euclid_all.cluster(points, &components);
  std::map<int, int> component_of_cluster;
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (labels[i] < 0) continue;
    const auto [it, added] = component_of_cluster.emplace(labels[i], components[i]);
    EXPECT_EQ(it->second, components[i]) << "DBSCAN cluster " << labels[i] << " spans two Euclidean components";
  }

  std::size_t ties = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    bool near_core_same = false, near_core = false;
    for (std::size_t j = 0; j < points.size(); ++j) {
      const float d = dist_sq(points[i], points[j]);
      ties += (j > i && d == eps_sq);
      if (!core[j] || d > eps_sq) continue;
      near_core = true;
      near_core_same = near_core_same || labels[j] == labels[i];
    }
    if (core[i]) continue;
    if (labels[i] >= 0)
      EXPECT_TRUE(near_core_same) << "border point " << i << " is near no core point of its cluster";
    else
      EXPECT_FALSE(near_core) << "noise point " << i << " is within eps of a core point";
  }
  EXPECT_EQ(ties, 0u) << "pairs exactly eps apart: PCL and Dbscan may disagree on them";

  pcl_bridge::PclEuclideanClusters euclid(eps, min_points);
  std::vector<int> euclid_labels;
  r.euclidean_clusters = euclid.cluster(points, &euclid_labels);
  r.identical = pcl_bridge::identical_clusters(euclid_labels, labels);
  r.ari = pcl_bridge::adjusted_rand_index(labels, euclid_labels);
  return r;
}

}  // namespace kestrel::perception::test
