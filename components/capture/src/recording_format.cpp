#include "kestrel/capture/recording_format.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <stdexcept>

#include "kestrel/common/config.hpp"
#include "line_reader.hpp"

namespace kestrel::capture {
namespace {

std::string g17(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

bool parse_double(const std::string& s, double* out) {
  if (s.empty()) return false;
  char* end = nullptr;
  *out = std::strtod(s.c_str(), &end);
  return end == s.c_str() + s.size() && std::isfinite(*out);
}

template <class Int>
bool parse_int(const std::string& s, Int* out) {
  if (s.empty()) return false;
  char* end = nullptr;
  errno = 0;
  const long long v = std::strtoll(s.c_str(), &end, 10);
  if (end != s.c_str() + s.size() || errno == ERANGE) return false;
  *out = static_cast<Int>(v);
  return static_cast<long long>(*out) == v;
}

}  // namespace

std::string depth_index_header() {
  return "# sequence,stamp_ns,file,width,height,fx,fy,cx,cy,distortion_model,d0,d1,d2,d3,d4";
}

std::string odometry_index_header() { return "# stamp_ns,x,y,z,qx,qy,qz,qw,vx,vy,vz,wx,wy,wz"; }

std::string format_depth_row(const RecordedFrameRow& r) {
  const PinholeCamera& c = r.camera.pinhole;
  std::string s = std::to_string(r.sequence) + "," + std::to_string(r.stamp_ns) + "," + r.file + "," +
                  std::to_string(c.width) + "," + std::to_string(c.height) + "," + g17(c.fx) + "," + g17(c.fy) + "," +
                  g17(c.cx) + "," + g17(c.cy) + "," + r.camera.distortion_model;
  for (double d : r.camera.distortion) s += "," + g17(d);
  return s;
}

std::string format_odometry_row(const PoseSample& p) {
  const Eigen::Quaterniond& q = p.q_world_body;
  const Eigen::Vector3d& t = p.position_m;
  std::string s = std::to_string(p.stamp_ns);
  for (double v : {t.x(), t.y(), t.z(), q.x(), q.y(), q.z(), q.w(), p.velocity_body_mps.x(), p.velocity_body_mps.y(),
                   p.velocity_body_mps.z(), p.angular_velocity_body_radps.x(), p.angular_velocity_body_radps.y(),
                   p.angular_velocity_body_radps.z()}) {
    s += "," + g17(v);
  }
  return s;
}

std::optional<RecordedFrameRow> parse_depth_row(const std::vector<std::string>& f) {
  if (f.size() != 15) return std::nullopt;
  RecordedFrameRow r;
  PinholeCamera& c = r.camera.pinhole;
  if (!parse_int(f[0], &r.sequence) || !parse_int(f[1], &r.stamp_ns) || f[2].empty() || !parse_int(f[3], &c.width) ||
      !parse_int(f[4], &c.height) || !parse_double(f[5], &c.fx) || !parse_double(f[6], &c.fy) ||
      !parse_double(f[7], &c.cx) || !parse_double(f[8], &c.cy) || f[9].empty()) {
    return std::nullopt;
  }
  if (c.width <= 0 || c.height <= 0 || c.fx <= 0.0 || c.fy <= 0.0 || r.stamp_ns < 0) return std::nullopt;
  r.file = f[2];
  r.camera.distortion_model = f[9];
  for (int i = 0; i < 5; ++i) {
    if (!parse_double(f[10 + i], &r.camera.distortion[i])) return std::nullopt;
  }
  return r;
}

std::optional<PoseSample> parse_odometry_row(const std::vector<std::string>& f) {
  if (f.size() != 14) return std::nullopt;
  PoseSample p;
  if (!parse_int(f[0], &p.stamp_ns)) return std::nullopt;
  double v[13];
  for (int i = 0; i < 13; ++i) {
    if (!parse_double(f[i + 1], &v[i])) return std::nullopt;
  }
  const Eigen::Quaterniond q(v[6], v[3], v[4], v[5]);
  if (!(std::abs(q.norm() - 1.0) < 1e-6)) return std::nullopt;
  p.q_world_body = q;
  p.position_m = Eigen::Vector3d(v[0], v[1], v[2]);
  p.velocity_body_mps = Eigen::Vector3d(v[7], v[8], v[9]);
  p.angular_velocity_body_radps = Eigen::Vector3d(v[10], v[11], v[12]);
  return p;
}

Recording read_recording(const std::string& dir, std::vector<IndexProblem>* problems) {
  Recording rec;
  const std::string meta_path = dir + "/" + kRecordingMetaFile;
  {
    std::ifstream probe(meta_path);
    if (!probe) throw std::runtime_error(meta_path + ": missing (not a Kestrel recording)");
  }
  try {
    const Config meta = Config::from_file(meta_path);
    const std::string format = meta.get<std::string>("format");
    if (format != "kestrel-depth") meta.fail("format", "expected 'kestrel-depth', got '" + format + "'");
    const int version = meta.get<int>("version");
    if (version != 1) meta.fail("version", "this build reads version 1, the recording is version " + std::to_string(version));
    const std::string unit = meta.get<std::string>("depth_unit");
    if (unit != "mm") meta.fail("depth_unit", "expected 'mm', got '" + unit + "'");
    rec.source = meta.get<std::string>("source");
    meta.get<std::string>("created_utc");
    meta.finish();
  } catch (const ConfigError& e) {
    throw std::runtime_error(e.what());
  }

  const std::string depth_path = dir + "/" + kRecordingDepthIndex;
  LineReader depth(depth_path, ',');
  std::vector<std::string> fields;
  while (depth.next(&fields)) {
    const std::string at = depth_path + ":" + std::to_string(depth.line_number());
    auto row = parse_depth_row(fields);
    if (!row) {
      problems->push_back({"index_lines_unparsable", at + ": cannot parse '" + depth.line() + "' (expected " +
                                                         depth_index_header().substr(2) + ")"});
      continue;
    }
    if (!rec.frames.empty() && row->stamp_ns <= rec.frames.back().stamp_ns) {
      problems->push_back({"index_lines_out_of_order", at + ": stamp " + fields[1] +
                                                           " ns is not after the previous frame's (" +
                                                           rec.frames.back().where + "); line skipped"});
      continue;
    }
    row->where = depth.where();
    rec.frames.push_back(std::move(*row));
  }

  const std::string odom_path = dir + "/" + kRecordingOdometryIndex;
  if (std::ifstream(odom_path)) {
    LineReader odom(odom_path, ',');
    while (odom.next(&fields)) {
      const std::string at = odom_path + ":" + std::to_string(odom.line_number());
      auto pose = parse_odometry_row(fields);
      if (!pose) {
        problems->push_back({"index_lines_unparsable", at + ": cannot parse '" + odom.line() + "' (expected " +
                                                           odometry_index_header().substr(2) + ")"});
        continue;
      }
      if (!rec.poses.empty() && pose->stamp_ns <= rec.poses.back().stamp_ns) {
        problems->push_back({"index_lines_out_of_order", at + ": stamp " + fields[0] +
                                                             " ns is not after the previous pose's; line skipped"});
        continue;
      }
      rec.poses.push_back(*pose);
    }
  }
  return rec;
}

}  // namespace kestrel::capture
