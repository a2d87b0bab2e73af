// kestrel-test-capture-tum: writes a TUM RGB-D layout folder for the capture integration tests.
// Depth frames are rendered by the simulator's D455 model (scenario "crossing": people walking)
// from a vehicle flying +x at 1 m/s, stored as 16-bit PNGs in TUM's units (5000 per metre), with
// depth.txt and a 100 Hz groundtruth.txt of the camera's optical pose (what TUM's motion capture
// gives). expected.csv says what a replay must publish:
//   frame,<stamp_ns>,<file>,<1 if the file is good, 0 if this program damaged it on purpose>
//   pose,<stamp_ns>,x,y,z,qx,qy,qz,qw      (the true body pose, world ENU / body FLU)
//   agent,<stamp_ns>,<index>,x,y,z         (each agent's true centre at each frame's time)
//   kestrel-test-capture-tum --out DIR [--frames 45] [--corrupt 20,31] [--scenario crossing|FILE] [--speed 1]
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>

#include <CLI/CLI.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "kestrel/capture/decimal_time.hpp"
#include "kestrel/capture/tum_dataset.hpp"
#include "kestrel/sim/depth_camera.hpp"
#include "kestrel/sim/world.hpp"

namespace {

constexpr int64_t kFirstStampNs = 1305031102160407000LL;  // a TUM fr1 stamp
constexpr int64_t kFramePeriodNs = 33'333'000;            // 30 Hz in whole microseconds

// The vehicle flies +x from the scenario's start at speed_mps, 1.2 m up, with a slow yaw.
Eigen::Isometry3d body_pose(const kestrel::sim::World& world, double speed_mps, double t_s) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = world.start() + Eigen::Vector3d(speed_mps * t_s, 0.0, 1.2 - world.start().z());
  T.linear() = Eigen::AngleAxisd(0.05 * t_s, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return T;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Writes a TUM-layout depth folder rendered by the simulator, and what a replay must publish"};
  std::string out, scenario = "crossing";
  int frames = 45;
  double speed_mps = 1.0;
  std::vector<int> corrupt;
  app.add_option("--out", out, "folder to create")->required();
  app.add_option("--frames", frames, "frames at 30 Hz")->check(CLI::Range(1, 100000));
  app.add_option("--corrupt", corrupt, "frame indices whose PNG is replaced by garbage")->delimiter(',');
  app.add_option("--scenario", scenario, "simulator scenario (name or file)");
  app.add_option("--speed", speed_mps, "forward speed of the camera, m/s")->check(CLI::Range(0.0, 10.0));
  CLI11_PARSE(app, argc, argv);

  namespace fs = std::filesystem;
  fs::create_directories(out + "/depth");
  const kestrel::sim::World world = kestrel::sim::load_world(scenario);
  kestrel::sim::DepthCameraConfig cc;
  const kestrel::sim::DepthCamera camera(world, cc);
  const std::set<int> bad(corrupt.begin(), corrupt.end());

  std::ofstream index(out + "/depth.txt"), expected(out + "/expected.csv");
  index << "# depth maps\n# file: 'kestrel-test-capture-tum " << scenario << "'\n# timestamp filename\n";
  expected << "# frame,stamp_ns,file,good | pose,stamp_ns,x,y,z,qx,qy,qz,qw\n";
  for (int i = 0; i < frames; ++i) {
    const int64_t stamp = kFirstStampNs + i * kFramePeriodNs;
    const double t = 1e-9 * static_cast<double>(i * kFramePeriodNs);
    const std::string file = "depth/" + kestrel::capture::format_decimal_seconds(stamp, 6) + ".png";
    if (bad.count(i)) {
      std::ofstream(out + "/" + file) << "damaged on purpose\n";
    } else {
      std::vector<uint16_t> mm = camera.render(body_pose(world, speed_mps, t) * cc.T_body_camera, t);
      for (auto& v : mm) v = static_cast<uint16_t>(v * 5);  // TUM: 5000 per metre; <= 13.1 m fits
      cv::imwrite(out + "/" + file, cv::Mat(cc.intrinsics.height, cc.intrinsics.width, CV_16UC1, mm.data()));
    }
    index << kestrel::capture::tum_depth_line(stamp, file) << "\n";
    expected << "frame," << stamp << "," << file << "," << (bad.count(i) ? 0 : 1) << "\n";
    const auto agents = world.agent_states(t);
    for (std::size_t a = 0; a < agents.size(); ++a) {
      const Eigen::Vector3d& c = agents[a].position;
      char buf[200];
      std::snprintf(buf, sizeof buf, "agent,%lld,%zu,%.9g,%.9g,%.9g\n", static_cast<long long>(stamp), a, c.x(), c.y(), c.z());
      expected << buf;
    }
  }
  std::ofstream gt(out + "/groundtruth.txt");
  gt << "# ground truth trajectory\n# timestamp tx ty tz qx qy qz qw\n";
  const int64_t last = kFirstStampNs + (frames - 1) * kFramePeriodNs + 20'000'000;
  for (int64_t s = kFirstStampNs - 20'000'000; s <= last; s += 10'000'000) {
    const Eigen::Isometry3d T_world_body = body_pose(world, speed_mps, 1e-9 * static_cast<double>(s - kFirstStampNs));
    gt << kestrel::capture::tum_pose_line(s, T_world_body * cc.T_body_camera) << "\n";
    const Eigen::Quaterniond q(T_world_body.linear());
    const Eigen::Vector3d p = T_world_body.translation();
    char buf[512];
    std::snprintf(buf, sizeof buf, "pose,%lld,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n", static_cast<long long>(s),
                  p.x(), p.y(), p.z(), q.x(), q.y(), q.z(), q.w());
    expected << buf;
  }
  std::printf("%s: %d frames (%zu damaged), %s scenario\n", out.c_str(), frames, bad.size(), scenario.c_str());
  return 0;
}
