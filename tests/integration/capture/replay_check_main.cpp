// kestrel-test-capture-check: judges what kestrel-capture publishes against a folder written by
// kestrel-test-capture-tum. On the real topics it expects every good frame of expected.csv, in
// order, with its exact stamp, 16UC1 pixels equal to the TUM PNG's values / 5 (5000 per metre
// -> mm, worked out here from the PNG, not by the capture library), a camera_info with the same
// stamp and the D455 intrinsics, and (--odometry) every ground-truth pose on vehicle/odometry at
// its stamp equal to the true body pose. --skipped N: capture's health must count N corrupt
// frames. --first N: exactly the first N good frames and no more for --quiet-s (stepped replay).
// Prints one "ok"/"FAIL" line per check; exits 0 only if all pass.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <mutex>
#include <set>
#include <sstream>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <spdlog/spdlog.h>

#include "kestrel/runtime/component.hpp"
#include "kestrel/runtime/convert.hpp"
#include "kestrel/runtime/pubsub.hpp"
#include "kestrel_msgs/msg/Health.h"
#include "nav_msgs/msg/Odometry.h"
#include "sensor_msgs/msg/CameraInfo.h"
#include "sensor_msgs/msg/Image.h"
#include "test_program.hpp"

using namespace kestrel::runtime;

namespace {

struct ExpectedFrame {
  int64_t stamp_ns;
  std::string file;
};
struct ExpectedPose {
  int64_t stamp_ns;
  Eigen::Vector3d p;
  Eigen::Quaterniond q;
};

struct Options {
  std::string dir;
  bool odometry = false;
  int skipped = -1;  // -1: not checked
  int first = -1;    // -1: all frames
  double quiet_s = 1.5;
  double idle_timeout_s = 20.0;
};

class Checker {
 public:
  Checker(Node& node, Options o)
      : node_(node), o_(std::move(o)),
        image_sub_(node, kestrel::topics::depth_image,
                   [this](const sensor_msgs::msg::Image& m) { on_image(m); }, SubscriberOptions{Delivery::Loop, 100000}),
        info_sub_(node, kestrel::topics::depth_camera_info,
                  [this](const sensor_msgs::msg::CameraInfo& m) { on_info(m); }, SubscriberOptions{Delivery::Loop, 100000}),
        odom_sub_(node, kestrel::topics::odometry, [this](const nav_msgs::msg::Odometry& m) { on_odometry(m); },
                  SubscriberOptions{Delivery::Loop, 100000}),
        health_sub_(node, kestrel::topics::health, [this](const kestrel_msgs::msg::Health& m) { on_health(m); },
                    SubscriberOptions{Delivery::Loop, 1000}) {
    load_expected();
    last_activity_s_ = now_s();
    node.every(std::chrono::milliseconds(100), [this] { tick(); });
    spdlog::info("expecting {} frames{} from {}", wanted_frames(),
                 o_.odometry ? " and " + std::to_string(poses_.size()) + " poses" : std::string(), o_.dir);
  }

 private:
  std::size_t wanted_frames() const {
    return o_.first >= 0 ? std::min<std::size_t>(o_.first, frames_.size()) : frames_.size();
  }

  void load_expected() {
    std::ifstream in(o_.dir + "/expected.csv");
    if (!in) throw std::runtime_error(o_.dir + "/expected.csv: cannot open");
    std::string line;
    while (std::getline(in, line)) {
      if (line.empty() || line[0] == '#') continue;
      std::stringstream ss(line);
      std::string kind, field;
      std::getline(ss, kind, ',');
      std::vector<std::string> f;
      while (std::getline(ss, field, ',')) f.push_back(field);
      if (kind == "frame" && f.size() == 3) {
        if (f[2] == "1") frames_.push_back({std::stoll(f[0]), f[1]});
        else ++damaged_;
      } else if (kind == "pose" && f.size() == 8) {
        poses_.push_back({std::stoll(f[0]), {std::stod(f[1]), std::stod(f[2]), std::stod(f[3])},
                          Eigen::Quaterniond(std::stod(f[7]), std::stod(f[4]), std::stod(f[5]), std::stod(f[6]))});
      }
    }
    for (std::size_t i = 0; i < frames_.size(); ++i) frame_index_[frames_[i].stamp_ns] = i;
    for (std::size_t i = 0; i < poses_.size(); ++i) pose_index_[poses_[i].stamp_ns] = i;
  }

  // The millimetres a replay must publish for this frame: the TUM PNG's values / 5.
  bool expected_bytes(std::size_t i, std::vector<uint8_t>* bytes) {
    const cv::Mat raw = cv::imread(o_.dir + "/" + frames_[i].file, cv::IMREAD_UNCHANGED);
    if (raw.empty() || raw.type() != CV_16UC1) return false;
    bytes->resize(raw.total() * 2);
    for (int r = 0; r < raw.rows; ++r) {
      for (int c = 0; c < raw.cols; ++c) {
        const uint16_t v = raw.at<uint16_t>(r, c);
        if (v % 5 != 0) return false;  // the generator writes mm * 5
        const uint16_t mm = static_cast<uint16_t>(v / 5);
        const std::size_t k = (static_cast<std::size_t>(r) * raw.cols + c) * 2;
        (*bytes)[k] = static_cast<uint8_t>(mm & 0xff);  // little endian, as 16UC1 with is_bigendian 0
        (*bytes)[k + 1] = static_cast<uint8_t>(mm >> 8);
      }
    }
    return true;
  }

  void on_image(const sensor_msgs::msg::Image& m) {
    last_activity_s_ = now_s();
    const int64_t stamp = to_ns(m.header().stamp());
    ++images_;
    if (stamp <= last_image_stamp_) ++out_of_order_;
    last_image_stamp_ = stamp;
    const auto it = frame_index_.find(stamp);
    if (it == frame_index_.end()) {
      ++unknown_stamps_;
      return;
    }
    received_.push_back(it->second);
    std::vector<uint8_t> want;
    const bool same = m.encoding() == "16UC1" && m.is_bigendian() == 0 && m.width() == 848 && m.height() == 480 &&
                      m.step() == 848 * 2 && m.header().frame_id() == "camera_depth_optical_frame" &&
                      expected_bytes(it->second, &want) && m.data() == want;
    if (!same) {
      ++mismatched_;
      spdlog::error("frame {} (stamp {}) differs from {}", it->second, stamp, frames_[it->second].file);
    }
  }

  void on_info(const sensor_msgs::msg::CameraInfo& m) {
    const int64_t stamp = to_ns(m.header().stamp());
    const std::array<double, 9> k{426, 0, 424, 0, 426, 240, 0, 0, 1};
    if (frame_index_.count(stamp) && m.width() == 848 && m.height() == 480 && m.k() == k &&
        m.distortion_model() == "plumb_bob") {
      ++good_infos_;
    } else {
      ++bad_infos_;
    }
  }

  void on_odometry(const nav_msgs::msg::Odometry& m) {
    last_activity_s_ = now_s();
    const int64_t stamp = to_ns(m.header().stamp());
    const auto it = pose_index_.find(stamp);
    if (it == pose_index_.end()) {
      ++unknown_poses_;
      return;
    }
    const ExpectedPose& e = poses_[it->second];
    const double dp = (from_msg(m.pose().pose().position()) - e.p).norm();
    const double dq = from_msg(m.pose().pose().orientation()).angularDistance(e.q);
    max_pose_error_m_ = std::max(max_pose_error_m_, dp);
    max_rotation_error_rad_ = std::max(max_rotation_error_rad_, dq);
    ++poses_received_;
  }

  void on_health(const kestrel_msgs::msg::Health& m) {
    if (m.component_name() != "capture") return;
    for (const auto& c : m.counters()) {
      if (c.name() == "frames_skipped_corrupt") skipped_seen_ = static_cast<int>(c.value());
    }
    if (skipped_seen_ < 0) skipped_seen_ = 0;
  }

  void tick() {
    if (done_) return;
    const double now = now_s();
    const bool frames_in = received_.size() >= wanted_frames();
    const bool poses_in = !o_.odometry || poses_received_ >= poses_.size();
    if (frames_in && poses_in) {
      if (complete_s_ < 0) complete_s_ = now;
      const bool health_in = o_.skipped < 0 || skipped_seen_ == o_.skipped;
      const double settle_s = o_.first >= 0 ? o_.quiet_s : 0.0;  // stepped: make sure no further frame comes
      if (health_in && now - complete_s_ >= settle_s) return finish();
      if (now - complete_s_ > 10.0) return finish();  // health never said so
      return;
    }
    if (now - last_activity_s_ > o_.idle_timeout_s) {
      spdlog::error("nothing for {} s", o_.idle_timeout_s);
      finish();
    }
  }

  void check(bool ok, const std::string& what) {
    std::printf("%s %s\n", ok ? "ok  " : "FAIL", what.c_str());
    all_ok_ = all_ok_ && ok;
  }

  void finish() {
    done_ = true;
    const std::size_t want = wanted_frames();
    std::set<std::size_t> got(received_.begin(), received_.end());
    std::string missing;
    for (std::size_t i = 0; i < want; ++i) {
      if (!got.count(i)) missing += " " + std::to_string(i);
    }
    if (!missing.empty()) spdlog::error("frames never received (index among the good ones):{}", missing);
    bool in_order = received_.size() == want;
    for (std::size_t i = 0; in_order && i < want; ++i) in_order = received_[i] == i;
    check(received_.size() == want, "frames received: " + std::to_string(received_.size()) + " of " + std::to_string(want) +
                                        " (" + std::to_string(damaged_) + " damaged on purpose, not expected)");
    check(in_order && out_of_order_ == 0 && unknown_stamps_ == 0,
          "every frame in order with its recorded stamp (" + std::to_string(unknown_stamps_) + " unknown stamps, " +
              std::to_string(out_of_order_) + " out of order)");
    check(mismatched_ == 0, "pixels bit-exact, 16UC1 848x480 (" + std::to_string(mismatched_) + " frames differ)");
    check(good_infos_ >= want && bad_infos_ == 0, "camera_info with each frame's stamp and fx=fy=426 cx=424 cy=240: " +
                                                       std::to_string(good_infos_) + " good, " +
                                                       std::to_string(bad_infos_) + " bad");
    if (o_.odometry) {
      char buf[200];
      std::snprintf(buf, sizeof buf, "odometry: %zu of %zu poses at their stamps, max error %.2e m / %.2e rad, %d unknown",
                    poses_received_, poses_.size(), max_pose_error_m_, max_rotation_error_rad_, unknown_poses_);
      check(poses_received_ == poses_.size() && max_pose_error_m_ < 1e-9 && max_rotation_error_rad_ < 1e-9 &&
                unknown_poses_ == 0,
            buf);
    }
    if (o_.skipped >= 0) {
      check(skipped_seen_ == o_.skipped, "capture health: frames_skipped_corrupt " + std::to_string(skipped_seen_) +
                                             " (expected " + std::to_string(o_.skipped) + ")");
    }
    node_.request_stop(all_ok_ ? 0 : 1);
  }

  Node& node_;
  Options o_;
  std::vector<ExpectedFrame> frames_;
  std::vector<ExpectedPose> poses_;
  std::map<int64_t, std::size_t> frame_index_, pose_index_;
  int damaged_ = 0;
  std::vector<std::size_t> received_;
  int images_ = 0, out_of_order_ = 0, unknown_stamps_ = 0, mismatched_ = 0;
  int64_t last_image_stamp_ = 0;
  std::size_t good_infos_ = 0, bad_infos_ = 0;
  std::size_t poses_received_ = 0;
  int unknown_poses_ = 0;
  double max_pose_error_m_ = 0.0, max_rotation_error_rad_ = 0.0;
  int skipped_seen_ = -1;
  double last_activity_s_ = 0.0, complete_s_ = -1.0;
  bool done_ = false, all_ok_ = true;
  Subscriber<sensor_msgs::msg::Image> image_sub_;
  Subscriber<sensor_msgs::msg::CameraInfo> info_sub_;
  Subscriber<nav_msgs::msg::Odometry> odom_sub_;
  Subscriber<kestrel_msgs::msg::Health> health_sub_;
};

}  // namespace

int main(int argc, char** argv) {
  std::string dir, odometry = "0", skipped = "-1", first = "-1", quiet = "1.5", idle = "20";
  return kestrel::test::run_program(
      argc, argv, "test-capture-check",
      "Judges kestrel-capture's topics against a kestrel-test-capture-tum folder",
      {{"--expect", "folder written by kestrel-test-capture-tum", &dir},
       {"--odometry", "1: expect every ground-truth pose on vehicle/odometry", &odometry},
       {"--skipped", "frames_skipped_corrupt that capture's health must report (-1: not checked)", &skipped},
       {"--first", "expect exactly the first N good frames (stepped replay; -1: all)", &first},
       {"--quiet-s", "with --first: seconds without a further frame", &quiet},
       {"--idle-timeout", "give up after this many seconds without data", &idle}},
      [&](Node& node) {
        Options o;
        o.dir = dir;
        o.odometry = odometry == "1";
        o.skipped = std::stoi(skipped);
        o.first = std::stoi(first);
        o.quiet_s = std::stod(quiet);
        o.idle_timeout_s = std::stod(idle);
        return std::make_shared<Checker>(node, o);
      });
}
