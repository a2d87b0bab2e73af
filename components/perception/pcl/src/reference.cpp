#include "kestrel/perception_pcl/reference.hpp"

#include <pcl/common/common.h>
#include <pcl/filters/voxel_grid.h>
#include <pcl/search/kdtree.h>
#include <pcl/segmentation/extract_clusters.h>

#include <algorithm>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <utility>

namespace kestrel::perception::pcl_bridge {
namespace {

using Cloud = pcl::PointCloud<pcl::PointXYZ>;

// Refills *cloud in place (no allocation once warm), as a PCL user's driver callback would.
void fill(const std::vector<Eigen::Vector3f>& points, Cloud* cloud) {
  cloud->resize(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) (*cloud)[i].getVector3fMap() = points[i];
  cloud->width = static_cast<std::uint32_t>(points.size());
  cloud->height = 1;
  cloud->is_dense = true;
}

}  // namespace

struct PclVoxelGrid::Impl {
  float size;
  Cloud::Ptr input{new Cloud};
  Cloud output;
  pcl::VoxelGrid<pcl::PointXYZ> grid;
};

PclVoxelGrid::PclVoxelGrid(const VoxelFilterConfig& config) : impl_(std::make_unique<Impl>()) {
  if (!(config.voxel_size_m > 0.0)) throw std::invalid_argument("PclVoxelGrid: voxel_size_m must be positive");
  if (config.min_points_per_voxel < 1) throw std::invalid_argument("PclVoxelGrid: min_points_per_voxel must be >= 1");
  impl_->size = static_cast<float>(config.voxel_size_m);
  impl_->grid.setLeafSize(impl_->size, impl_->size, impl_->size);
  impl_->grid.setMinimumPointsNumberPerVoxel(static_cast<unsigned int>(config.min_points_per_voxel));
}

PclVoxelGrid::~PclVoxelGrid() = default;

void PclVoxelGrid::filter(const std::vector<Eigen::Vector3f>& points, std::vector<Eigen::Vector3f>* centroids) {
  centroids->clear();
  if (points.empty()) return;
  Impl& m = *impl_;
  fill(points, m.input.get());
  // The same test VoxelGrid::applyFilter makes (voxel_grid.hpp), made first so that an overflow
  // is an error here instead of PCL's warning and an unfiltered copy of the input.
  Eigen::Vector4f lo, hi;
  pcl::getMinMax3D(*m.input, lo, hi);
  const Eigen::Array3f inverse = Eigen::Array3f::Ones() / Eigen::Array3f::Constant(m.size);
  const Eigen::Array3f span = (hi - lo).head<3>().array() * inverse;
  const std::int64_t dx = static_cast<std::int64_t>(span[0]) + 1, dy = static_cast<std::int64_t>(span[1]) + 1,
                     dz = static_cast<std::int64_t>(span[2]) + 1;
  if (dx * dy * dz > static_cast<std::int64_t>(std::numeric_limits<std::int32_t>::max())) {
    std::ostringstream os;
    os << "PclVoxelGrid: a bounding box of " << (hi - lo).x() << " x " << (hi - lo).y() << " x " << (hi - lo).z()
       << " m is " << dx << " x " << dy << " x " << dz << " voxels of " << m.size
       << " m, beyond PCL VoxelGrid's int32 index (2^31 - 1): split the cloud";
    throw std::invalid_argument(os.str());
  }
  m.grid.setInputCloud(m.input);
  m.grid.filter(m.output);
  centroids->reserve(m.output.size());
  for (const pcl::PointXYZ& p : m.output) centroids->emplace_back(p.x, p.y, p.z);
}

struct PclEuclideanClusters::Impl {
  Cloud::Ptr input{new Cloud};
  pcl::search::KdTree<pcl::PointXYZ>::Ptr tree{new pcl::search::KdTree<pcl::PointXYZ>};
  pcl::EuclideanClusterExtraction<pcl::PointXYZ> extraction;
  std::vector<pcl::PointIndices> clusters;
  std::vector<std::pair<pcl::index_t, std::size_t>> order;  // (lowest point, cluster)
};

PclEuclideanClusters::PclEuclideanClusters(double tolerance_m, int min_size) : impl_(std::make_unique<Impl>()) {
  if (!(tolerance_m > 0.0)) throw std::invalid_argument("PclEuclideanClusters: tolerance_m must be positive");
  if (min_size < 1) throw std::invalid_argument("PclEuclideanClusters: min_size must be >= 1");
  impl_->extraction.setClusterTolerance(tolerance_m);
  impl_->extraction.setMinClusterSize(min_size);
  impl_->extraction.setMaxClusterSize(std::numeric_limits<pcl::uindex_t>::max());
  impl_->extraction.setSearchMethod(impl_->tree);
}

PclEuclideanClusters::~PclEuclideanClusters() = default;

int PclEuclideanClusters::cluster(const std::vector<Eigen::Vector3f>& points, std::vector<int>* labels) {
  labels->assign(points.size(), Dbscan::kNoise);
  if (points.empty()) return 0;
  Impl& m = *impl_;
  fill(points, m.input.get());
  m.tree->setInputCloud(m.input);
  m.extraction.setInputCloud(m.input);
  m.clusters.clear();
  m.extraction.extract(m.clusters);
  // PCL returns the clusters largest first; number them by their lowest point, as Dbscan does.
  m.order.clear();
  for (std::size_t c = 0; c < m.clusters.size(); ++c) {
    const auto& indices = m.clusters[c].indices;
    m.order.emplace_back(*std::min_element(indices.begin(), indices.end()), c);
  }
  std::sort(m.order.begin(), m.order.end());
  for (std::size_t rank = 0; rank < m.order.size(); ++rank) {
    for (const pcl::index_t i : m.clusters[m.order[rank].second].indices) {
      (*labels)[static_cast<std::size_t>(i)] = static_cast<int>(rank);
    }
  }
  return static_cast<int>(m.clusters.size());
}

}  // namespace kestrel::perception::pcl_bridge
