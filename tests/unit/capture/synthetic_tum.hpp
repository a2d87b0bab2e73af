// A small TUM-layout dataset written by the test itself: depth frames rendered by the simulator's
// D455 model (kestrel_sim_world, scenario "crossing": people walking) from a vehicle flying along
// +x at 1 m/s, saved as 16-bit PNGs in TUM's units (5000 per metre), with depth.txt and a 100 Hz
// groundtruth.txt of the camera's optical-frame pose (what TUM's motion capture gives). The test
// keeps what it wrote — the millimetre images, stamps and true body poses — to judge the replay.
#pragma once

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "kestrel/capture/decimal_time.hpp"
#include "kestrel/capture/tum_dataset.hpp"
#include "kestrel/sim/depth_camera.hpp"
#include "kestrel/sim/world.hpp"
#include "test_support.hpp"

namespace kestrel::capture::test {

struct SyntheticTum {
  PinholeCamera camera;
  Eigen::Isometry3d T_body_camera;
  std::vector<int64_t> frame_stamps_ns;
  std::vector<std::string> files;
  std::vector<std::vector<uint16_t>> depth_mm;  // as rendered
  std::vector<int64_t> pose_stamps_ns;
  std::vector<Eigen::Isometry3d> T_world_body;  // true body poses at pose_stamps_ns
};

constexpr int64_t kFirstStampNs = 1305031102160407000LL;  // a TUM fr1 stamp: whole microseconds
constexpr int64_t kFramePeriodNs = 33'333'000;            // 30 Hz in whole microseconds, as TUM writes them

inline Eigen::Isometry3d body_pose(const sim::World& world, double t_s) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = world.start() + Eigen::Vector3d(1.0 * t_s, 0.0, 1.2 - world.start().z());
  T.linear() = Eigen::AngleAxisd(0.05 * t_s, Eigen::Vector3d::UnitZ()).toRotationMatrix();  // a slow yaw
  return T;
}

// Writes `frames` frames (and, if asked, groundtruth.txt) into dir, which must exist.
inline SyntheticTum write_synthetic_tum(const std::string& dir, int frames, bool groundtruth = true) {
  const sim::World world = sim::load_world("crossing");
  sim::DepthCameraConfig cc;  // D455 848x480, noise on (deterministic)
  const sim::DepthCamera cam(world, cc);
  SyntheticTum out;
  out.camera = cc.intrinsics;
  out.T_body_camera = cc.T_body_camera;
  std::filesystem::create_directories(dir + "/depth");
  std::ofstream index(dir + "/depth.txt");
  index << "# depth maps\n# file: 'kestrel synthetic'\n# timestamp filename\n";
  for (int i = 0; i < frames; ++i) {
    const int64_t stamp = kFirstStampNs + i * kFramePeriodNs;
    const double t = 1e-9 * static_cast<double>(i * kFramePeriodNs);
    std::vector<uint16_t> mm = cam.render(body_pose(world, t) * cc.T_body_camera, t);
    std::vector<uint16_t> raw(mm.size());
    for (std::size_t k = 0; k < mm.size(); ++k) raw[k] = static_cast<uint16_t>(mm[k] * 5);  // <= 6.5 m: fits
    const std::string file = "depth/" + format_decimal_seconds(stamp, 6) + ".png";
    write_png16(dir + "/" + file, out.camera.width, out.camera.height, raw);
    index << tum_depth_line(stamp, file) << "\n";
    out.frame_stamps_ns.push_back(stamp);
    out.files.push_back(file);
    out.depth_mm.push_back(std::move(mm));
  }
  if (groundtruth) {
    std::ofstream gt(dir + "/groundtruth.txt");
    gt << "# ground truth trajectory\n# timestamp tx ty tz qx qy qz qw\n";
    const int64_t first = kFirstStampNs - 20'000'000, last = out.frame_stamps_ns.back() + 20'000'000;
    for (int64_t s = first; s <= last; s += 10'000'000) {
      const double t = 1e-9 * static_cast<double>(s - kFirstStampNs);
      const Eigen::Isometry3d T_world_body = body_pose(world, t);
      gt << tum_pose_line(s, T_world_body * cc.T_body_camera) << "\n";
      out.pose_stamps_ns.push_back(s);
      out.T_world_body.push_back(T_world_body);
    }
  }
  return out;
}

}  // namespace kestrel::capture::test
