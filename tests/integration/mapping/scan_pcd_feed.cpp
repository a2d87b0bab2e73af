// kestrel-test-scan-pcd-feed: publishes known scans on perception/scan to a running
// kestrel-scan-pcd, one at a time (the next once the previous one's file exists), then reads
// every file back with pcl::io::loadPCDFile and compares it with what was sent: the points,
// the classes as labels, the sensor origin as viewpoint, the frame and stamp in the name.
// Gives up after --timeout-s with one line saying which file never came. Exit 0 only if all pass.
#include <pcl/io/pcd_io.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "kestrel/mapping_export/scan_pcd_writer.hpp"
#include "kestrel/runtime/component.hpp"
#include "kestrel/runtime/pubsub.hpp"
#include "kestrel/runtime/topics.hpp"
#include "map_messages.hpp"
#include "test_program.hpp"

namespace {

using namespace kestrel;
using Clock = std::chrono::steady_clock;

// Scan k: a row of 50 + 10 k points 2 m ahead of an origin that moves with k, classes cycling.
kestrel_msgs::msg::Scan scan(std::uint32_t k) {
  mapping::Scan s;
  s.frame_index = 100 + k;
  s.sensor_origin_m = Eigen::Vector3d(0.5 * k, 0.0, 1.2);
  s.max_range_m = 7.6;
  for (std::uint32_t i = 0; i < 50 + 10 * k; ++i) {
    s.points_m.emplace_back(2.0f + 0.5f * k, -1.0f + 0.03125f * i, 1.0f + 0.001f * k);
    s.classes.push_back(static_cast<mapping::PointClass>(i % 3));
  }
  kestrel_msgs::msg::Scan msg;
  mapping::msgs::to_msg(s, &msg);
  msg.header().stamp().sec(1700000000 + static_cast<std::int32_t>(k));
  msg.header().stamp().nanosec(123456789);
  return msg;
}

std::string expected_path(const std::string& dir, const kestrel_msgs::msg::Scan& msg) {
  const std::int64_t ns =
      static_cast<std::int64_t>(msg.header().stamp().sec()) * 1'000'000'000 + msg.header().stamp().nanosec();
  return (std::filesystem::path(dir) / mapping::ScanPcdWriter::file_name(msg.frame_index(), ns)).string();
}

// "" when the file holds exactly the message's points, classes and origin.
std::string compare(const std::string& path, const kestrel_msgs::msg::Scan& msg) {
  mapping::Scan sent;
  mapping::msgs::from_msg(msg, &sent);
  pcl::PointCloud<pcl::PointXYZL> cloud;
  if (pcl::io::loadPCDFile(path, cloud) != 0) return "PCL cannot read it";
  if (cloud.size() != sent.points_m.size()) {
    return std::to_string(cloud.size()) + " points, sent " + std::to_string(sent.points_m.size());
  }
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    if (cloud[i].getVector3fMap() != sent.points_m[i]) return "point " + std::to_string(i) + " differs";
    if (cloud[i].label != static_cast<std::uint32_t>(sent.classes[i])) return "label " + std::to_string(i) + " differs";
  }
  if (cloud.sensor_origin_.head<3>() != sent.sensor_origin_m.cast<float>()) return "viewpoint differs from the origin";
  return "";
}

class Feed {
 public:
  Feed(runtime::Node& node, std::string dir, int count, double timeout_s)
      : node_(node),
        dir_(std::move(dir)),
        timeout_s_(timeout_s),
        start_(Clock::now()),
        pub_(node, topics::perception_scan) {
    for (int k = 0; k < count; ++k) sent_.push_back(scan(static_cast<std::uint32_t>(k)));
    node.every(std::chrono::milliseconds(20), [this] { tick(); });
  }

 private:
  void tick() {
    if (std::chrono::duration<double>(Clock::now() - start_).count() > timeout_s_) {
      std::printf("FAIL no %s after %.0f s (kestrel-scan-pcd matched: %d)\n", expected_path(dir_, sent_[next_]).c_str(),
                  timeout_s_, pub_.matched_subscribers());
      node_.request_stop(1);
      return;
    }
    if (published_ > next_ && !std::filesystem::exists(expected_path(dir_, sent_[next_]))) return;  // still waiting
    if (published_ > next_) ++next_;
    if (next_ == sent_.size()) {  // kestrel-scan-pcd may have exited already (--count)
      node_.request_stop(judge());
      return;
    }
    if (published_ == next_ && pub_.matched_subscribers() > 0) {
      pub_.publish(sent_[next_]);
      ++published_;
    }
  }

  int judge() const {
    int failed = 0;
    for (const auto& msg : sent_) {
      const std::string path = expected_path(dir_, msg), why = compare(path, msg);
      std::printf("%s %s%s%s\n", why.empty() ? "ok  " : "FAIL", path.c_str(), why.empty() ? "" : ": ", why.c_str());
      failed += !why.empty();
    }
    return failed == 0 ? 0 : 1;
  }

  runtime::Node& node_;
  const std::string dir_;
  const double timeout_s_;
  const Clock::time_point start_;
  runtime::Publisher<kestrel_msgs::msg::Scan> pub_;
  std::vector<kestrel_msgs::msg::Scan> sent_;
  std::size_t next_ = 0, published_ = 0;  // sent_[next_] is the scan whose file is awaited
};

}  // namespace

int main(int argc, char** argv) {
  std::string dir = "scans", count = "3", timeout = "30";
  return kestrel::test::run_program(
      argc, argv, "test-scan-pcd-feed",
      "Feeds kestrel-scan-pcd known scans and checks its PCD files (tests)",
      {{"--dir", "kestrel-scan-pcd's --out-dir", &dir},
       {"--count", "scans to send", &count},
       {"--timeout-s", "give up after this long", &timeout}},
      [&](runtime::Node& node) {
        return std::make_shared<Feed>(node, dir, std::stoi(count), std::stod(timeout));
      });
}
