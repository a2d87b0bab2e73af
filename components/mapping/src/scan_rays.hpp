// Turning a Scan into rays, identically for both maps (private): validation, max-range
// truncation, the end key, and the counters every integration reports.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "kestrel/mapping/inputs.hpp"
#include "kestrel/mapping/map_types.hpp"

namespace kestrel::mapping {

// Longest max_range_m accepted (m): a depth camera sees ~10 m; anything near this is corrupt.
constexpr double kMaxSensorRange_m = 1000.0;
// Most points accepted in one scan: ten full 848 x 480 frames; more is a corrupt message.
constexpr std::size_t kMaxScanPoints = std::size_t{1} << 22;

struct Ray {
  Eigen::Vector3d end;      // the point, or the point on the ray at max range
  Eigen::Vector3i end_key;  // key_of(end)
  bool hit;                 // end point within max range: its cell is marked occupied
};

// Empty when the scan can be integrated at all; otherwise the one-line reason.
std::string scan_refusal(const Scan& scan);

// Rays of every usable point (scan_refusal(scan) must be empty). Fills points / hits /
// beyond_range / invalid / dynamic_points of `result`.
void prepare_rays(const Scan& scan, double inv_res, std::vector<Ray>* rays, ScanResult* result);

}  // namespace kestrel::mapping
