#include "kestrel/perception/dbscan.hpp"

#include <stdexcept>

#include "kd_tree.hpp"

namespace kestrel::perception {

struct Dbscan::Impl {
  detail::PointCloudAdaptor adaptor;
  std::vector<std::uint32_t> neighbours;
  std::vector<std::uint32_t> seeds;
};

Dbscan::Dbscan(const DbscanConfig& config) : config_(config), impl_(std::make_unique<Impl>()) {
  if (!(config.eps_m > 0.0)) throw std::invalid_argument("Dbscan: eps_m must be positive");
  if (config.min_points < 1) throw std::invalid_argument("Dbscan: min_points must be >= 1");
}

Dbscan::~Dbscan() = default;
Dbscan::Dbscan(Dbscan&&) noexcept = default;
Dbscan& Dbscan::operator=(Dbscan&&) noexcept = default;

int Dbscan::cluster(const std::vector<Eigen::Vector3f>& points, std::vector<int>* labels) {
  constexpr int kUnvisited = -2;
  labels->assign(points.size(), kUnvisited);
  if (points.empty()) return 0;
  Impl& m = *impl_;
  auto tree = detail::build_kd_tree(&m.adaptor, &points);
  const auto eps_sq = static_cast<float>(config_.eps_m * config_.eps_m);
  const auto min_points = static_cast<std::size_t>(config_.min_points);
  const nanoflann::SearchParams unsorted(32, 0.0f, false);

  auto neighbours_of = [&](std::uint32_t i) {
    detail::IndexRadiusSet set(eps_sq, &m.neighbours);
    tree->findNeighbors(set, points[i].data(), unsorted);
  };

  int clusters = 0;
  for (std::uint32_t i = 0; i < points.size(); ++i) {
    if ((*labels)[i] != kUnvisited) continue;
    neighbours_of(i);
    if (m.neighbours.size() < min_points) {
      (*labels)[i] = kNoise;  // may still become a border point of a later cluster
      continue;
    }
    const int c = clusters++;
    (*labels)[i] = c;
    m.seeds.assign(m.neighbours.begin(), m.neighbours.end());
    for (std::size_t k = 0; k < m.seeds.size(); ++k) {
      const std::uint32_t q = m.seeds[k];
      int& label = (*labels)[q];
      if (label == kNoise) label = c;  // border point: reached, never expanded
      if (label != kUnvisited) continue;
      label = c;
      neighbours_of(q);
      if (m.neighbours.size() >= min_points) {
        for (std::uint32_t r : m.neighbours) {
          if ((*labels)[r] < 0) m.seeds.push_back(r);  // unvisited or noise
        }
      }
    }
  }
  return clusters;
}

}  // namespace kestrel::perception
