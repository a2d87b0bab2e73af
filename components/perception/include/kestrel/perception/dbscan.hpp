// DBSCAN clustering of one frame's filtered points (paper §III, after Ester et al. 1996),
// neighbour queries on a nanoflann kd-tree rebuilt per frame.
//
// A point is a core point when at least min_points points (itself included) lie within
// eps_m of it; clusters are the sets of core points connected through eps-neighbourhoods,
// plus the non-core points within eps_m of one of their core points (border points, given to
// the first cluster that reaches them in input order). The rest is noise: that is also this
// library's radius outlier removal, at no extra cost. Deterministic for a given input order.
// Buffers are reused between calls. Not thread safe.
#pragma once

#include <memory>
#include <vector>

#include <Eigen/Core>

namespace kestrel::perception {

struct DbscanConfig {
  double eps_m = 0.25;
  int min_points = 5;
};

class Dbscan {
 public:
  static constexpr int kNoise = -1;

  explicit Dbscan(const DbscanConfig& config);  // throws std::invalid_argument
  ~Dbscan();
  Dbscan(Dbscan&&) noexcept;
  Dbscan& operator=(Dbscan&&) noexcept;

  // (*labels)[i] is the cluster of points[i], in [0, count), or kNoise. Returns count;
  // clusters are numbered in the order their first point appears.
  int cluster(const std::vector<Eigen::Vector3f>& points, std::vector<int>* labels);

 private:
  struct Impl;
  DbscanConfig config_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace kestrel::perception
