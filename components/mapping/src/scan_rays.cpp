#include "scan_rays.hpp"

#include <cmath>
#include <sstream>

#include "ray_walk.hpp"

namespace kestrel::mapping {

std::string scan_refusal(const Scan& scan) {
  std::ostringstream os;
  if (!scan.sensor_origin_m.allFinite()) {
    os << "scan " << scan.frame_index << ": sensor origin is not finite";
  } else if (!(std::isfinite(scan.max_range_m) && scan.max_range_m > 0.0 && scan.max_range_m <= kMaxSensorRange_m)) {
    os << "scan " << scan.frame_index << ": max_range_m " << scan.max_range_m << " is not in (0, " << kMaxSensorRange_m
       << "]";
  } else if (scan.points_m.size() > kMaxScanPoints) {
    os << "scan " << scan.frame_index << ": " << scan.points_m.size() << " points, more than the " << kMaxScanPoints
       << " a scan may hold";
  } else if (!scan.classes.empty() && scan.classes.size() != scan.points_m.size()) {
    os << "scan " << scan.frame_index << ": " << scan.classes.size() << " classes for " << scan.points_m.size()
       << " points";
  }
  return os.str();
}

void prepare_rays(const Scan& scan, double inv_res, std::vector<Ray>* rays, ScanResult* result) {
  rays->clear();
  rays->reserve(scan.points_m.size());
  const Eigen::Vector3d& o = scan.sensor_origin_m;
  const double max_range_sq = scan.max_range_m * scan.max_range_m;
  result->points = scan.points_m.size();
  for (std::size_t i = 0; i < scan.points_m.size(); ++i) {
    if (!scan.classes.empty() && scan.classes[i] == PointClass::kDynamic) ++result->dynamic_points;
    const Eigen::Vector3d p = scan.points_m[i].cast<double>();
    const Eigen::Vector3d d = p - o;
    const double r_sq = d.squaredNorm();
    // r_sq is NaN or infinite for a non-finite point; 0 for a point at the origin (no ray).
    if (!std::isfinite(r_sq) || r_sq == 0.0) {
      ++result->invalid;
      continue;
    }
    Ray ray;
    if (r_sq <= max_range_sq) {
      ray.end = p;
      ray.hit = true;
      ++result->hits;
    } else {
      ray.end = o + d * (scan.max_range_m / std::sqrt(r_sq));
      ray.hit = false;
      ++result->beyond_range;
    }
    ray.end_key = key_of(ray.end, inv_res);
    rays->push_back(ray);
  }
}

}  // namespace kestrel::mapping
