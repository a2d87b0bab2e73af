#include "kestrel/capture/tum_dataset.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "kestrel/capture/decimal_time.hpp"
#include "line_reader.hpp"

namespace kestrel::capture {
namespace {

bool parse_double(const std::string& s, double* out) {
  if (s.empty()) return false;
  char* end = nullptr;
  *out = std::strtod(s.c_str(), &end);
  return end == s.c_str() + s.size() && std::isfinite(*out);
}

}  // namespace

std::vector<TumDepthEntry> read_tum_depth_index(const std::string& path, std::vector<IndexProblem>* problems) {
  LineReader reader(path);
  std::vector<TumDepthEntry> entries;
  std::vector<std::string> tokens;
  while (reader.next(&tokens)) {
    const std::string where = reader.where();
    std::optional<int64_t> stamp;
    if (tokens.size() != 2 || !(stamp = parse_decimal_seconds_ns(tokens[0]))) {
      problems->push_back({"index_lines_unparsable", path + ":" + std::to_string(reader.line_number()) +
                                                         ": cannot parse '" + reader.line() +
                                                         "' (expected 'timestamp filename')"});
      continue;
    }
    if (!entries.empty() && *stamp <= entries.back().stamp_ns) {
      problems->push_back({"index_lines_out_of_order",
                           path + ":" + std::to_string(reader.line_number()) + ": timestamp " + tokens[0] +
                               " is not after the previous frame's (" + entries.back().where + "); line skipped"});
      continue;
    }
    entries.push_back({*stamp, tokens[1], where});
  }
  return entries;
}

std::vector<TumPose> read_tum_trajectory(const std::string& path, std::vector<IndexProblem>* problems) {
  LineReader reader(path);
  std::vector<TumPose> poses;
  std::vector<std::string> tokens;
  int64_t last_stamp = 0;
  std::string last_where;
  while (reader.next(&tokens)) {
    const std::string at = path + ":" + std::to_string(reader.line_number());
    std::optional<int64_t> stamp;
    double v[7];
    bool ok = tokens.size() == 8 && (stamp = parse_decimal_seconds_ns(tokens[0])).has_value();
    for (int i = 0; ok && i < 7; ++i) ok = parse_double(tokens[i + 1], &v[i]);
    if (!ok) {
      problems->push_back({"index_lines_unparsable",
                           at + ": cannot parse '" + reader.line() + "' (expected 'timestamp tx ty tz qx qy qz qw')"});
      continue;
    }
    Eigen::Quaterniond q(v[6], v[3], v[4], v[5]);  // file order x y z w; Eigen's constructor takes w first
    const double norm = q.norm();
    if (!(norm > 0.5 && norm < 1.5)) {
      problems->push_back({"index_lines_unparsable",
                           at + ": quaternion norm " + std::to_string(norm) + " is not near 1; line skipped"});
      continue;
    }
    if (!poses.empty() && *stamp <= last_stamp) {
      problems->push_back({"index_lines_out_of_order", at + ": timestamp " + tokens[0] +
                                                           " is not after the previous pose's (" + last_where +
                                                           "); line skipped"});
      continue;
    }
    TumPose p;
    p.stamp_ns = *stamp;
    p.T_dataset_tracked.linear() = q.normalized().toRotationMatrix();
    p.T_dataset_tracked.translation() = Eigen::Vector3d(v[0], v[1], v[2]);
    poses.push_back(p);
    last_stamp = *stamp;
    last_where = reader.where();
  }
  return poses;
}

std::string tum_depth_line(int64_t stamp_ns, const std::string& file) {
  return format_decimal_seconds(stamp_ns, stamp_ns % 1000 == 0 ? 6 : 9) + " " + file;
}

std::string tum_pose_line(int64_t stamp_ns, const Eigen::Isometry3d& T) {
  const Eigen::Quaterniond q(T.linear());
  const Eigen::Vector3d t = T.translation();
  char buf[512];
  std::snprintf(buf, sizeof buf, " %.17g %.17g %.17g %.17g %.17g %.17g %.17g", t.x(), t.y(), t.z(), q.x(), q.y(),
                q.z(), q.w());
  return format_decimal_seconds(stamp_ns, stamp_ns % 1000 == 0 ? 6 : 9) + buf;
}

}  // namespace kestrel::capture
