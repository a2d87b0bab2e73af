// kestrel_msgs <-> kestrel_mapping's plain structs (map server issue, item 3), field for field
// (components/mapping/README.md, "Topics"). Used by kestrel-map, by the truth-fed scan
// publisher of the integration test and by the tests. Conversions from the wire check
// everything a malformed or hostile message could get wrong and return a one-line reason
// instead of throwing; conversions to the wire cannot fail.
#pragma once

#include <string>

#include "kestrel/mapping/global_map.hpp"
#include "kestrel/mapping/inputs.hpp"
#include "kestrel/mapping/local_grid.hpp"
#include "kestrel_msgs/msg/LocalMap.h"
#include "kestrel_msgs/msg/ObstacleArray.h"
#include "kestrel_msgs/msg/Octomap.h"
#include "kestrel_msgs/msg/Scan.h"

namespace kestrel::mapping::msgs {

inline constexpr const char* kWorldFrame = "world";

// The cloud needs FLOAT32 fields x, y, z (count 1) and may carry a UINT8 field "class"
// (Scan_Constants; other values read as unknown), any offsets and point_step, little endian,
// row_step * height bytes at least. Returns "" on success, else why the scan is refused
// (then *out is unspecified). Non-finite coordinates are passed on: the map counts them.
std::string from_msg(const kestrel_msgs::msg::Scan& msg, Scan* out);
// x, y, z FLOAT32 then class UINT8 (point_step 13, packed), height 1, frame "world".
void to_msg(const Scan& scan, kestrel_msgs::msg::Scan* msg);

// Obstacle -> TrackedObstacle: semi_axes + inflation_m, R from the normalised orientation; a
// non-finite or zero quaternion gives a non-finite R, which Re-Free skips and counts. Returns
// "" or the reason for refusing the whole list (an unknown classification value).
std::string from_msg(const kestrel_msgs::msg::ObstacleArray& msg, ObstacleList* out);
void to_msg(const ObstacleList& list, kestrel_msgs::msg::ObstacleArray* msg);  // inflation_m 0

void to_msg(const LocalGrid& grid, double stamp_s, kestrel_msgs::msg::LocalMap* msg);
// Throws std::invalid_argument (wrong bitset lengths, bad geometry: LocalGrid::from_bits).
LocalGrid from_msg(const kestrel_msgs::msg::LocalMap& msg);

// binary = true, id "OcTree", data = OcTree::writeBinaryData (what octomap_msgs carries).
void to_msg(const OctomapSnapshot& snapshot, double stamp_s, kestrel_msgs::msg::Octomap* msg);

}  // namespace kestrel::mapping::msgs
