// kestrel-test-image-pub: publishes synthetic 16UC1 depth frames on camera/depth/image_rect_raw
// at a fixed rate once a subscriber has matched, each stamped with its send time and carrying
// "frame <i> fnv <checksum>" in frame_id. Used by the image-exchange integration test and the
// transport benchmark. With --wait-reader NAME the first frame waits, besides our writer's
// match, for NAME's health to report image_publishers_matched (its reader has matched us too:
// best-effort frames sent before that are lost). After the last frame it stays until the
// subscribers have gone (or it is stopped), so none is cut off in flight.
#include <atomic>
#include <chrono>
#include <functional>
#include <thread>

#include <spdlog/spdlog.h>

#include "kestrel/runtime/component.hpp"
#include "kestrel/runtime/convert.hpp"
#include "kestrel/runtime/pubsub.hpp"
#include "kestrel_msgs/msg/Health.h"
#include "sensor_msgs/msg/Image.h"
#include "test_image.hpp"
#include "test_program.hpp"

using namespace kestrel::runtime;

namespace {

// Polls `done` every 20 ms until it holds (true), the node stops or timeout_s passes (false).
bool poll(const Node& node, double timeout_s, const std::function<bool()>& done) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (!done()) {
    if (node.stop_requested() || std::chrono::steady_clock::now() > deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return true;
}

struct ImagePublisher {
  ImagePublisher(Node& node, int frames, double rate_hz, uint32_t width, uint32_t height, double match_timeout_s,
                 const std::string& wait_reader)
      : pub(node, kestrel::topics::depth_image),
        health(node, kestrel::topics::health,
               Subscriber<kestrel_msgs::msg::Health>::Callback([this, wait_reader](const kestrel_msgs::msg::Health& h,
                                                                                   const SampleMeta&) {
                 if (h.component_name() != wait_reader) return;
                 for (const auto& c : h.counters())
                   if (c.name() == "image_publishers_matched" && c.value() > 0) reader_matched = true;
               }),
               SubscriberOptions{Delivery::Immediate, 0}) {
    thread = std::thread([=, &node] {
      if (!poll(node, match_timeout_s, [&] { return pub.matched_subscribers() > 0; })) {
        if (!node.stop_requested()) spdlog::error("no subscriber matched within {} s", match_timeout_s);
        node.request_stop(1);
        return;
      }
      if (!wait_reader.empty() && !poll(node, match_timeout_s, [&] { return reader_matched.load(); })) {
        if (!node.stop_requested())
          spdlog::error("'{}' did not report its reader matched (image_publishers_matched) within {} s", wait_reader,
                        match_timeout_s);
        node.request_stop(1);
        return;
      }
      sensor_msgs::msg::Image img;
      img.height(height);
      img.width(width);
      img.encoding("16UC1");
      img.is_bigendian(0);
      img.step(width * 2);
      auto period = std::chrono::duration<double>(1.0 / rate_hz);
      auto next = std::chrono::steady_clock::now();
      for (int i = 0; i < frames && !node.stop_requested(); ++i) {
        img.data(kestrel::test::make_depth_frame(static_cast<uint32_t>(i), width, height));
        img.header().frame_id("frame " + std::to_string(i) + " fnv " +
                              std::to_string(kestrel::test::checksum(img.data())));
        next += std::chrono::duration_cast<std::chrono::steady_clock::duration>(period);
        std::this_thread::sleep_until(next);
        img.header().stamp(to_time_msg(now_ns()));
        if (!pub.publish(img)) spdlog::warn("frame {} was not accepted by DDS", i);
      }
      spdlog::info("published {} frames", frames);
      // The writer stays until its readers are gone, so the last frames are not cut off in flight.
      if (!poll(node, match_timeout_s, [&] { return pub.matched_subscribers() == 0; }) && !node.stop_requested()) {
        spdlog::error("the subscribers are still there {} s after the last frame", match_timeout_s);
        node.request_stop(1);
        return;
      }
      node.request_stop(0);
    });
  }
  ~ImagePublisher() {
    if (thread.joinable()) thread.join();
  }
  Publisher<sensor_msgs::msg::Image> pub;
  std::atomic<bool> reader_matched{false};
  Subscriber<kestrel_msgs::msg::Health> health;
  std::thread thread;
};

}  // namespace

int main(int argc, char** argv) {
  std::string frames = "300", rate = "30", width = "848", height = "480", match_timeout = "20", wait_reader;
  return kestrel::test::run_program(
      argc, argv, "test-image-pub",
      "Publishes synthetic depth frames for transport tests",
      {{"--frames", "frames to send", &frames},
       {"--rate-hz", "frames per second", &rate},
       {"--width", "image width", &width},
       {"--height", "image height", &height},
       {"--match-timeout", "seconds to wait for a subscriber (and for it to leave at the end)", &match_timeout},
       {"--wait-reader", "component whose health must report image_publishers_matched first", &wait_reader}},
      [&](Node& node) {
        return std::make_shared<ImagePublisher>(node, std::stoi(frames), std::stod(rate),
                                                std::stoul(width), std::stoul(height),
                                                std::stod(match_timeout), wait_reader);
      });
}
