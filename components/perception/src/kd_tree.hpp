// nanoflann over a std::vector<Eigen::Vector3f>, and a radius result set that only collects
// indices (nanoflann's own stores (index, distance) pairs and may sort them). Private header.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include <Eigen/Core>
#include <nanoflann.hpp>

namespace kestrel::perception::detail {

struct PointCloudAdaptor {
  const std::vector<Eigen::Vector3f>* points = nullptr;
  std::size_t kdtree_get_point_count() const { return points->size(); }
  float kdtree_get_pt(std::size_t i, std::size_t dim) const { return (*points)[i][static_cast<int>(dim)]; }
  template <class BBox>
  bool kdtree_get_bbox(BBox&) const {
    return false;
  }
};

using KdTree3f = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<float, PointCloudAdaptor>,
                                                     PointCloudAdaptor, 3, std::uint32_t>;

// Collects every index within sqrt(radius_sq).
class IndexRadiusSet {
 public:
  IndexRadiusSet(float radius_sq, std::vector<std::uint32_t>* out) : radius_sq_(radius_sq), out_(out) { out_->clear(); }
  std::size_t size() const { return out_->size(); }
  bool full() const { return true; }
  bool addPoint(float dist_sq, std::uint32_t index) {
    if (dist_sq <= radius_sq_) out_->push_back(index);
    return true;
  }
  float worstDist() const { return radius_sq_; }

 private:
  float radius_sq_;
  std::vector<std::uint32_t>* out_;
};

// Stops at the first point within sqrt(radius_sq): an existence query.
class AnyWithinSet {
 public:
  explicit AnyWithinSet(float radius_sq) : radius_sq_(radius_sq) {}
  bool found() const { return found_; }
  std::size_t size() const { return found_ ? 1 : 0; }
  bool full() const { return true; }
  bool addPoint(float dist_sq, std::uint32_t) {
    if (dist_sq <= radius_sq_) {
      found_ = true;
      return false;
    }
    return true;
  }
  float worstDist() const { return radius_sq_; }

 private:
  float radius_sq_;
  bool found_ = false;
};

// Builds (or rebuilds) a tree over *points, which must outlive it.
inline std::unique_ptr<KdTree3f> build_kd_tree(PointCloudAdaptor* adaptor, const std::vector<Eigen::Vector3f>* points,
                                               std::size_t leaf_size = 12) {
  adaptor->points = points;
  auto tree = std::make_unique<KdTree3f>(3, *adaptor, nanoflann::KDTreeSingleIndexAdaptorParams(leaf_size));
  return tree;
}

}  // namespace kestrel::perception::detail
