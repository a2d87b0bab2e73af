// Settings and per-call results shared by the dense local map and the global OctoMap
// (map server issue, items 1-2). Counters are what system/health reports.
#pragma once

#include <cstddef>
#include <string>

namespace kestrel::mapping {

// Re-Free (paper §III-C): once an obstacle is confirmed dynamic, every known cell inside its
// current ellipsoid and every known cell its history footprint boxes touch is set free.
struct RefreeConfig {
  bool enabled = true;
  // Also require perception's class_final flag, not only classification == dynamic.
  bool require_final_class = false;
  // An ellipsoid semi-axis or footprint half extent above this is treated as corrupt (m, > 0).
  double max_half_extent_m = 3.0;
  void validate() const;  // throws std::invalid_argument
};

// One scan's integration. A refused scan changes nothing.
struct ScanResult {
  bool accepted = false;
  std::string refusal;             // one line, when !accepted
  std::size_t points = 0;          // points in the scan
  std::size_t hits = 0;            // end points within max range
  std::size_t beyond_range = 0;    // rays that cleared up to max range and marked nothing
  std::size_t invalid = 0;         // NaN / infinite points or points at the sensor origin: skipped
  std::size_t dynamic_points = 0;  // points perception classed dynamic (fused all the same)
  std::size_t hits_outside = 0;    // end points outside this map's bounds (not marked)
  std::size_t cells_hit = 0;       // distinct cells updated as occupied
  std::size_t cells_missed = 0;    // distinct cells updated as free
};

struct RefreeResult {
  std::size_t obstacles = 0;         // obstacles in the list
  std::size_t dynamic_applied = 0;   // confirmed dynamic, Re-Free applied
  std::size_t invalid_skipped = 0;   // non-finite or oversized geometry: that part skipped
  std::size_t cells_freed = 0;       // known cells set to the free clamp (a cell in two boxes counts twice)
  std::size_t occupied_freed = 0;    // of which were occupied before
};

}  // namespace kestrel::mapping
