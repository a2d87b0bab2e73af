#include "truth_depth_feed.hpp"

#include <algorithm>
#include <cstring>

#include "kestrel/evaluation/truth_msg.hpp"
#include "kestrel/runtime/convert.hpp"
#include "kestrel/runtime/topics.hpp"

namespace kestrel::test {
namespace {
constexpr double kMaxBracket_s = 0.1;  // widest truth gap an image's pose may be interpolated across
constexpr std::size_t kMaxWaiting = 5;
constexpr double kTruthKept_s = 10.0;
}  // namespace

TruthDepthFeed::TruthDepthFeed(runtime::Node& node, const Eigen::Isometry3d& T_body_camera,
                               std::function<void(const TruthDepthFrame&)> on_frame)
    : node_(node),
      T_body_camera_(T_body_camera),
      on_frame_(std::move(on_frame)),
      info_(node, topics::depth_camera_info),
      truth_(kMaxBracket_s),
      truth_sub_(node, topics::sim_truth, [this](const kestrel_msgs::msg::SimTruth& m) { on_truth(m); }),
      image_sub_(node, topics::depth_image, [this](const sensor_msgs::msg::Image& m) { on_image(m); }) {}

void TruthDepthFeed::on_truth(const kestrel_msgs::msg::SimTruth& m) {
  evaluation::TruthSample s = evaluation::from_msg(m);
  if (s.agents_moving) agents_offset_s_ = s.stamp_s - s.agents_time_s;
  if (!truth_.add(std::move(s))) return;
  truth_.drop_before(truth_.newest().stamp_s - kTruthKept_s);
  while (!waiting_.empty() && runtime::to_seconds(waiting_.front()->header().stamp()) <= truth_.newest().stamp_s) {
    process(*waiting_.front());
    waiting_.pop_front();
  }
}

void TruthDepthFeed::on_image(const sensor_msgs::msg::Image& m) {
  if (!truth_.empty() && runtime::to_seconds(m.header().stamp()) <= truth_.newest().stamp_s) {
    process(m);
    return;
  }
  waiting_.push_back(std::make_shared<sensor_msgs::msg::Image>(m));
  if (waiting_.size() > kMaxWaiting) {
    waiting_.pop_front();
    node_.health().count("frames_no_pose");
  }
}

void TruthDepthFeed::process(const sensor_msgs::msg::Image& m) {
  const auto info = info_.get();
  if (!info) {
    node_.health().count("frames_no_camera_info");
    return;
  }
  TruthDepthFrame f;
  f.camera.width = static_cast<int>(info->width());
  f.camera.height = static_cast<int>(info->height());
  f.camera.fx = info->k()[0];
  f.camera.cx = info->k()[2];
  f.camera.fy = info->k()[4];
  f.camera.cy = info->k()[5];
  if (m.encoding() != "16UC1" || m.width() != info->width() || m.height() != info->height() ||
      m.step() != 2 * m.width() || m.data().size() < static_cast<std::size_t>(m.step()) * m.height()) {
    node_.health().count("frames_malformed");
    node_.health().report_error("depth image is not 16UC1 of the camera_info's size");
    return;
  }
  f.stamp_s = runtime::to_seconds(m.header().stamp());
  Eigen::Isometry3d T_world_body;
  const std::optional<evaluation::TruthSample> truth = truth_.at(f.stamp_s);
  if (!truth) {
    node_.health().count("frames_no_pose");
    return;
  }
  T_world_body = truth->T_world_body();
  depth_.resize(static_cast<std::size_t>(f.camera.width) * f.camera.height);
  std::memcpy(depth_.data(), m.data().data(), depth_.size() * 2);  // little endian, as the message says
  f.depth = depth_.data();
  f.T_world_camera = T_world_body * T_body_camera_;
  // Before the agents walk they stand at their t = 0 places; a frame taken just before they
  // started (but delivered after) is clamped to that.
  f.agents_time_s = agents_offset_s_ ? std::max(0.0, f.stamp_s - *agents_offset_s_) : 0.0;
  on_frame_(f);
}

}  // namespace kestrel::test
