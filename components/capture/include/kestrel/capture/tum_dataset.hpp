// The TUM RGB-D dataset layout (Sturm et al., IROS 2012; also the Bonn RGB-D Dynamic dataset):
//   <root>/depth.txt        "# comment" lines, then "timestamp filename" per frame,
//                           e.g. "1305031102.160407 depth/1305031102.160407.png"
//   <root>/depth/*.png      16-bit single channel, 5000 units per metre, 0 = no depth
//   <root>/groundtruth.txt  "timestamp tx ty tz qx qy qz qw": the pose of the colour camera's
//                           optical centre (optical axes) in the motion-capture frame, metres
// Timestamps are seconds since the Unix epoch, parsed exactly to ns (decimal_time.hpp).
//
// Lines that do not parse, and lines whose stamp is not later than the previous accepted one,
// are skipped and reported (IndexProblem); the rest are kept in file order.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "kestrel/capture/index_problem.hpp"

namespace kestrel::capture {

struct TumDepthEntry {
  int64_t stamp_ns = 0;
  std::string file;   // as written, relative to the root
  std::string where;  // "depth.txt:17", for messages
};

struct TumPose {
  int64_t stamp_ns = 0;
  Eigen::Isometry3d T_dataset_tracked = Eigen::Isometry3d::Identity();  // quaternion normalised
};

// Throws std::runtime_error naming the file if it cannot be opened.
std::vector<TumDepthEntry> read_tum_depth_index(const std::string& path, std::vector<IndexProblem>* problems);
std::vector<TumPose> read_tum_trajectory(const std::string& path, std::vector<IndexProblem>* problems);

// Index lines of the same layout (for tests and tools that write TUM-layout folders): stamps
// with 6 decimals as TUM writes them (9 when stamp_ns is not a whole microsecond), poses with
// 17 significant digits so that they read back exactly. No trailing newline.
std::string tum_depth_line(int64_t stamp_ns, const std::string& file);
std::string tum_pose_line(int64_t stamp_ns, const Eigen::Isometry3d& T_dataset_tracked);

}  // namespace kestrel::capture
