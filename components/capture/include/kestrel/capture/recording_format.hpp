// Kestrel's own depth recording layout, written by `kestrel-capture --record-dir DIR` and read
// back by the replay backend. Everything is lossless: PNG pixels are the published millimetres,
// stamps are integer ns, numbers are written with 17 significant digits (a double reads back
// bit for bit).
//   DIR/kestrel_depth.yaml  format: kestrel-depth, version: 1, depth_unit: mm, source: "..."
//   DIR/depth.csv           sequence,stamp_ns,file,width,height,fx,fy,cx,cy,distortion_model,d0,d1,d2,d3,d4
//   DIR/depth/<stamp_ns>.png   16-bit single channel, millimetres, 0 = invalid
//   DIR/odometry.csv        stamp_ns,x,y,z,qx,qy,qz,qw,vx,vy,vz,wx,wy,wz (only when odometry was
//                           published: pose of the body FLU in the world ENU, twist in the body frame)
// A row is appended only after its PNG is completely written, so a recording cut short by a
// crash or a full disk is still a valid recording of the frames before.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "kestrel/capture/depth_frame.hpp"
#include "kestrel/capture/index_problem.hpp"

namespace kestrel::capture {

inline constexpr const char* kRecordingMetaFile = "kestrel_depth.yaml";
inline constexpr const char* kRecordingDepthIndex = "depth.csv";
inline constexpr const char* kRecordingOdometryIndex = "odometry.csv";
inline constexpr const char* kRecordingFramesDir = "depth";

struct RecordedFrameRow {
  uint64_t sequence = 0;
  int64_t stamp_ns = 0;
  std::string file;  // relative to DIR: "depth/1305031102160407000.png"
  CameraModel camera;
  std::string where;  // "depth.csv:12" when read
};

std::string depth_index_header();
std::string odometry_index_header();
std::string format_depth_row(const RecordedFrameRow& row);
std::string format_odometry_row(const PoseSample& pose);
// nullopt if the fields do not make a row (wrong count, bad number, non-positive size).
std::optional<RecordedFrameRow> parse_depth_row(const std::vector<std::string>& fields);
std::optional<PoseSample> parse_odometry_row(const std::vector<std::string>& fields);

struct Recording {
  std::string source;  // from kestrel_depth.yaml
  std::vector<RecordedFrameRow> frames;  // stamps strictly increasing
  std::vector<PoseSample> poses;         // stamps strictly increasing; empty without odometry.csv
};

// Reads DIR's index files. Bad or out-of-order rows are skipped into problems. Throws
// std::runtime_error naming the file when kestrel_depth.yaml or depth.csv is missing or the
// metadata is not a version this code reads.
Recording read_recording(const std::string& dir, std::vector<IndexProblem>* problems);

}  // namespace kestrel::capture
